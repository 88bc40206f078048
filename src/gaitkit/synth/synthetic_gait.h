#pragma once

// A physically consistent walking gait for a planar three-link leg, in the sagittal frame
// (X along travel, Y up, floor at Y = 0). The stance foot stays planted with zero velocity;
// the swing foot moves to the next footfall on a minimum-jerk path and clears the ground on a
// sin² arc; the hip moves forward at the mean velocity with a vertical bob and a fore-aft
// surge at the step frequency; the legs are half a cycle apart. Joint angles come from the
// chain's inverse kinematics, so the truth is exactly the model.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gaitkit/gait/gait_parameters.h"
#include "gaitkit/geometry/dh_chain.h"
#include "gaitkit/geometry/planar_leg_ik.h"

namespace gaitkit {

// How the swing foot's height rises and falls (issue 12: one event rule for the ways a foot
// meets the ground): gaitkit's own sin² arc, a blunter sin^1.5 arc (steeper at touchdown and
// lift-off), or sin² up to mid-swing and then a straight descent onto the ground.
enum class SwingProfile { kSin2, kSin15, kLinearDescent };

struct PostureSpec {
  // Hip height above the floor; 0 picks 0.72 × the leg's total length (a crouched bird).
  double hip_height_m = 0;
  // Absolute angle of the tarsometatarsus (ankle → foot, CCW from +X) at touchdown and at
  // lift-off; it changes linearly with the foot's fore-aft position under the hip.
  double tarsus_touchdown_rad = -1.05;  // -60°: foot ahead of the ankle
  double tarsus_liftoff_rad = -2.09;    // -120°: foot behind the ankle
  // Extra backward tilt of the tarsometatarsus at mid-swing (the ankle folds).
  double swing_tuck_rad = 0.45;
  // Peak foot height in swing.
  double clearance_m = 0.015;
  SwingProfile swing_profile = SwingProfile::kSin2;
  // Hip oscillation amplitudes at the step frequency (twice per stride).
  double hip_bob_m = 0.003;
  double hip_surge_m = 0.002;
};

struct GaitEvent {
  int leg = 0;
  bool touchdown = true;  // false: lift-off
  double time_s = 0;
  double foot_x_m = 0;  // sagittal X of the foot at the event
};

class SyntheticGait {
 public:
  // Throws Error, naming the value and why, when a posture of the cycle is out of reach or
  // outside the chain's joint limits, or when the gait parameters are impossible.
  SyntheticGait(const DhChain& chain, const GaitParameters& gait, const PostureSpec& posture);

  const GaitParameters& Parameters() const { return gait_; }
  double HipHeightM() const { return hip_height_m_; }
  // Legs 0 and 1, half a cycle apart. Leg 0 touches down at t = 0.
  static constexpr int kNumLegs = 2;

  Eigen::Vector2d HipAt(double t) const;
  Eigen::Vector2d FootAt(int leg, double t) const;
  bool InStance(int leg, double t) const;
  double TarsusAngleAt(int leg, double t) const;
  // θ2, θ3, θ4 (hip, knee, ankle) at time t.
  Eigen::Vector3d JointAnglesAt(int leg, double t) const;
  // Touchdowns and lift-offs in [t0, t1], in time order.
  std::vector<GaitEvent> Events(double t0, double t1) const;

 private:
  // Time since leg's last touchdown, in [0, T), and that touchdown's index.
  double PhaseTime(int leg, double t, long* stride_index) const;

  DhChain chain_;
  PlanarLeg leg_;
  GaitParameters gait_;
  PostureSpec posture_;
  double hip_height_m_ = 0;
};

}  // namespace gaitkit
