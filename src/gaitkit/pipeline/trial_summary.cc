#include "gaitkit/pipeline/trial_summary.h"

#include <cmath>
#include <cstdio>

#include "gaitkit/camera/scale_plane.h"
#include "gaitkit/gait/table1_row.h"
#include "gaitkit/pipeline/treadmill_summary.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "gaitkit/util/json_number.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

// Quality thresholds for summary.json's warnings (stated there too).
// Markers hidden by the body or the other leg count as not tracked: the bundled samples show
// 72-88 % of marker-frames, so only under 60 % says the tracking itself is failing.
constexpr double kLowTrackedFraction = 0.6;
constexpr double kHighFitRmsFactor = 3.0;  // fit RMS over 3 × the markers' sigma
// A leg whose pose the fit's prior bridged (the frame's markers did not determine every joint
// angle, fit/pose_determination.h) in more than this share of the frames: its angles there
// are guesses, and its summary ranges exclude them.
constexpr double kHighBridgedFraction = 0.2;

}  // namespace

std::vector<std::string> TrialQualityWarnings(const Subject& subject, double tracked_fraction,
                                              const TrialFit& fit) {
  const double fit_rms_mm = TrialFitRmsMm(fit);
  std::vector<std::string> warnings;
  if (tracked_fraction < kLowTrackedFraction) {
    char w[160];
    std::snprintf(w, sizeof w, "low tracked fraction: %.1f %% of marker-frames were seen",
                  100 * tracked_fraction);
    warnings.push_back(w);
  }
  if (fit_rms_mm > kHighFitRmsFactor * subject.fit.marker_sigma_m * kMToMm) {
    char w[200];
    std::snprintf(w, sizeof w,
                  "high fit residual: %.2f mm RMS, over %.0f × the markers' %.2f mm sigma "
                  "(wrong subject file, lateral offsets or calibration?)",
                  fit_rms_mm, kHighFitRmsFactor, subject.fit.marker_sigma_m * kMToMm);
    warnings.push_back(w);
  }
  for (const JointAngleRange& range : JointAngleRanges(fit)) {
    if (range.bridged_fraction <= kHighBridgedFraction) continue;
    char w[240];
    std::snprintf(w, sizeof w,
                  "leg '%s' bridged in %.1f %% of its frames (over %.0f %%): its markers there "
                  "did not determine every joint angle, so the fit's prior gives them; its "
                  "ranges and cycles use the observed frames only",
                  range.leg.c_str(), 100 * range.bridged_fraction, 100 * kHighBridgedFraction);
    warnings.push_back(w);
  }
  return warnings;
}

nlohmann::json TrialSummaryJson(const TrialResults& r, const SummarySources& sources,
                                double tracked_fraction,
                                const std::vector<std::string>& warnings) {
  const Subject& subject = *r.subject;
  const TrialFit& fit = *r.fit;
  const GaitAnalysis& gait = *r.gait;
  const bool from_video = r.track.has_value();
  nlohmann::json s;
  s["gaitkit_version"] = GAITKIT_VERSION;
  s["subject"] = sources.subject.string();
  s["video"] = from_video ? sources.video.string() : "";
  s["markers"] = sources.markers.string();
  s["camera"] = sources.camera.string();  // the report shows the calibration's quality
  s["plane"] = sources.plane.string();
  s["fps"] = from_video ? r.track->fps : TrialFrameRate(fit);
  s["frames"] = fit.time_s.size();
  s["direction"] = fit.right_to_left ? "left" : "right";
  for (const LegFitResult& leg : fit.legs) {
    const nlohmann::json lengths = LinkLengthsJson(subject, leg);
    s["link_lengths_mm"][leg.leg] = lengths["link_lengths_mm"];
    s["link_lengths_sd_mm"][leg.leg] = lengths["link_lengths_sd_mm"];
  }
  // The calibration's share of each length's uncertainty (plane.yaml's scale SD, from the
  // board pose). It is common to every length of the trial, so unlike the fit's SD it does not
  // shrink over frames or strides; null when the plane file does not state it.
  const double scale_sd =
      r.plane && std::isfinite(r.plane->scale_relative_sd) ? r.plane->scale_relative_sd : kNaN;
  s["plane_scale_relative_sd"] = NumberOrNull(scale_sd);
  for (const auto& [leg, links] : s["link_lengths_mm"].items()) {
    for (const auto& [link, length] : links.items()) {
      s["link_lengths_calibration_sd_mm"][leg][link] =
          NumberOrNull(length.is_number() ? length.get<double>() * scale_sd : kNaN);
    }
  }
  s["gait"] = GaitJson(gait);
  nlohmann::json bridged_share = nlohmann::json::object();
  for (const JointAngleRange& range : JointAngleRanges(fit)) {
    // Each angle's range over the frames that observed it; null where none did.
    auto limit = [](bool seen, double v) { return seen ? nlohmann::json(v) : nlohmann::json(); };
    const bool k = range.knee_observed, a = range.ankle_observed;
    s["angles_deg"][range.leg] = {
        {"knee", {{"min", limit(k, range.knee_min_deg)}, {"max", limit(k, range.knee_max_deg)}}},
        {"ankle",
         {{"min", limit(a, range.ankle_min_deg)}, {"max", limit(a, range.ankle_max_deg)}}}};
    bridged_share[range.leg] = range.bridged_fraction;
  }
  if (r.treadmill) {
    s["treadmill"] = TreadmillJson(*r.treadmill);
    if (r.treadmill->treadmill) {
      s["gait"]["definitions"] =
          s["gait"]["definitions"].get<std::string>() + kTreadmillGaitDefinitions;
    }
  }
  if (r.incline_deg) {
    s["incline"] = {
        {"stated_deg", *r.incline_deg},
        {"fitted_tilt_deg", gait.floor.TiltRad() * kRadToDeg},
        {"definitions",
         "strides and lengths are along the levelled floor (the ramp); the energy model's hip "
         "path is the levelled one turned back by the stated incline, so gravity is true "
         "vertical; a warning when the fitted tilt is more than 1 deg from the stated one"}};
  }
  if (!r.trial.is_null()) s["trial"] = r.trial;
  if (r.plane) {
    s["calibration"] = {{"method", IsScaleOnly(*r.plane) ? "scale_only" : "board"},
                        {"plane", r.plane->board_spec}};
    if (IsScaleOnly(*r.plane)) s["calibration"]["uncorrected"] = ScaleOnlyLimitations(*r.plane);
  }
  s["energy"] = EnergyJson(*r.energy);
  if (r.treadmill && r.treadmill->treadmill) {
    s["energy"]["definitions"] =
        s["energy"]["definitions"].get<std::string>() + kTreadmillEnergyDefinitions;
  }
  s["table1"] = Table1Json(MakeTable1Row(gait.summary, subject.mass_kg));
  s["quality"] = {
      {"tracked_fraction", tracked_fraction},
      {"fit_rms_mm", NumberOrNull(TrialFitRmsMm(fit))},
      {"strides_used", gait.strides.size()},
      {"strides_dropped", gait.dropped_strides},
      {"strides_kept_out", gait.kept_out.size()},
      {"bridged_fraction", bridged_share},
      {"warnings", warnings},
      {"thresholds",
       "warnings for fewer than 2 whole strides, under 60 % of marker-frames "
       "tracked (hidden markers count as untracked), a fit RMS over 3 × the markers' sigma, a "
       "leg bridged in over 20 % of its frames, and strides kept out of the means"}};
  return s;
}

namespace {
nlohmann::json ColourRuleJson(const ColorRule& r) {
  return {{"hue", r.hue}, {"hue_tol", r.hue_tol}, {"sat_min", r.sat_min}, {"val_min", r.val_min}};
}
}  // namespace

nlohmann::json TrackJson(const std::filesystem::path& video, const TrackReport& report) {
  // The colour gates the tracker used, per coloured marker (issue 12: learned from the video).
  nlohmann::json gates = nlohmann::json::array();
  for (const LearnedColourGate& g : report.colour_gates) {
    gates.push_back({{"marker", g.marker},
                     {"nominal", ColourRuleJson(g.nominal)},
                     {"used", ColourRuleJson(g.used)},
                     {"learned", g.learned},
                     {"size_share", g.size_share},
                     {"frames", g.frames},
                     {"background_share", g.background_share},
                     {"matches_background", g.matches_background}});
  }
  return {{"video", video.string()},
          {"colour_gates", {{"frames_examined", report.colour_learning_frames},
                            {"hue_shift", report.colour_hue_shift},
                            {"markers", gates}}},
          {"apriltag_quad_decimate", report.apriltag_quad_decimate},
          {"fps", report.fps},
          {"frames_read", report.frames_read},
          {"frames_expected", report.frames_expected},
          {"tracked_fraction", report.tracked_fraction},
          {"warnings", report.warnings}};
}

}  // namespace gaitkit
