#include "gaitkit/synth/synthetic_gait.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>

#include "gaitkit/util/error.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

constexpr double kPi = std::numbers::pi;

double MinimumJerk(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }
double SinSquared(double s) { return std::pow(std::sin(kPi * s), 2); }

// The swing foot's height over the swing (s in [0, 1]) as a share of the clearance.
double SwingHeight(SwingProfile profile, double s) {
  switch (profile) {
    case SwingProfile::kSin15:
      return std::pow(std::sin(kPi * s), 1.5);
    case SwingProfile::kLinearDescent:
      return s <= 0.5 ? SinSquared(s) : (1 - s) / 0.5;
    case SwingProfile::kSin2:
      break;
  }
  return SinSquared(s);
}

}  // namespace

SyntheticGait::SyntheticGait(const DhChain& chain, const GaitParameters& gait,
                             const PostureSpec& posture)
    : chain_(chain), leg_(PlanarLeg::FromChain(chain)), gait_(gait), posture_(posture) {
  gait_.Check();
  const double leg_length = leg_.femur_m + leg_.tibia_m + leg_.tarsus_m;
  hip_height_m_ = posture.hip_height_m > 0 ? posture.hip_height_m : 0.72 * leg_length;
  Check(posture.hip_surge_m * 4 * kPi * gait_.stride_frequency_hz < gait_.VelocityMS(),
        "gait: hip_surge_mm is so large that the hip would move backwards");
  // Every posture of one full cycle must be reachable and inside the joint limits; check on a
  // fine grid before anything is rendered.
  const int samples = 720;
  const double period = gait_.StrideDurationS();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int i = 0; i < samples; ++i) {
      const double t = period * (i + 0.5) / samples;
      const Eigen::Vector2d rel = FootAt(leg, t) - HipAt(t);
      const auto q = SolvePlanarLegIk(leg_, rel, TarsusAngleAt(leg, t), KneeBend::kForward);
      std::ostringstream where;
      where << "gait: stride_length_mm " << gait_.stride_length_m * kMToMm << " at hip_height_mm "
            << hip_height_m_ * kMToMm << ": at " << 100.0 * i / samples
            << " % of the cycle the foot is " << rel.norm() * kMToMm << " mm from the hip";
      if (!q) {
        throw Error(where.str() + ", which this leg (femur " +
                    std::to_string(leg_.femur_m * kMToMm) + ", tibiotarsus " +
                    std::to_string(leg_.tibia_m * kMToMm) + ", tarsometatarsus " +
                    std::to_string(leg_.tarsus_m * kMToMm) +
                    " mm) cannot reach with that tarsometatarsus angle; shorten the stride or "
                    "lower the hip");
      }
      for (int j = 0; j < chain_.NumJoints(); ++j) {
        const DhRow& row = chain_.Rows()[chain_.JointRow(j)];
        if ((*q)[j] < row.min_rad || (*q)[j] > row.max_rad) {
          std::ostringstream message;
          message << where.str() << " and joint '" << row.name << "' would be at "
                  << (*q)[j] * kRadToDeg << " deg, outside its limits [" << row.min_rad * kRadToDeg
                  << ", " << row.max_rad * kRadToDeg << "] deg";
          throw Error(message.str());
        }
      }
    }
  }
}

double SyntheticGait::PhaseTime(int leg, double t, long* stride_index) const {
  const double period = gait_.StrideDurationS();
  const double shifted = t - 0.5 * period * leg;
  const double n = std::floor(shifted / period);
  *stride_index = static_cast<long>(n);
  return shifted - n * period;
}

Eigen::Vector2d SyntheticGait::HipAt(double t) const {
  const double w = 4 * kPi * gait_.stride_frequency_hz;  // the step frequency
  return {gait_.VelocityMS() * t + posture_.hip_surge_m * std::sin(w * t),
          hip_height_m_ + posture_.hip_bob_m * std::cos(w * t)};
}

bool SyntheticGait::InStance(int leg, double t) const {
  long n = 0;
  return PhaseTime(leg, t, &n) < gait_.ContactTimeS();
}

Eigen::Vector2d SyntheticGait::FootAt(int leg, double t) const {
  long n = 0;
  const double phase_t = PhaseTime(leg, t, &n);
  const double period = gait_.StrideDurationS();
  const double stance = gait_.ContactTimeS();
  // The foot lands where the hip will be at mid-stance, so it sweeps symmetrically under it.
  const double touchdown_t = n * period + 0.5 * period * leg;
  const double x_touchdown = gait_.VelocityMS() * (touchdown_t + 0.5 * stance);
  if (phase_t < stance) return {x_touchdown, 0.0};
  const double s = (phase_t - stance) / (period - stance);
  return {x_touchdown + gait_.stride_length_m * MinimumJerk(s),
          posture_.clearance_m * SwingHeight(posture_.swing_profile, s)};
}

double SyntheticGait::TarsusAngleAt(int leg, double t) const {
  const double half_sweep = 0.5 * gait_.StanceSweepM();
  const double x_rel = FootAt(leg, t).x() - HipAt(t).x();
  const double mid = 0.5 * (posture_.tarsus_touchdown_rad + posture_.tarsus_liftoff_rad);
  const double slope =
      (posture_.tarsus_touchdown_rad - posture_.tarsus_liftoff_rad) / (2 * half_sweep);
  double angle = mid + slope * x_rel;
  long n = 0;
  const double phase_t = PhaseTime(leg, t, &n);
  const double stance = gait_.ContactTimeS();
  if (phase_t >= stance) {
    angle -= posture_.swing_tuck_rad *
             SinSquared((phase_t - stance) / (gait_.StrideDurationS() - stance));
  }
  return angle;
}

Eigen::Vector3d SyntheticGait::JointAnglesAt(int leg, double t) const {
  const auto q =
      SolvePlanarLegIk(leg_, FootAt(leg, t) - HipAt(t), TarsusAngleAt(leg, t), KneeBend::kForward);
  // The constructor checked the whole (periodic) cycle.
  assert(q.has_value());
  return q.value_or(Eigen::Vector3d::Zero());
}

std::vector<GaitEvent> SyntheticGait::Events(double t0, double t1) const {
  std::vector<GaitEvent> events;
  const double period = gait_.StrideDurationS();
  const double stance = gait_.ContactTimeS();
  for (long n = static_cast<long>(std::floor(t0 / period)) - 1; n * period <= t1 + period; ++n) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double touchdown = n * period + 0.5 * period * leg;
      const double x = gait_.VelocityMS() * (touchdown + 0.5 * stance);
      for (const GaitEvent& e :
           {GaitEvent{leg, true, touchdown, x}, GaitEvent{leg, false, touchdown + stance, x}}) {
        if (e.time_s >= t0 && e.time_s <= t1) events.push_back(e);
      }
    }
  }
  std::sort(events.begin(), events.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time_s < b.time_s; });
  return events;
}

}  // namespace gaitkit
