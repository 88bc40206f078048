#include "gaitkit/pipeline/synth_run.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "gaitkit/dynamics/metabolic.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/synth/synthetic_motion.h"
#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/progress.h"
#include "gaitkit/util/units.h"
#include "gaitkit/video/piped_video_writer.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

// A marker counts as visible when at least this share of its area can be seen: enough for a
// detector to find its centre, too little to be sure of it below that.
constexpr double kVisibleFraction = 0.6;

nlohmann::json PoseJson(const Eigen::Isometry3d& camera_from_x) {
  const Eigen::AngleAxisd aa(camera_from_x.linear());
  const Eigen::Vector3d rvec = aa.angle() * aa.axis();
  const Eigen::Vector3d t = camera_from_x.translation() * kMToMm;
  return {{"rvec", {rvec.x(), rvec.y(), rvec.z()}}, {"tvec_mm", {t.x(), t.y(), t.z()}}};
}

void WriteImage(const fs::path& path, const cv::Mat& image, bool force) {
  std::vector<uchar> bytes;
  // JPEG at quality 95, like a good camera's stills; PNG of noisy images is ten times larger.
  Check(cv::imencode(path.extension().string(), image, bytes, {cv::IMWRITE_JPEG_QUALITY, 95}),
        path.string() + ": cannot encode");
  WriteFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), force);
}

// Sagittal coordinates as DESIGN.md §2 reports them: the plane frame, turned 180° about Y for
// a subject walking right to left.
// A treadmill's belt and a ramp's incline act first (scene_geometry.h), at time t.
Eigen::Vector2d ReportedSagittal(const SceneGeometry& g, const Eigen::Vector2d& p_gait, double t) {
  const Eigen::Vector3d p = g.SagittalToPlane(g.OnBelt(p_gait, t), 0);
  return {g.Scene().motion.right_to_left ? -p.x() : p.x(), p.y()};
}

// The true orientation of a tag marker at frame f: its x axis in the plane frame, as the
// renderer lays it (synth/subject_shapes.cc: along the X axis of the frame the tag is fixed
// to, or along the direction of travel for a trunk tag), counter-clockwise from plane X.
double TagAngleInPlaneRad(const SceneRenderer& renderer, const MarkerSpec& spec, int f) {
  const SceneGeometry& g = renderer.Geometry();
  const double t = renderer.Scene().FrameTime(f);
  const Eigen::Vector3d axis =
      spec.frame == 0 ? Eigen::Vector3d(g.SagittalToPlane({1, 0}, 0) - g.SagittalToPlane({0, 0}, 0))
                      : g.FrameAxisInPlane(g.LegFrames(g.LegIndex(spec.leg), t), spec.frame);
  return std::atan2(axis.y(), axis.x());
}

}  // namespace

nlohmann::json TruthSummary(const LoadedScene& loaded, const SceneRenderer& renderer,
                            double tracked_fraction) {
  const SynthScene& scene = loaded.scene;
  const SyntheticGait& gait = renderer.Gait();
  const int frames = renderer.NumFrames();
  // The clip lasts `strides` stride durations; the footfall that closes the last stride lands
  // exactly at its end, just after the last frame.
  const double duration = scene.motion.strides * gait.Parameters().StrideDurationS() + 1e-9;
  const auto events = gait.Events(0.0, duration);
  // Strides from consecutive touchdowns of each foot, inside the clip.
  std::vector<double> stride_len, stride_time, duty;
  double contact_sum = 0;
  int contacts = 0;
  std::vector<const GaitEvent*> last_touchdown(SyntheticGait::kNumLegs, nullptr);
  for (const GaitEvent& e : events) {
    if (e.touchdown) {
      if (const GaitEvent* prev = last_touchdown[e.leg]) {
        stride_len.push_back(e.foot_x_m - prev->foot_x_m);
        stride_time.push_back(e.time_s - prev->time_s);
        for (const GaitEvent& lo : events) {
          if (lo.leg == e.leg && !lo.touchdown && lo.time_s > prev->time_s &&
              lo.time_s < e.time_s) {
            duty.push_back((lo.time_s - prev->time_s) / (e.time_s - prev->time_s));
            contact_sum += lo.time_s - prev->time_s;
            ++contacts;
          }
        }
      }
      last_touchdown[e.leg] = &e;
    }
  }
  std::vector<double> step_len;
  const GaitEvent* previous = nullptr;
  for (const GaitEvent& e : events) {
    if (!e.touchdown) continue;
    if (previous && previous->leg != e.leg) step_len.push_back(e.foot_x_m - previous->foot_x_m);
    previous = &e;
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
  };
  // Double support: the share of time both feet are down, sampled finely over the clip.
  int both = 0, samples = 0;
  for (double t = 0; t < duration; t += 1e-4, ++samples)
    both += gait.InStance(0, t) && gait.InStance(1, t);

  nlohmann::json link_lengths, angles;
  for (const LegSpec& leg : scene.subject.legs) {
    for (const SegmentSpec& s : loaded.subject.segments) {
      if (s.frame > 0)
        link_lengths[leg.name][s.name] = scene.subject.chain.LinkLength(s.frame) * kMToMm;
    }
  }
  std::vector<double> times;
  for (int f = 0; f < frames; ++f) times.push_back(scene.FrameTime(f));
  for (int leg = 0; leg < SyntheticGait::kNumLegs; ++leg) {
    double kmin = 1e9, kmax = -1e9, amin = 1e9, amax = -1e9;
    for (double t : times) {
      const Eigen::Vector3d q = gait.JointAnglesAt(leg, t) * kRadToDeg;
      kmin = std::min(kmin, q[1]), kmax = std::max(kmax, q[1]);
      amin = std::min(amin, q[2]), amax = std::max(amax, q[2]);
    }
    angles[scene.subject.legs[leg].name] = {{"knee", {{"min", kmin}, {"max", kmax}}},
                                            {"ankle", {{"min", amin}, {"max", amax}}}};
  }

  const LegModel model = BuildLegModel(loaded.subject, scene.subject.chain);
  const TrialEnergetics energetics =
      ComputeTrialEnergetics(model, SampleSyntheticMotion(gait, times));
  const double contact_time = contacts ? contact_sum / contacts : gait.Parameters().ContactTimeS();
  const double metabolic = MetabolicPowerW(loaded.subject.cost_coefficient_j_per_n,
                                           loaded.subject.WeightN(), contact_time);
  const double mechanical = energetics.MechanicalPowerW();
  const double stride_length = mean(stride_len), stride_frequency = 1.0 / mean(stride_time);
  const double velocity = stride_length * stride_frequency;
  return {
      {"fps", scene.camera.fps},
      {"frames", frames},
      {"direction", scene.motion.right_to_left ? "left" : "right"},
      {"link_lengths_mm", link_lengths},
      {"gait",
       {{"stride_length_mm", stride_length * kMToMm},
        {"step_length_mm", mean(step_len) * kMToMm},
        {"stride_frequency_hz", stride_frequency},
        {"velocity_mm_s", velocity * kMToMm},
        {"duty_factor", mean(duty)},
        {"double_support_fraction", samples ? double(both) / samples : 0.0},
        {"strides", static_cast<int>(stride_len.size())},
        {"definitions",
         "stride: touchdown to next touchdown of the same foot; step: touchdown to the next "
         "touchdown of the other foot; duty factor: stance time / stride time; double support: "
         "share of the clip with both feet down"}}},
      {"angles_deg", angles},
      {"energy",
       {{"mean_kinetic_energy_mj", energetics.mean_kinetic_j * kJToMj},
        {"mechanical_power_mw", mechanical * kWToMw},
        {"contact_time_s", contact_time},
        {"metabolic_power_w", metabolic},
        {"efficiency", Efficiency(mechanical, metabolic)},
        {"definitions",
         "kinetic energy: trunk and both legs, mean over the frames; mechanical power: the sum of "
         "positive increments of whole-body KE + PE between frames, over the clip's duration; "
         "metabolic power: Roberts et al. 1998 (eq. 9) with the contact time"}}},
      {"table1",
       {{"step_length_mm", stride_length * kMToMm},
        {"step_frequency_hz", stride_frequency},
        {"step_velocity_mm_s", velocity * kMToMm},
        {"mass_g", loaded.subject.mass_kg * kKgToG}}},
      {"quality",
       {{"tracked_fraction", tracked_fraction},
        {"fit_rms_mm", 0.0},
        {"warnings", nlohmann::json::array()}}}};
}

SynthReport RunSynth(const LoadedScene& loaded, const SynthOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const SceneRenderer renderer(loaded.scene);  // checks the scene before anything is written
  const SynthScene& scene = loaded.scene;
  const fs::path dir = options.out_dir;
  const fs::path video = dir / "video.mp4", markers_csv = dir / "truth_markers.csv",
                 joints_csv = dir / "truth_joints.csv", truth_json = dir / "truth.json",
                 plane_image = dir / "plane_board.jpg", views_dir = dir / "calibration";
  std::vector<fs::path> outputs = {video, markers_csv, joints_csv, truth_json, plane_image};
  for (int v = 0; v < scene.calibration.views; ++v) {
    char name[32];
    std::snprintf(name, sizeof name, "view_%02d.jpg", v);
    outputs.push_back(views_dir / name);
  }
  if (!options.force) {
    for (const fs::path& p : outputs) {
      Check(!fs::exists(p), p.string() + ": already exists; pass --force to overwrite it");
    }
  }
  std::error_code ec;
  fs::create_directories(views_dir, ec);
  Check(!ec, views_dir.string() + ": cannot create the output folder: " + ec.message());

  // The video goes to a temporary name and is moved into place once complete.
  const fs::path video_tmp = dir / "video.tmp-gaitkit.mp4";
  // Encoded by x264 (preset medium) through ffmpeg at the scene's CRF (imaging.crf; the
  // stress scenes span 18-30), else at 23, the CRF OpenCV's avc1 writer used for every earlier
  // scene. Not through OpenCV's writer any more: inside gaitkit its output for identical frames
  // changed from run to run (three different encodings of tests/data/scenes/
  // dove_long_legs_fast.yaml in a row, pixels up to 44 levels apart; the frames themselves
  // byte-identical), so a rendered test scene was a different video each run and its duty
  // factor moved 0.012 (a CI run failed at 0.0203 over a 0.02 tolerance). ffmpeg's x264 gives
  // the same bytes for the same frames.
  const cv::Size frame_size(scene.camera.model.width_px, scene.camera.model.height_px);
  VideoEncoderOptions encoder;
  encoder.preset = "medium";
  if (scene.imaging.crf > 0) encoder.crf = scene.imaging.crf;  // else its default, 23
  PipedVideoWriter piped(video_tmp, frame_size, scene.camera.fps, encoder);
  std::vector<MarkerRow> marker_rows;
  std::vector<JointRow> joint_rows;
  int visible = 0;
  const int frames = renderer.NumFrames();
  Progress progress("synth " + scene.name, frames);
  for (int f = 0; f < frames; ++f) {
    FrameTruth truth;
    const cv::Mat image = renderer.RenderFrame(f, &truth);
    piped.Write(image);
    for (const MarkerTruth& m : truth.markers) {
      const MarkerSpec& spec = scene.subject.markers[m.marker];
      const bool seen = m.in_image && m.visible_fraction >= kVisibleFraction;
      visible += seen;
      marker_rows.push_back({f, truth.time_s, spec.name, spec.leg, spec.joint, m.pixel.x(),
                             m.pixel.y(), m.position_in_plane_m.x() * kMToMm,
                             m.position_in_plane_m.y() * kMToMm, seen, m.visible_fraction});
      if (spec.tag)
        marker_rows.back().angle_deg = TagAngleInPlaneRad(renderer, spec, f) * kRadToDeg;
    }
    for (int leg = 0; leg < SyntheticGait::kNumLegs; ++leg) {
      const LegTruth& l = truth.legs[leg];
      const Eigen::Vector2d hip =
          ReportedSagittal(renderer.Geometry(), l.hip_sagittal_m, truth.time_s) * kMToMm;
      const Eigen::Vector2d foot =
          ReportedSagittal(renderer.Geometry(), l.foot_sagittal_m, truth.time_s) * kMToMm;
      joint_rows.push_back({f, truth.time_s, scene.subject.legs[leg].name, l.q[0] * kRadToDeg,
                            l.q[1] * kRadToDeg, l.q[2] * kRadToDeg, hip.x(), hip.y(), foot.x(),
                            foot.y(), l.contact, 0.0});
    }
    progress.Update(f + 1);
  }
  piped.Close();
  fs::rename(video_tmp, video, ec);
  Check(!ec, video.string() + ": cannot move the finished video into place: " + ec.message());

  nlohmann::json truth;
  truth["gaitkit_version"] = GAITKIT_VERSION;
  truth["scene"] = scene.name;
  truth["video"] = "video.mp4";
  truth["seed"] = scene.imaging.seed;
  const CameraModel& cam = scene.camera.model;
  truth["camera"] = {{"image_width", cam.width_px},
                     {"image_height", cam.height_px},
                     {"fps", scene.camera.fps},
                     {"camera_matrix", {{cam.fx, 0, cam.cx}, {0, cam.fy, cam.cy}, {0, 0, 1}}},
                     {"distortion_coefficients",
                      {cam.distortion[0], cam.distortion[1], cam.distortion[2], cam.distortion[3],
                       cam.distortion[4]}}};
  truth["plane"] = PoseJson(scene.camera.camera_from_plane);
  truth["plane"]["frame"] = "X right along the walking plane, Y up, Z toward the camera; mm";
  truth["board"] = {{"type", "checkerboard"},
                    {"inner_corners", {scene.calibration.board_cols, scene.calibration.board_rows}},
                    {"square_mm", scene.calibration.square_m * kMToMm}};
  const BoardView plane_view = renderer.PlaneBoardView();
  WriteImage(plane_image, plane_view.image, options.force);
  truth["plane_board"] = PoseJson(plane_view.camera_from_board);
  truth["plane_board"]["image"] = "plane_board.jpg";
  truth["plane_board"]["corner0_in_plane_mm"] = {
      scene.calibration.plane_board_corner0_m.x() * kMToMm,
      scene.calibration.plane_board_corner0_m.y() * kMToMm};
  const std::vector<BoardView> views = renderer.CalibrationViews();
  for (std::size_t v = 0; v < views.size(); ++v) {
    WriteImage(outputs[5 + v], views[v].image, options.force);
    nlohmann::json entry = PoseJson(views[v].camera_from_board);
    entry["image"] = fs::relative(outputs[5 + v], dir).string();
    truth["calibration_views"].push_back(entry);
  }
  const PostureSpec& posture = scene.motion.posture;
  truth["gait_requested"] = {{"stride_length_mm", scene.motion.gait.stride_length_m * kMToMm},
                             {"stride_frequency_hz", scene.motion.gait.stride_frequency_hz},
                             {"duty_factor", scene.motion.gait.duty_factor},
                             {"strides", scene.motion.strides},
                             {"direction", scene.motion.right_to_left ? "left" : "right"},
                             {"hip_height_mm", renderer.Gait().HipHeightM() * kMToMm},
                             {"clearance_mm", posture.clearance_m * kMToMm}};
  for (const GaitEvent& e : renderer.Gait().Events(
           0.0, scene.motion.strides * scene.motion.gait.StrideDurationS() + 1e-9)) {
    const Eigen::Vector2d foot =
        ReportedSagittal(renderer.Geometry(), {e.foot_x_m, 0.0}, e.time_s) * kMToMm;
    truth["events"].push_back({{"leg", scene.subject.legs[e.leg].name},
                               {"type", e.touchdown ? "touchdown" : "liftoff"},
                               {"time_s", e.time_s},
                               {"foot_x_mm", foot.x()}});
  }
  if (scene.motion.belt_speed_m_s > 0) {
    truth["treadmill"] = {{"belt_speed_mm_s", scene.motion.belt_speed_m_s * kMToMm},
                          {"definitions",
                           "the belt carries the floor backward; the gait and its truth are "
                           "relative to the belt (stride length = belt speed x stride time + "
                           "hip drift)"}};
    if (scene.motion.belt_change_s >= 0) {
      truth["treadmill"]["belt_change_s"] = scene.motion.belt_change_s;
      truth["treadmill"]["belt_speed_after_mm_s"] = scene.motion.belt_speed_after_m_s * kMToMm;
    }
  }
  if (scene.motion.incline_rad != 0) truth["incline_deg"] = scene.motion.incline_rad * kRadToDeg;
  const double tracked = marker_rows.empty() ? 0.0 : double(visible) / marker_rows.size();
  truth["summary"] = TruthSummary(loaded, renderer, tracked);
  truth["summary"]["video"] = "video.mp4";
  truth["summary"]["gaitkit_version"] = GAITKIT_VERSION;
  truth["visible_rule"] =
      "visible = in the image and at least 60 % of the marker's area unoccluded; "
      "confidence = that visible share";

  WriteFileAtomically(markers_csv, MarkersCsv(marker_rows), options.force);
  WriteFileAtomically(joints_csv, JointsCsv(joint_rows), options.force);
  WriteFileAtomically(truth_json, truth.dump(2) + "\n", options.force);

  SynthReport report;
  report.frames = frames;
  report.render_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.files = outputs;
  return report;
}

CameraModel TruthCamera(const nlohmann::json& truth) {
  CameraModel camera;
  const auto& c = truth.at("camera");
  camera.width_px = c.at("image_width");
  camera.height_px = c.at("image_height");
  camera.fx = c.at("camera_matrix")[0][0];
  camera.fy = c.at("camera_matrix")[1][1];
  camera.cx = c.at("camera_matrix")[0][2];
  camera.cy = c.at("camera_matrix")[1][2];
  for (int i = 0; i < 5; ++i) camera.distortion[i] = c.at("distortion_coefficients")[i];
  return camera;
}

WalkingPlane TruthWalkingPlane(const nlohmann::json& truth) {
  WalkingPlane plane;
  plane.camera = TruthCamera(truth);
  const auto& p = truth.at("plane");
  const Eigen::Vector3d rvec(p.at("rvec")[0], p.at("rvec")[1], p.at("rvec")[2]);
  const Eigen::Vector3d tvec(p.at("tvec_mm")[0], p.at("tvec_mm")[1], p.at("tvec_mm")[2]);
  plane.camera_from_plane.linear() =
      Eigen::AngleAxisd(rvec.norm(), rvec.normalized()).toRotationMatrix();
  plane.camera_from_plane.translation() = tvec * kMmToM;
  return plane;
}

WalkingPlane ReadTruthWalkingPlane(const std::filesystem::path& truth_json) {
  std::ifstream in(truth_json);
  Check(static_cast<bool>(in), truth_json.string() + ": cannot be read");
  try {
    return TruthWalkingPlane(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception& e) {
    throw Error(truth_json.string() + ": not a synth truth.json (" + e.what() + ")");
  }
}

}  // namespace gaitkit
