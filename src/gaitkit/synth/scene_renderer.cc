#include "gaitkit/synth/scene_renderer.h"

#include <cmath>
#include <numbers>
#include <random>

#include "gaitkit/synth/occluder.h"
#include "gaitkit/synth/rasterizer.h"
#include "gaitkit/synth/subject_shapes.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

constexpr double kPi = std::numbers::pi;

// The subject, then the occluder in front of it (painter's order).
std::vector<Shape> SceneShapes(const SceneGeometry& geometry, const SceneOccluder& occluder,
                               double t) {
  std::vector<Shape> shapes = SubjectShapes(geometry, t);
  for (Shape& s : OccluderShapes(occluder, t)) shapes.push_back(std::move(s));
  return shapes;
}

// Distinct noise streams per frame and per image kind, all from the scene's seed.
std::uint64_t Mix(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  return seed * 1000003ull + a * 7919ull + b;
}

}  // namespace

int SynthScene::NumFrames() const {
  return static_cast<int>(std::floor(motion.strides * motion.gait.StrideDurationS() * camera.fps));
}

SceneRenderer::SceneRenderer(const SynthScene& scene)
    : scene_(scene),
      gait_(scene_.subject.chain, scene_.motion.gait, scene_.motion.posture),
      geometry_(scene_, gait_) {
  scene_.camera.model.Check("scene '" + scene_.name + "': camera");
  Check(scene_.camera.fps > 0, "scene '" + scene_.name + "': camera.fps must be > 0");
  Check(scene_.motion.strides >= 1, "scene '" + scene_.name + "': gait.strides must be >= 1");
  Check(scene_.imaging.blur_subframes >= 1,
        "scene '" + scene_.name + "': imaging.blur_subframes must be >= 1");
}

const PixelRays& SceneRenderer::Rays() const {
  if (!rays_) rays_ = std::make_unique<PixelRays>(scene_.camera.model, 3);
  return *rays_;
}

const cv::Mat& SceneRenderer::Backdrop() const {
  if (backdrop_.empty()) {
    backdrop_ = RenderBackdrop(Rays(), scene_.camera.camera_from_plane,
                               scene_.imaging.wall_distance_m, scene_.imaging.seed);
  }
  return backdrop_;
}

CheckerboardSpec SceneRenderer::Board() const {
  return {scene_.calibration.board_cols, scene_.calibration.board_rows,
          scene_.calibration.square_m};
}

cv::Mat SceneRenderer::RenderFrame(int frame, FrameTruth* truth) const {
  const SceneImaging& im = scene_.imaging;
  const double t = scene_.FrameTime(frame);
  const Rasterizer raster(scene_.camera.model, scene_.camera.camera_from_plane, im.supersample);
  // Motion blur: the shutter is open for exposure_s around the frame time.
  std::vector<std::vector<ProjectedShape>> samples;
  for (int k = 0; k < im.blur_subframes; ++k) {
    const double tk = t + im.exposure_s * ((k + 0.5) / im.blur_subframes - 0.5);
    samples.push_back(raster.Project(SceneShapes(geometry_, scene_.occluder, tk)));
  }
  cv::Mat image = Backdrop().clone();
  raster.Composite(samples, &image);

  if (truth) {
    truth->frame = frame;
    truth->time_s = t;
    for (int leg = 0; leg < SyntheticGait::kNumLegs; ++leg)
      truth->legs[leg] = geometry_.Leg(leg, t);
    truth->markers = geometry_.Markers(t);
    const auto visible = raster.VisibleFractions(raster.Project(SceneShapes(geometry_, scene_.occluder, t)),
                                                 static_cast<int>(truth->markers.size()));
    for (std::size_t m = 0; m < truth->markers.size(); ++m) {
      truth->markers[m].visible_fraction = visible[m];
    }
  }
  const double gain = 1.0 + im.lighting_amplitude * std::sin(2 * kPi * t / im.lighting_period_s);
  return FinishImage(image, gain, im.noise_sd, Mix(im.seed, 1, frame));
}

std::vector<BoardView> SceneRenderer::CalibrationViews() const {
  const CameraModel& cam = scene_.camera.model;
  const CheckerboardSpec board = Board();
  const double s = board.square_m;
  const Eigen::Vector3d centre_in_board((board.cols - 1) * s / 2, (board.rows - 1) * s / 2, 0);
  const double sheet_w = (board.cols + 3) * s, sheet_h = (board.rows + 3) * s;
  const std::vector<Eigen::Vector3d> sheet = {{-2 * s, -2 * s, 0},
                                              {(board.cols + 1) * s, -2 * s, 0},
                                              {(board.cols + 1) * s, (board.rows + 1) * s, 0},
                                              {-2 * s, (board.rows + 1) * s, 0}};
  std::mt19937_64 rng(Mix(scene_.imaging.seed, 2, 0));
  std::uniform_real_distribution<double> tilt(-0.6, 0.6), roll(-0.35, 0.35), size(0.35, 0.6),
      jitter(-0.08, 0.08);
  std::vector<BoardView> views;
  const int n = scene_.calibration.views;
  for (int v = 0; v < n; ++v) {
    // Aim the views at the cells of a 4 × 3 grid over the image, so the corners cover it.
    const double gx = ((v % 4) + 0.5) / 4 + jitter(rng),
                 gy = (((v / 4) % 3) + 0.5) / 3 + jitter(rng);
    BoardView view;
    bool placed = false;
    for (int attempt = 0; attempt < 200 && !placed; ++attempt) {
      // Each failed attempt draws a smaller board and pulls the aim toward the centre.
      const double shrink = 1.0 - 0.6 * attempt / 200.0;
      const double fraction = size(rng) * shrink;
      const double depth =
          cam.fx * std::max(sheet_w / cam.width_px, sheet_h / cam.height_px) / fraction;
      const double ax = 0.5 + (gx - 0.5) * shrink, ay = 0.5 + (gy - 0.5) * shrink;
      const Eigen::Vector2d n_target = cam.Undistort({ax * cam.width_px, ay * cam.height_px});
      const Eigen::Matrix3d r = (Eigen::AngleAxisd(roll(rng), Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
      view.camera_from_board.linear() = r;
      view.camera_from_board.translation() =
          depth * Eigen::Vector3d(n_target.x(), n_target.y(), 1.0) - r * centre_in_board;
      placed = true;
      for (const Eigen::Vector3d& corner : sheet) {
        const Eigen::Vector3d c = view.camera_from_board * corner;
        const Eigen::Vector2d px = cam.Project(c);
        placed = placed && c.z() > 0.05 && px.x() > 4 && px.y() > 4 && px.x() < cam.width_px - 5 &&
                 px.y() < cam.height_px - 5;
      }
    }
    Check(placed, "scene '" + scene_.name + "': cannot place calibration view " +
                      std::to_string(v) + " inside the image; the board is too large for it");
    // A plain grey table behind the board, a little brighter towards the top.
    cv::Mat image(cam.height_px, cam.width_px, CV_32FC3);
    for (int y = 0; y < image.rows; ++y) {
      image.row(y).setTo(cv::Scalar::all(80 + 40.0 * (1.0 - double(y) / image.rows)));
    }
    DrawCheckerboard(Rays(), view.camera_from_board, board, &image);
    view.image = FinishImage(image, 1.0, scene_.imaging.noise_sd, Mix(scene_.imaging.seed, 3, v));
    views.push_back(std::move(view));
  }
  return views;
}

BoardView SceneRenderer::PlaneBoardView() const {
  // Board X along plane +X, board Y along plane −Y, so board Z = −plane Z (away from the
  // camera), with inner corner 0 at the scene's chosen point of the plane.
  Eigen::Isometry3d plane_from_board = Eigen::Isometry3d::Identity();
  plane_from_board.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  plane_from_board.translation() << scene_.calibration.plane_board_corner0_m, 0.0;
  BoardView view;
  view.camera_from_board = scene_.camera.camera_from_plane * plane_from_board;
  cv::Mat image = Backdrop().clone();
  DrawCheckerboard(Rays(), view.camera_from_board, Board(), &image);
  view.image = FinishImage(image, 1.0, scene_.imaging.noise_sd, Mix(scene_.imaging.seed, 4, 0));
  return view;
}

}  // namespace gaitkit
