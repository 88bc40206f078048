#include "gaitkit/config/scene_config.h"

#include <cmath>
#include <regex>

#include "gaitkit/util/error.h"
#include "gaitkit/util/units.h"
#include "gaitkit/util/yaml_reader.h"

namespace gaitkit {
namespace {

Eigen::Vector3d Vec3Mm(const YamlReader& node, const std::string& what) {
  const std::vector<double> v = node.Numbers(3, what + " [x, y, z] in mm");
  return Eigen::Vector3d(v[0], v[1], v[2]) * kMmToM;
}

void ParseSubjectSection(const YamlReader& node, const std::filesystem::path& scene_dir,
                         LoadedScene* out) {
  node.CheckKeys({"file", "style", "link_lengths_mm", "mass_g", "markers", "trunk_length_mm",
                  "trunk_half_width_mm"});
  const std::filesystem::path file = scene_dir / node["file"].String();
  out->subject = LoadSubject(file);
  if (auto lengths = node.Optional("link_lengths_mm")) {
    for (const std::string& segment : lengths->Keys()) {
      const double length = (*lengths)[segment].PositiveNumber("a link length in mm, > 0");
      bool known = false;
      for (const SegmentSpec& s : out->subject.segments)
        known = known || (s.name == segment && s.frame > 0);
      if (!known) (*lengths)[segment].Fail("the subject has no leg segment '" + segment + "'");
      out->subject = WithLinkLength(out->subject, segment, length * kMmToM);
    }
  }
  if (auto mass = node.Optional("mass_g")) {
    out->subject.mass_kg = mass->PositiveNumber("a body mass in g, > 0") * kGToKg;
  }
  if (auto markers = node.Optional("markers")) {
    out->subject.markers = ParseMarkerSet(*markers, out->subject);
  }
  SceneSubject& s = out->scene.subject;
  s.chain = out->subject.chain;
  s.legs = out->subject.legs;
  s.markers = out->subject.markers;
  if (s.legs.size() != 2) node["file"].Fail("a scene needs a subject with exactly two legs");
  const std::string style = node.Has("style") ? node["style"].String() : "bird";
  if (style == "bird") {
    s.style = BodyStyle::kBird;
  } else if (style == "robot") {
    s.style = BodyStyle::kRobot;
  } else {
    node["style"].Fail("expected 'bird' or 'robot', got '" + style + "'");
  }
  s.trunk_length_m = 0.1;
  for (const SegmentSpec& seg : out->subject.segments) {
    if (seg.frame == 0) s.trunk_length_m = seg.length_m;
  }
  if (auto t = node.Optional("trunk_length_mm"))
    s.trunk_length_m = t->PositiveNumber("mm") * kMmToM;
  s.trunk_half_width_m = 0.2 * s.trunk_length_m;
  if (auto t = node.Optional("trunk_half_width_mm")) {
    s.trunk_half_width_m = t->PositiveNumber("a half width in mm, > 0") * kMmToM;
  }
}

void ParseGaitSection(const YamlReader& node, LoadedScene* out) {
  node.CheckKeys({"preset", "stride_length_mm", "stride_frequency_hz", "duty_factor", "strides",
                  "direction", "start_x_mm", "posture", "treadmill", "incline_deg"});
  SceneMotion& m = out->scene.motion;
  if (auto preset = node.Optional("preset")) {
    for (const char* key : {"stride_length_mm", "stride_frequency_hz", "duty_factor"}) {
      if (node.Has(key)) node[key].Fail("give either preset or the gait values, not both");
    }
    const std::string name = preset->String();
    bool found = false;
    for (const GaitSpec& g : out->subject.gaits) {
      if (g.name == name) m.gait = g.parameters, found = true;
    }
    if (!found) preset->Fail("the subject file has no gait '" + name + "' (see its gaits:)");
  } else {
    m.gait.stride_length_m =
        node["stride_length_mm"].PositiveNumber("a stride length in mm") * kMmToM;
    m.gait.stride_frequency_hz = node["stride_frequency_hz"].PositiveNumber("a frequency in Hz");
    m.gait.duty_factor = node["duty_factor"].PositiveNumber("a duty factor in (0, 1)");
    if (m.gait.duty_factor >= 1) node["duty_factor"].Fail("expected a duty factor in (0, 1)");
  }
  m.strides = node["strides"].Integer("a whole number of strides >= 1");
  if (m.strides < 1) node["strides"].Fail("expected a whole number of strides >= 1");
  const std::string direction = node["direction"].String();
  if (direction != "right" && direction != "left") {
    node["direction"].Fail("expected 'right' (walking toward the image's right) or 'left', got '" +
                           direction + "'");
  }
  m.right_to_left = direction == "left";
  m.start_x_m = node["start_x_mm"].Number("the hip's X in the plane at t = 0, mm") * kMmToM;
  if (auto t = node.Optional("treadmill")) {
    // {belt_speed_mm_s: V, change_at_s: T, speed_after_mm_s: V2}: the belt under the gait.
    t->CheckKeys({"belt_speed_mm_s", "change_at_s", "speed_after_mm_s"});
    m.belt_speed_m_s = (*t)["belt_speed_mm_s"].PositiveNumber("a belt speed in mm/s, > 0") * kMmToM;
    if (t->Has("change_at_s") != t->Has("speed_after_mm_s"))
      t->Fail("change_at_s and speed_after_mm_s go together");
    if (t->Has("change_at_s")) {
      m.belt_change_s = (*t)["change_at_s"].NonNegativeNumber("a time in s, >= 0");
      m.belt_speed_after_m_s =
          (*t)["speed_after_mm_s"].PositiveNumber("a belt speed in mm/s, > 0") * kMmToM;
    }
  }
  if (auto inc = node.Optional("incline_deg")) {
    m.incline_rad = inc->Number("a ramp angle in degrees, rising along travel") * kDegToRad;
    if (std::abs(m.incline_rad) > 30 * kDegToRad) inc->Fail("expected an incline within ±30 deg");
  }
  if (auto p = node.Optional("posture")) {
    p->CheckKeys({"hip_height_mm", "tarsus_touchdown_deg", "tarsus_liftoff_deg", "swing_tuck_deg",
                  "clearance_mm", "hip_bob_mm", "hip_surge_mm", "swing_profile"});
    PostureSpec& ps = m.posture;
    auto mm = [&](const char* key, double* value) {
      if (p->Has(key)) *value = (*p)[key].NonNegativeNumber("a length in mm, >= 0") * kMmToM;
    };
    auto deg = [&](const char* key, double* value) {
      if (p->Has(key)) *value = (*p)[key].Number("an angle in degrees") * kDegToRad;
    };
    mm("hip_height_mm", &ps.hip_height_m);
    mm("clearance_mm", &ps.clearance_m);
    mm("hip_bob_mm", &ps.hip_bob_m);
    mm("hip_surge_mm", &ps.hip_surge_m);
    deg("tarsus_touchdown_deg", &ps.tarsus_touchdown_rad);
    deg("tarsus_liftoff_deg", &ps.tarsus_liftoff_rad);
    deg("swing_tuck_deg", &ps.swing_tuck_rad);
    if (p->Has("swing_profile")) {
      const std::string profile = (*p)["swing_profile"].String();
      if (profile == "sin2") {
        ps.swing_profile = SwingProfile::kSin2;
      } else if (profile == "sin1.5") {
        ps.swing_profile = SwingProfile::kSin15;
      } else if (profile == "linear_descent") {
        ps.swing_profile = SwingProfile::kLinearDescent;
      } else {
        (*p)["swing_profile"].Fail("expected sin2, sin1.5 or linear_descent, got '" + profile +
                                   "'");
      }
    }
  }
}

void ParseCameraSection(const YamlReader& node, SceneCamera* camera) {
  node.CheckKeys({"width_px", "height_px", "fps", "fx", "fy", "cx", "cy", "distortion",
                  "position_mm", "look_at_mm", "roll_deg"});
  CameraModel& c = camera->model;
  c.width_px = node["width_px"].Integer("an image width in pixels");
  c.height_px = node["height_px"].Integer("an image height in pixels");
  if (c.width_px < 16 || c.height_px < 16)
    node["width_px"].Fail("expected an image of at least 16×16 px");
  camera->fps = node["fps"].PositiveNumber("frames per second, > 0");
  c.fx = node["fx"].PositiveNumber("a focal length in px, > 0");
  c.fy = node["fy"].PositiveNumber("a focal length in px, > 0");
  c.cx = node["cx"].Number("a principal point x in px");
  c.cy = node["cy"].Number("a principal point y in px");
  const std::vector<double> d = node["distortion"].Numbers(5, "OpenCV k1, k2, p1, p2, k3");
  for (int i = 0; i < 5; ++i) c.distortion[i] = d[i];
  const Eigen::Vector3d centre =
      Vec3Mm(node["position_mm"], "the camera centre in the plane frame");
  const Eigen::Vector3d target = Vec3Mm(node["look_at_mm"], "the point the camera looks at");
  if ((centre - target).norm() < 1e-3) node["look_at_mm"].Fail("must differ from position_mm");
  if (centre.z() <= 0)
    node["position_mm"].Fail("the camera must be in front of the plane (z > 0 mm)");
  const double roll = node.Has("roll_deg") ? node["roll_deg"].Number("degrees") * kDegToRad : 0.0;
  camera->camera_from_plane = CameraFromPlaneLookingAt(centre, target, roll);
}

void ParseImagingSection(const YamlReader& node, SceneImaging* im) {
  node.CheckKeys({"seed", "noise_sd", "exposure_ms", "blur_subframes", "supersample",
                  "lighting_amplitude", "lighting_period_s", "wall_distance_mm", "crf"});
  if (node.Has("seed")) im->seed = static_cast<std::uint64_t>(node["seed"].Integer("a seed >= 0"));
  if (node.Has("noise_sd")) im->noise_sd = node["noise_sd"].NonNegativeNumber("grey levels");
  if (node.Has("exposure_ms")) im->exposure_s = node["exposure_ms"].NonNegativeNumber("ms") * 1e-3;
  if (node.Has("blur_subframes"))
    im->blur_subframes = node["blur_subframes"].Integer("a count >= 1");
  if (im->blur_subframes < 1) node["blur_subframes"].Fail("expected a count >= 1");
  if (node.Has("supersample")) im->supersample = node["supersample"].Integer("1 to 8");
  if (im->supersample < 1 || im->supersample > 8) node["supersample"].Fail("expected 1 to 8");
  if (node.Has("lighting_amplitude")) {
    im->lighting_amplitude = node["lighting_amplitude"].NonNegativeNumber("a fraction, 0 to 0.5");
  }
  if (node.Has("lighting_period_s")) {
    im->lighting_period_s = node["lighting_period_s"].PositiveNumber("seconds, > 0");
  }
  if (node.Has("wall_distance_mm")) {
    im->wall_distance_m = node["wall_distance_mm"].PositiveNumber("mm, > 0") * kMmToM;
  }
  if (node.Has("crf")) {
    im->crf = node["crf"].Integer("x264's constant quality, 1 to 51");
    if (im->crf < 1 || im->crf > 51) node["crf"].Fail("expected x264's CRF, 1 to 51");
  }
}

// occluder: {x_mm, width_mm, bottom_mm, top_mm, z_mm, speed_mm_s, bgr}: an upright board in
// front of the subject (SceneOccluder).
void ParseOccluderSection(const YamlReader& node, SceneOccluder* o) {
  node.CheckKeys({"x_mm", "width_mm", "bottom_mm", "top_mm", "z_mm", "speed_mm_s", "bgr"});
  o->x_m = node["x_mm"].Number("the occluder's centre X in the plane at t = 0, mm") * kMmToM;
  o->width_m = node["width_mm"].PositiveNumber("a width in mm, > 0") * kMmToM;
  o->bottom_m = node.Has("bottom_mm") ? node["bottom_mm"].Number("a height in mm") * kMmToM : 0.0;
  o->top_m = node["top_mm"].Number("a height in mm") * kMmToM;
  if (o->top_m <= o->bottom_m) node["top_mm"].Fail("expected top_mm above bottom_mm");
  if (node.Has("z_mm")) {
    o->z_m = node["z_mm"].PositiveNumber("a distance toward the camera in mm, > 0") * kMmToM;
  }
  if (node.Has("speed_mm_s")) o->speed_m_s = node["speed_mm_s"].Number("mm/s along X") * kMmToM;
  if (node.Has("bgr")) {
    const std::vector<double> c = node["bgr"].Numbers(3, "[b, g, r], 0-255");
    for (int i = 0; i < 3; ++i) {
      if (c[i] < 0 || c[i] > 255) node["bgr"].Fail("expected colour values in 0-255");
      o->bgr[i] = static_cast<unsigned char>(c[i]);
    }
  }
}

void ParseCalibrationSection(const YamlReader& node, SceneCalibration* cal) {
  node.CheckKeys({"board", "views", "plane_board_corner0_mm"});
  const std::string board = node["board"].String();
  static const std::regex kCheckerboard(R"(checkerboard:(\d+)x(\d+):([0-9.]+))");
  std::smatch match;
  if (!std::regex_match(board, match, kCheckerboard)) {
    node["board"].Fail(
        "expected checkerboard:COLSxROWS:SQUARE_MM (inner corners), e.g. "
        "checkerboard:9x6:25, got '" +
        board + "'");
  }
  cal->board_cols = std::stoi(match[1]);
  cal->board_rows = std::stoi(match[2]);
  cal->square_m = std::stod(match[3]) * kMmToM;
  if (cal->board_cols < 3 || cal->board_rows < 3 || cal->square_m <= 0) {
    node["board"].Fail("expected at least 3×3 inner corners and a positive square size");
  }
  cal->views = node["views"].Integer("a number of calibration views, >= 3");
  if (cal->views < 3) node["views"].Fail("expected at least 3 calibration views");
  const std::vector<double> c =
      node["plane_board_corner0_mm"].Numbers(2, "[x, y] in the plane, mm");
  cal->plane_board_corner0_m = Eigen::Vector2d(c[0], c[1]) * kMmToM;
}

}  // namespace

Eigen::Isometry3d CameraFromPlaneLookingAt(const Eigen::Vector3d& centre_in_plane_m,
                                           const Eigen::Vector3d& target_in_plane_m,
                                           double roll_rad) {
  const Eigen::Vector3d z = (target_in_plane_m - centre_in_plane_m).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitY());
  Check(x.norm() > 1e-6, "camera: looking straight up or down leaves the image axes undefined");
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // image y points down
  Eigen::Matrix3d plane_from_camera;
  plane_from_camera << x, y, z;
  plane_from_camera = plane_from_camera * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ());
  Eigen::Isometry3d camera_from_plane = Eigen::Isometry3d::Identity();
  camera_from_plane.linear() = plane_from_camera.transpose();
  camera_from_plane.translation() = -plane_from_camera.transpose() * centre_in_plane_m;
  return camera_from_plane;
}

LoadedScene LoadScene(const std::filesystem::path& path) {
  const YamlReader root = YamlReader::LoadFile(path);
  if (!root.IsMap()) root.Fail("expected a scene (a map with name, subject, gait, camera, ...)");
  root.CheckKeys({"name", "subject", "gait", "camera", "imaging", "calibration", "occluder"});
  LoadedScene out;
  out.file = path;
  out.scene.name = root["name"].String();
  ParseSubjectSection(root["subject"], path.parent_path(), &out);
  ParseGaitSection(root["gait"], &out);
  ParseCameraSection(root["camera"], &out.scene.camera);
  if (auto imaging = root.Optional("imaging")) ParseImagingSection(*imaging, &out.scene.imaging);
  ParseCalibrationSection(root["calibration"], &out.scene.calibration);
  if (auto o = root.Optional("occluder")) ParseOccluderSection(*o, &out.scene.occluder);
  return out;
}

}  // namespace gaitkit
