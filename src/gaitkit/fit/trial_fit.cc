#include "gaitkit/fit/trial_fit.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <map>
#include <numbers>

#include "gaitkit/fit/planar_leg_model.h"
#include "gaitkit/geometry/planar_leg_ik.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

// The other leg's hip stands in for a hidden hip with this uncertainty (pelvic roll and yaw
// move the two hips apart in the sagittal projection by about this much).
constexpr double kOtherHipSigmaM = 1e-3;

// How a tag is mounted on its segment: the synth (synth/subject_shapes.cc, AddTag with
// SceneGeometry::FrameAxisInPlane) and the robot lay the tag's x axis along the segment
// frame's X axis, from the proximal joint toward the distal one, so the angle between them is
// zero. A tag glued at an angle would add its mounting angle here.
constexpr double kTagXFromSegmentXRad = 0.0;

// A tag's x-axis orientation in the plane frame (deg, counter-clockwise) as the absolute angle
// of its segment in the sagittal frame (rad). Walking right to left, the sagittal X is the
// plane's −X, so a direction at plane angle φ is at π − φ in the sagittal frame (the tag's own
// y axis is not mirrored, but only its x axis is used).
double SegmentAngleInSagittal(double plane_angle_deg, double sign) {
  const double plane_rad = plane_angle_deg * kDegToRad;
  const double sagittal = sign > 0 ? plane_rad : std::numbers::pi - plane_rad;
  return WrapAngle(sagittal - kTagXFromSegmentXRad);
}

}  // namespace

TrialFit FitTrial(const TrialFitModel& model, const std::vector<MarkerRow>& rows,
                  const LegFitOptions& options) {
  TrialFit out;
  std::map<std::string, const MarkerSpec*> spec_of;
  for (const MarkerSpec& m : model.markers) spec_of[m.name] = &m;
  int frames = 0;
  for (const MarkerRow& r : rows) {
    Check(spec_of.count(r.marker), "markers: marker '" + r.marker + "' (frame " +
                                       std::to_string(r.frame) + ") is not in the subject file " +
                                       model.source);
    // The row's own leg and joint columns must agree with the subject's marker set: a file
    // tracked with another marker layout would otherwise be fitted on the wrong joints.
    const MarkerSpec& spec = *spec_of.at(r.marker);
    Check((r.leg.empty() || r.leg == spec.leg) && (r.joint.empty() || r.joint == spec.joint),
          "markers: marker '" + r.marker + "' (frame " + std::to_string(r.frame) + ") is on leg '" +
              r.leg + "', joint '" + r.joint + "'; the subject file " + model.source +
              " puts it on leg '" + spec.leg + "', joint '" + spec.joint + "'");
    Check(r.frame >= 0, "markers: negative frame number " + std::to_string(r.frame));
    frames = std::max(frames, r.frame + 1);
  }
  Check(frames >= 3, "markers: " + std::to_string(frames) + " frames; the fit needs at least 3");
  Check(std::any_of(rows.begin(), rows.end(), [](const MarkerRow& r) { return r.visible; }),
        "markers: no marker is visible in any of the " + std::to_string(frames) +
            " frames; expected a trial with markers found (visible 1)");
  out.time_s.assign(frames, std::nan(""));
  for (const MarkerRow& r : rows) out.time_s[r.frame] = r.time_s;
  for (int f = 0; f < frames; ++f) {
    Check(!std::isnan(out.time_s[f]), "markers: frame " + std::to_string(f) + " has no rows");
  }

  // Direction: the mean forward motion of every visible marker between its first and last
  // sighting, weighted by the time between them.
  double dx = 0;
  std::map<std::string, std::pair<const MarkerRow*, const MarkerRow*>> span;
  for (const MarkerRow& r : rows) {
    if (!r.visible) continue;
    auto& s = span[r.marker];
    if (!s.first || r.frame < s.first->frame) s.first = &r;
    if (!s.second || r.frame > s.second->frame) s.second = &r;
  }
  for (const auto& [name, s] : span) dx += s.second->x_mm - s.first->x_mm;
  out.right_to_left = dx < 0;
  // On a treadmill the markers barely move (or drift either way) while the belt carries the
  // stance feet backward: the feet's common velocity (the model's, from gait/treadmill.h) then
  // gives the direction.
  const double belt_velocity = model.belt_velocity_m_s;
  if (belt_velocity != 0) {
    out.right_to_left = belt_velocity > 0;
  } else if (std::abs(dx) < 10) {
    out.warnings.push_back("the markers barely move along the plane; direction taken as right");
  }
  const double sign = out.right_to_left ? -1.0 : 1.0;

  const int hip_frame = PlanarLegFrames::FromChain(model.chain).hip;
  bool level_trunk_assumed = false;
  std::vector<LegObservations> observations;
  for (const LegSpec& leg : model.legs) {
    LegObservations obs;
    obs.leg = leg.name;
    obs.time_s = out.time_s;
    std::vector<bool> own_hip(frames, false);
    std::string leg_markers;
    for (const MarkerSpec& m : model.markers) {
      if (m.leg == leg.name && m.frame != 0)
        leg_markers += (leg_markers.empty() ? "" : ", ") + m.name;
    }
    for (const MarkerRow& r : rows) {
      const MarkerSpec& spec = *spec_of.at(r.marker);
      if (!r.visible || spec.leg != leg.name) continue;
      if (spec.frame == 0) continue;  // a trunk marker: a hip observation, below
      if (std::isfinite(r.angle_deg) && spec.frame >= hip_frame) {
        obs.angles.push_back({r.frame, spec.frame, SegmentAngleInSagittal(r.angle_deg, sign)});
      }
      MarkerObservation m;
      m.frame = r.frame;
      m.chain_frame = spec.frame;
      m.offset_m = spec.offset_m;
      m.position_m = Eigen::Vector2d(sign * r.x_mm, r.y_mm) * kMmToM;
      m.confidence = r.confidence;
      obs.markers.push_back(m);
      // A doubtful own hip (low confidence, leg_fit.h) may be refused by the fit: the other
      // leg's hip stands in beside it.
      if (spec.frame <= hip_frame && spec.offset_m.isZero() &&
          !(options.check_doubtful_points && Doubtful(m, options)))
        own_hip[r.frame] = true;
    }
    Check(!obs.markers.empty(),
          "markers: leg '" + leg.name +
              "' has no visible marker in the whole trial (its markers: " +
              (leg_markers.empty() ? std::string("none in ") + model.source : leg_markers) +
              "); nothing to fit it to");
    for (const MarkerRow& r : rows) {
      const MarkerSpec& spec = *spec_of.at(r.marker);
      if (!r.visible || spec.leg == leg.name || spec.frame != hip_frame ||
          !spec.offset_m.isZero() || own_hip[r.frame]) {
        continue;
      }
      MarkerObservation m;
      m.frame = r.frame;
      m.chain_frame = hip_frame;
      m.position_m = Eigen::Vector2d(sign * r.x_mm, r.y_mm) * kMmToM;
      m.sigma_m = kOtherHipSigmaM;
      m.confidence = r.confidence;
      obs.markers.push_back(m);
      own_hip[r.frame] = true;
    }
    // A trunk marker (the robot's trunk tag) places the hip where neither hip marker is seen:
    // hip = marker − R(pitch)·offset, the offset being in the trunk's frame and the pitch the
    // tag's own orientation (a level trunk when the marker has none). Same looser sigma as the
    // other leg's hip: the trunk sits at another depth and flexes against the legs.
    for (const MarkerRow& r : rows) {
      const MarkerSpec& spec = *spec_of.at(r.marker);
      if (!r.visible || spec.frame != 0 || own_hip[r.frame]) continue;
      double pitch_rad = 0;
      if (std::isfinite(r.angle_deg)) {
        pitch_rad = SegmentAngleInSagittal(r.angle_deg, sign);
      } else if (!spec.offset_m.isZero()) {
        level_trunk_assumed = true;
      }
      MarkerObservation m;
      m.frame = r.frame;
      m.chain_frame = hip_frame;
      m.position_m = Eigen::Vector2d(sign * r.x_mm, r.y_mm) * kMmToM -
                     Eigen::Rotation2Dd(pitch_rad) * spec.offset_m;
      m.sigma_m = kOtherHipSigmaM;
      m.confidence = r.confidence;
      obs.markers.push_back(m);
    }
    observations.push_back(std::move(obs));
  }
  // The legs' fits share nothing (each its own markers and problem), so each runs on its own
  // thread: on 2 cores the fit stage of a two-legged trial takes half the time. Each leg's
  // result is its own solve's whatever the timing, and they are gathered in the subject's order.
  std::vector<std::future<LegFitResult>> fits;
  for (const LegObservations& obs : observations) {
    fits.push_back(std::async(std::launch::async,
                              [&model, &obs, &options] { return FitLeg(model.chain, obs, options); }));
  }
  for (std::size_t l = 0; l < fits.size(); ++l) {
    out.legs.push_back(fits[l].get());
    const LegFitResult& fitted = out.legs.back();
    const std::string& leg = model.legs[l].name;
    for (int s = 0; s < 3; ++s) {
      if (!fitted.length_fitted[s] && options.fit_link_lengths) {
        out.warnings.push_back("leg '" + leg + "': " + model.link_names[s] + " " +
                               fitted.length_notes[s]);
      }
    }
    if (!fitted.covariance_note.empty())
      out.warnings.push_back("leg '" + leg + "': " + fitted.covariance_note);
  }
  if (level_trunk_assumed) {
    out.warnings.push_back(
        "a trunk marker has no orientation (angle_deg); the hip is placed from it assuming a "
        "level trunk");
  }
  return out;
}

double TrialFrameRate(const TrialFit& fit) {
  return fit.time_s.size() > 1
             ? (fit.time_s.size() - 1) / (fit.time_s.back() - fit.time_s.front())
             : 0.0;
}

double TrialFitRmsMm(const TrialFit& fit) {
  double total_sq = 0;
  int total_n = 0;
  for (const LegFitResult& leg : fit.legs) {
    total_sq += leg.rms_m * leg.rms_m * leg.num_markers;
    total_n += leg.num_markers;
  }
  return total_n ? std::sqrt(total_sq / total_n) * kMToMm : 0.0;
}

std::vector<JointAngleRange> JointAngleRanges(const TrialFit& fit) {
  std::vector<JointAngleRange> ranges;
  for (const LegFitResult& leg : fit.legs) {
    // Observed frames only, per angle: where the frame's markers did not fix an angle, it holds
    // the prior's guess (pinned at a joint limit on dove_slow's far leg), not a measurement.
    double kmin = 1e9, kmax = -1e9, amin = 1e9, amax = -1e9;
    int bridged = 0;
    for (std::size_t k = 0; k < leg.q.size(); ++k) {
      if (k < leg.bridged.size() && leg.bridged[k]) ++bridged;
      const bool knee_seen = k >= leg.angle_bridged.size() || !leg.angle_bridged[k][1];
      const bool ankle_seen = k >= leg.angle_bridged.size() || !leg.angle_bridged[k][2];
      const Eigen::Vector3d& q = leg.q[k];
      if (knee_seen)
        kmin = std::min(kmin, q[1] * kRadToDeg), kmax = std::max(kmax, q[1] * kRadToDeg);
      if (ankle_seen)
        amin = std::min(amin, q[2] * kRadToDeg), amax = std::max(amax, q[2] * kRadToDeg);
    }
    const double share = leg.q.empty() ? 0.0 : static_cast<double>(bridged) / leg.q.size();
    ranges.push_back({leg.leg, kmin, kmax, amin, amax, kmin <= kmax && amin <= amax, kmin <= kmax,
                      amin <= amax, share});
  }
  return ranges;
}

}  // namespace gaitkit
