#pragma once

// Which parts of one frame's leg pose the frame's own observations determine (issue 12:
// "bridged" means the prior, not the markers, set the pose). The unknowns of a frame are the
// hip (x, y) and the joint angles θ2-θ4; each visible marker gives two equations (its
// position: hip + the chain's point of its frame + that frame's rotation of its offset) and
// each segment-tag orientation one (the segment's absolute angle). With the link lengths
// held at their fitted values, the frame's observations alone give an information matrix
// JᵀΣ⁻¹J over the five unknowns; an unknown is determined when its standard deviation from
// that matrix (the markers' and tags' own sigmas) is small.
//
// What that means on the leg model: a relative joint angle θj needs both segments it joins
// fixed in direction. The femur's direction needs the hip and a point on the femur or beyond
// (knee, ankle or foot markers with the lengths); the tibiotarsus needs two points of it (or
// the knee and the ankle, or the femur fixed plus one more point); the tarsometatarsus needs
// the ankle and the foot (or a mid-segment marker with an offset, or its tag). So a missing
// foot marker leaves θ4 bridged; a missing mid-segment marker with both joint markers seen
// leaves nothing bridged; a missing hip marker with the other hip standing in leaves nothing
// bridged; a hip and a foot alone leave all three angles bridged (the knee can swing).
//
// The threshold: an unknown counts as determined when its SD is below kMaxDeterminedAngleSdRad
// (hip: that angle times the leg's length). A seen angle is fixed to about √2·σ/ℓ (0.5 mm on a
// 30 mm segment: 1.4°); an unseen one only by the 10 rad regularisation (tens of degrees),
// so 5° separates them with margin on both sides; a nearly straight knee with its marker
// missing lies in between and is called bridged once its SD passes 5°.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "gaitkit/fit/planar_leg_model.h"

namespace gaitkit {

inline constexpr double kMaxDeterminedAngleSdRad = 5.0 * 3.14159265358979323846 / 180.0;

// One observation of the frame: a marker's position (sigma_m > 0) or a segment's absolute
// angle (sigma_rad > 0), on chain frame `chain_frame`.
struct PoseObservation {
  int chain_frame = 0;
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  // markers only
  double sigma_m = 0;
  double sigma_rad = 0;
};

struct PoseDetermination {
  Eigen::Vector3d angle_sd_rad = Eigen::Vector3d::Zero();  // θ2, θ3, θ4 from this frame alone
  double hip_sd_m = 0;                                      // the larger axis of the hip's SD
  std::array<bool, 3> angle_determined = {false, false, false};
  bool hip_determined = false;
  // The whole pose (and so the foot) is fixed by the frame's observations.
  bool Determined() const {
    return hip_determined && angle_determined[0] && angle_determined[1] && angle_determined[2];
  }
};

PoseDetermination DeterminePose(const PlanarLeg& leg, const PlanarLegFrames& frames,
                                const Eigen::Vector3d& lengths_m, const Eigen::Vector3d& q_rad,
                                const std::vector<PoseObservation>& observations);

}  // namespace gaitkit
