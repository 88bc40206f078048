#include "gaitkit/pipeline/trial_fit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "gaitkit/fit/planar_leg_model.h"
#include "gaitkit/geometry/planar_leg_ik.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/json_number.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

// The distal markers' common velocity along plane X (m/s) when it says treadmill: a backward
// (here: either sign) common velocity of the feet faster than 50 mm/s that beats rest, with
// the markers' net motion smaller than it. 0 otherwise.
double TreadmillFootVelocity(const Subject& subject, const std::vector<MarkerRow>& rows,
                             const std::vector<double>& time_s) {
  const TreadmillOptions defaults;
  std::map<std::string, int> distal_frame;
  std::map<std::string, std::string> distal;
  for (const MarkerSpec& m : subject.markers) {
    if (m.frame > 0 && (!distal_frame.count(m.leg) || m.frame > distal_frame[m.leg]))
      distal_frame[m.leg] = m.frame, distal[m.leg] = m.name;
  }
  const int n = static_cast<int>(time_s.size());
  std::map<std::string, std::vector<double>> x;
  double hip_first = 0, hip_last = 0;
  int hip_first_frame = n, hip_last_frame = -1;
  const int hip_frame = PlanarLegFrames::FromChain(subject.chain).hip;
  std::map<std::string, int> frame_of;
  for (const MarkerSpec& m : subject.markers) frame_of[m.name] = m.frame;
  for (const auto& [leg, name] : distal) x[name].assign(n, std::nan(""));
  for (const MarkerRow& r : rows) {
    if (!r.visible || r.frame < 0 || r.frame >= n) continue;
    if (x.count(r.marker)) x[r.marker][r.frame] = r.x_mm * kMmToM;
    const auto f = frame_of.find(r.marker);
    if (f != frame_of.end() && f->second <= hip_frame) {
      if (r.frame < hip_first_frame) hip_first_frame = r.frame, hip_first = r.x_mm * kMmToM;
      if (r.frame > hip_last_frame) hip_last_frame = r.frame, hip_last = r.x_mm * kMmToM;
    }
  }
  std::vector<std::vector<double>> paths;
  for (auto& [name, p] : x) paths.push_back(std::move(p));
  const CommonVelocity c = FindCommonVelocity(time_s, paths, defaults.match_speed_m_s,
                                              defaults.max_search_speed_m_s);
  if (std::abs(c.velocity_m_s) < defaults.min_belt_speed_m_s) return 0;
  if (hip_last_frame > hip_first_frame) {
    const double hip_speed =
        (hip_last - hip_first) / (time_s[hip_last_frame] - time_s[hip_first_frame]);
    if (std::abs(hip_speed) >= 0.5 * std::abs(c.velocity_m_s)) return 0;
  }
  return c.velocity_m_s;
}

// The other leg's hip stands in for a hidden hip with this uncertainty (pelvic roll and yaw
// move the two hips apart in the sagittal projection by about this much).
constexpr double kOtherHipSigmaM = 1e-3;

// The names of the three fitted links: the subject's leg segments in chain order (a subject
// without a segment entry for a link gets the link's row name).
std::vector<std::string> LinkNames(const Subject& subject) {
  std::vector<std::string> names;
  for (const SegmentSpec* s : LegSegments(subject)) names.push_back(s->name);
  const PlanarLegFrames frames = PlanarLegFrames::FromChain(subject.chain);
  for (int f : {frames.hip, frames.knee, frames.ankle}) {
    if (static_cast<int>(names.size()) < 3) names.push_back(subject.chain.FrameName(f) + "_link");
  }
  names.resize(3);
  return names;
}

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

TrialFit FitTrial(const Subject& subject, const std::vector<MarkerRow>& rows,
                  const LegFitOptions& options) {
  TrialFit out;
  std::map<std::string, const MarkerSpec*> spec_of;
  for (const MarkerSpec& m : subject.markers) spec_of[m.name] = &m;
  int frames = 0;
  for (const MarkerRow& r : rows) {
    Check(spec_of.count(r.marker), "markers: marker '" + r.marker + "' (frame " +
                                       std::to_string(r.frame) + ") is not in the subject file " +
                                       subject.file);
    // The row's own leg and joint columns must agree with the subject's marker set: a file
    // tracked with another marker layout would otherwise be fitted on the wrong joints.
    const MarkerSpec& spec = *spec_of.at(r.marker);
    Check((r.leg.empty() || r.leg == spec.leg) && (r.joint.empty() || r.joint == spec.joint),
          "markers: marker '" + r.marker + "' (frame " + std::to_string(r.frame) + ") is on leg '" +
              r.leg + "', joint '" + r.joint + "'; the subject file " + subject.file +
              " puts it on leg '" + spec.leg + "', joint '" + spec.joint + "'");
    Check(r.frame >= 0, "markers: negative frame number " + std::to_string(r.frame));
    frames = std::max(frames, r.frame + 1);
  }
  Check(frames >= 3, "markers: " + std::to_string(frames) + " frames; the fit needs at least 3");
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
  // stance feet backward: the feet's common velocity then gives the direction (gait/treadmill.h).
  const double belt_velocity = TreadmillFootVelocity(subject, rows, out.time_s);
  if (belt_velocity != 0) {
    out.right_to_left = belt_velocity > 0;
  } else if (std::abs(dx) < 10) {
    out.warnings.push_back("the markers barely move along the plane; direction taken as right");
  }
  const double sign = out.right_to_left ? -1.0 : 1.0;

  const int hip_frame = PlanarLegFrames::FromChain(subject.chain).hip;
  bool level_trunk_assumed = false;
  for (const LegSpec& leg : subject.legs) {
    LegObservations obs;
    obs.leg = leg.name;
    obs.time_s = out.time_s;
    std::vector<bool> own_hip(frames, false);
    std::string leg_markers;
    for (const MarkerSpec& m : subject.markers) {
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
      obs.markers.push_back(m);
      if (spec.frame <= hip_frame && spec.offset_m.isZero()) own_hip[r.frame] = true;
    }
    Check(!obs.markers.empty(),
          "markers: leg '" + leg.name +
              "' has no visible marker in the whole trial (its markers: " +
              (leg_markers.empty() ? std::string("none in ") + subject.file : leg_markers) +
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
      obs.markers.push_back(m);
    }
    out.legs.push_back(FitLeg(subject.chain, obs, options));
    const LegFitResult& fitted = out.legs.back();
    out.contacts.push_back(DetectContacts(out.time_s, fitted.foot_m, subject.contact));
    for (int s = 0; s < 3; ++s) {
      if (!fitted.length_fitted[s] && options.fit_link_lengths) {
        out.warnings.push_back("leg '" + leg.name + "': " + LinkNames(subject)[s] + " " +
                               fitted.length_notes[s]);
      }
    }
    if (!fitted.covariance_note.empty())
      out.warnings.push_back("leg '" + leg.name + "': " + fitted.covariance_note);
  }
  if (level_trunk_assumed) {
    out.warnings.push_back(
        "a trunk marker has no orientation (angle_deg); the hip is placed from it assuming a "
        "level trunk");
  }
  return out;
}

std::vector<JointRow> TrialJointRows(const TrialFit& fit) {
  std::vector<JointRow> rows;
  for (std::size_t f = 0; f < fit.time_s.size(); ++f) {
    for (std::size_t l = 0; l < fit.legs.size(); ++l) {
      const LegFitResult& leg = fit.legs[l];
      const double residual = leg.residual_m[f];
      JointRow r{static_cast<int>(f),
                 fit.time_s[f],
                 leg.leg,
                 leg.q[f][0] * kRadToDeg,
                 leg.q[f][1] * kRadToDeg,
                 leg.q[f][2] * kRadToDeg,
                 leg.hip_m[f].x() * kMToMm,
                 leg.hip_m[f].y() * kMToMm,
                 leg.foot_m[f].x() * kMToMm,
                 leg.foot_m[f].y() * kMToMm,
                 static_cast<bool>(fit.contacts[l].contact[f]),
                 std::isnan(residual) ? std::nan("") : residual * kMToMm,
                 static_cast<bool>(leg.bridged[f])};
      r.hip_sd_deg = leg.q_sd[f][0] * kRadToDeg;
      r.knee_sd_deg = leg.q_sd[f][1] * kRadToDeg;
      r.ankle_sd_deg = leg.q_sd[f][2] * kRadToDeg;
      rows.push_back(r);
    }
  }
  return rows;
}

namespace {

double MedianOf(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

nlohmann::json TrialFitJson(const Subject& subject, const TrialFit& fit) {
  nlohmann::json j;
  j["direction"] = fit.right_to_left ? "left" : "right";
  j["frames"] = fit.time_s.size();
  double total_sq = 0;
  int total_n = 0;
  const char* joints[3] = {"hip", "knee", "ankle"};
  const std::vector<std::string> names = LinkNames(subject);
  for (const LegFitResult& leg : fit.legs) {
    nlohmann::json l;
    for (int s = 0; s < 3; ++s) {
      l["link_lengths_mm"][names[s]] = leg.link_lengths_m[s] * kMToMm;
      l["link_lengths_sd_mm"][names[s]] = NumberOrNull(leg.link_lengths_sd_m[s] * kMToMm);
      l["link_lengths_status"][names[s]] =
          leg.length_notes[s].empty() ? std::string("fitted") : leg.length_notes[s];
    }
    l["fit_rms_mm"] = leg.rms_m * kMToMm;
    l["marker_residuals"] = leg.num_markers;
    l["frame_residual_median_mm"] = NumberOrNull(leg.residual_median_m * kMToMm);
    l["frames_with_high_residual"] = leg.high_residual_frames;
    l["gross_errors_rejected"] = leg.rejected_markers.size();
    int bridged = 0;
    for (bool b : leg.bridged) bridged += b;
    l["bridged_frames"] = bridged;
    // The angles' typical sd on frames where every marker was seen, and inside gaps.
    for (int q = 0; q < 3; ++q) {
      std::vector<double> seen, gap;
      for (std::size_t f = 0; f < leg.q_sd.size(); ++f) {
        const double sd = leg.q_sd[f][q] * kRadToDeg;
        if (std::isfinite(sd)) (leg.bridged[f] ? gap : seen).push_back(sd);
      }
      l["angle_sd_median_deg"][joints[q]] = {{"seen", NumberOrNull(MedianOf(seen))},
                                             {"bridged", NumberOrNull(MedianOf(gap))}};
    }
    if (!leg.covariance_note.empty()) l["covariance"] = leg.covariance_note;
    l["solver"] = {{"iterations", leg.iterations},
                   {"converged", leg.converged},
                   {"summary", leg.solver_summary}};
    j["legs"][leg.leg] = l;
    total_sq += leg.rms_m * leg.rms_m * leg.num_markers;
    total_n += leg.num_markers;
  }
  j["fit_rms_mm"] = total_n ? std::sqrt(total_sq / total_n) * kMToMm : 0.0;
  j["subject"] = subject.file;
  j["warnings"] = fit.warnings;
  j["units"] =
      "lengths mm; joints.csv angles are the DH joint variables θ2-θ4 in degrees, *_sd_deg their "
      "standard deviations; positions in the sagittal frame; fit_residual_mm is the frame's RMS "
      "marker residual; fit_rms_mm is over every marker residual (per leg, and of both legs); "
      "frames_with_high_residual: frames with a marker rejected as a gross error, or a frame "
      "residual above 3× the leg's median frame residual (and above the marker sigma)";
  return j;
}

TrialFit RunFit(const Subject& subject, const std::filesystem::path& markers_csv,
                const std::filesystem::path& out_dir, bool force) {
  return RunFit(subject, ReadMarkersCsv(markers_csv), out_dir, force);
}

TrialFit RunFit(const Subject& subject, const std::vector<MarkerRow>& rows,
                const std::filesystem::path& out_dir, bool force) {
  const std::filesystem::path joints = out_dir / "joints.csv", json = out_dir / "fit.json";
  if (!force) {
    for (const auto& p : {joints, json}) {
      Check(!std::filesystem::exists(p),
            p.string() + ": already exists; pass --force to overwrite it");
    }
  }
  TrialFit fit = FitTrial(subject, rows, subject.fit);
  AnalyseTrialGait(subject, rows, &fit);  // joints.csv's contacts as `gaitkit run` finds them
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  Check(!ec, out_dir.string() + ": cannot create the output folder: " + ec.message());
  WriteFileAtomically(joints, JointsCsv(TrialJointRows(fit), /*with_sd=*/true), force);
  WriteFileAtomically(json, TrialFitJson(subject, fit).dump(2) + "\n", force);
  return fit;
}

}  // namespace gaitkit
