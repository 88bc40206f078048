#pragma once

// The whole body's energy of a synthetic gait by a route that shares nothing with the energy
// stage under test (test-only reference code): each segment's centre of mass is placed with the
// chain's forward kinematics (checked against hand-worked poses in dh_chain_test), its velocity
// and angular velocity come from central differences of those paths at h = 10 µs, and its
// energy is the closed form ½ m v² + ½ ωᵀ R I Rᵀ ω + m g y with the subject file's masses,
// centres and inertia diagonals. Truncation error (2πf·h)²/6: below 1e-6 for content to 23 Hz.

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "gaitkit/config/subject.h"
#include "gaitkit/geometry/dh_chain.h"
#include "gaitkit/synth/synthetic_gait.h"

namespace gaitkit::testing {

struct BodyState {
  Eigen::Vector3d com_m;
  Eigen::Matrix3d world_from_segment;
};

// Every segment's centre of mass and orientation at time t: the trunk on the hip (no pitch
// in the synthetic gait), each leg segment on the frame of its proximal joint with its centre
// `com_m` along that frame's x axis (the modified-DH link to the next joint).
inline std::vector<BodyState> Bodies(const Subject& subject, const DhChain& chain,
                                     const SyntheticGait& gait, double t) {
  std::vector<BodyState> out;
  const Eigen::Vector2d hip = gait.HipAt(t);
  const Eigen::Vector3d hip3(hip.x(), hip.y(), 0);
  for (const SegmentSpec& s : subject.segments) {
    if (s.frame == 0)
      out.push_back({hip3 + Eigen::Vector3d(s.com_m, 0, 0), Eigen::Matrix3d::Identity()});
  }
  for (int leg = 0; leg < SyntheticGait::kNumLegs; ++leg) {
    const Eigen::Vector3d q = gait.JointAnglesAt(leg, t);
    const std::vector<Eigen::Isometry3d> frames = ForwardKinematics(chain, Eigen::VectorXd(q));
    for (const SegmentSpec& s : subject.segments) {
      if (s.frame == 0) continue;
      const Eigen::Isometry3d& f = frames[s.frame];
      out.push_back({hip3 + f * Eigen::Vector3d(s.com_m, 0, 0), f.linear()});
    }
  }
  return out;
}

struct ClosedFormEnergy {
  double kinetic_j = 0, potential_j = 0;
  double Total() const { return kinetic_j + potential_j; }
};

inline ClosedFormEnergy ClosedFormEnergyAt(const Subject& subject, const DhChain& chain,
                                           const SyntheticGait& gait, double t) {
  constexpr double h = 1e-5;
  const std::vector<BodyState> now = Bodies(subject, chain, gait, t),
                               plus = Bodies(subject, chain, gait, t + h),
                               minus = Bodies(subject, chain, gait, t - h);
  // The segments in Bodies' order: trunk(s), then each leg's segments.
  std::vector<const SegmentSpec*> order;
  for (const SegmentSpec& s : subject.segments) {
    if (s.frame == 0) order.push_back(&s);
  }
  for (int leg = 0; leg < SyntheticGait::kNumLegs; ++leg) {
    for (const SegmentSpec& s : subject.segments) {
      if (s.frame != 0) order.push_back(&s);
    }
  }
  ClosedFormEnergy e;
  for (std::size_t i = 0; i < now.size(); ++i) {
    const SegmentSpec& s = *order[i];
    const Eigen::Vector3d v = (plus[i].com_m - minus[i].com_m) / (2 * h);
    // ω from the rotation between t - h and t + h, in the world frame.
    const Eigen::AngleAxisd turn(plus[i].world_from_segment *
                                 minus[i].world_from_segment.transpose());
    const Eigen::Vector3d omega = turn.axis() * turn.angle() / (2 * h);
    const Eigen::Matrix3d& r = now[i].world_from_segment;
    const Eigen::Matrix3d inertia_world = r * s.inertia_kg_m2.asDiagonal() * r.transpose();
    e.kinetic_j += 0.5 * s.mass_kg * v.squaredNorm() + 0.5 * omega.dot(inertia_world * omega);
    e.potential_j += s.mass_kg * subject.gravity_m_s2 * now[i].com_m.y();
  }
  return e;
}

// The positive work between frame samples of a total energy inside [t_begin, t_end] (half a
// frame of slack at either end, so a window whose ends fall on frames keeps its end steps):
// the definition of dynamics/power.h, written again here so the reference shares no code.
inline double PositiveWorkBetween(const std::vector<double>& time_s,
                                  const std::vector<double>& total_j, double t_begin_s,
                                  double t_end_s) {
  const double slack = 0.5 * (time_s[1] - time_s[0]);
  double work = 0;
  for (std::size_t k = 1; k < time_s.size(); ++k) {
    if (time_s[k - 1] < t_begin_s - slack || time_s[k] > t_end_s + slack) continue;
    work += std::max(total_j[k] - total_j[k - 1], 0.0);
  }
  return work;
}

}  // namespace gaitkit::testing
