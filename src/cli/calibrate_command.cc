// gaitkit calibrate {intrinsics, plane, board}: camera calibration (DESIGN.md §3-4).
//   intrinsics --board B (--images FILE... | --video FILE [--step N]) -o camera.yaml
//   plane --camera camera.yaml --board B --image FILE -o plane.yaml [--floor-points CSV]
//   plane --scale U1,V1,U2,V2:DIST_MM [--origin U,V] [--camera camera.yaml | --image FILE |
//         --size WxH] -o plane.yaml        (ruler-only; camera.yaml written beside it if none)
//   board --board B --print FILE.png|FILE.pdf [--dpi N]

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "gaitkit/camera/board.h"
#include "gaitkit/camera/board_detection.h"
#include "gaitkit/camera/board_target.h"
#include "gaitkit/camera/camera_file.h"
#include "gaitkit/camera/intrinsic_calibration.h"
#include "gaitkit/camera/scale_plane.h"
#include "gaitkit/camera/view_selection.h"
#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"
#include <opencv2/imgcodecs.hpp>

namespace gaitkit::cli {
namespace {

// Fails before any work when the output exists, so a long calibration is not thrown away.
void CheckOutput(const std::string& path, bool force) {
  Check(force || !std::filesystem::exists(path),
        path + ": already exists; pass --force to overwrite it");
}

Action SetupIntrinsics(CLI::App* sub) {
  struct Args {
    std::string board, video, out;
    std::vector<std::string> images;
    int step = 10, max_views = 30, min_views = 4;
    bool force = false;
    IntrinsicOptions options;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("--board", a->board,
                  "Board file (calib/boards/*.yaml) or inline spec, e.g. "
                  "checkerboard:9x6:25 (inner corners, square mm)")
      ->required();
  auto* source = sub->add_option_group("source", "where the views come from (one of)");
  source->add_option("--images", a->images, "Calibration images");
  source->add_option("--video", a->video, "A video of the board moving");
  source->require_option(1);
  sub->add_option("--step", a->step, "With --video: look at every N-th frame")
      ->capture_default_str();
  sub->add_option("--max-views", a->max_views,
                  "With --video: keep at most N views (chosen for image and tilt coverage)")
      ->capture_default_str();
  sub->add_option("--min-views", a->min_views, "Fail with fewer usable views than this")
      ->capture_default_str();
  sub->add_flag("--fix-aspect-ratio", a->options.fix_aspect_ratio, "Solve with fx = fy");
  sub->add_flag("--zero-tangential", a->options.zero_tangential, "Solve with p1 = p2 = 0");
  sub->add_flag("--fix-k3", a->options.fix_k3, "Solve with k3 = 0");
  sub->add_option("--outlier-factor", a->options.outlier_factor,
                  "Drop views whose RMS error exceeds this many times the median")
      ->capture_default_str();
  sub->add_option("-o,--out", a->out, "Output camera.yaml (OpenCV FileStorage)")->required();
  sub->add_flag("--force", a->force, "Overwrite an existing output");
  return [a] {
    CheckOutput(a->out, a->force);
    const Board board = ParseBoard(a->board);
    a->options.min_views = a->min_views;
    const BoardDetector detector(board);
    CollectedViews collected;
    std::string source_name;
    if (!a->video.empty()) {
      VideoSamplingOptions sampling;
      sampling.step = a->step;
      sampling.max_views = a->max_views;
      collected = CollectVideoViews(detector, a->video, sampling);
      source_name = a->video;
    } else {
      collected = CollectImageViews(detector, a->images);
      source_name =
          a->images.size() == 1 ? a->images[0] : std::to_string(a->images.size()) + " images";
    }
    const IntrinsicCalibration calibration =
        CalibrateCollectedViews(board, collected, a->options, source_name);
    WriteCameraFile(a->out, calibration, a->force);
    std::cout << FormatCalibrationSummary(calibration) << "wrote " << a->out << "\n";
    return kExitOk;
  };
}

// Ruler-only: `gaitkit calibrate plane --scale` (camera/scale_plane.h).
template <class Args>
int RunScalePlane(const Args& a) {
  if (!a.board.empty() || !a.floor_points.empty()) {
    std::cerr << "gaitkit calibrate plane: --scale takes no --board or --floor-points\n";
    return kExitBadUsage;
  }
  ScaleBar bar;
  std::optional<Eigen::Vector2d> origin;
  try {  // a malformed option value is bad usage
    bar = ParseScaleBar(a.scale);
    if (!a.origin.empty()) origin = ParsePixel(a.origin, "--origin");
  } catch (const Error& e) {
    std::cerr << "gaitkit calibrate plane: " << e.what() << "\n";
    return kExitBadUsage;
  }
  CheckOutput(a.out, a.force);
  CameraModel camera;
  std::string camera_out;
  if (!a.camera.empty()) {
    camera = ReadCameraFile(a.camera);
  } else {
    int w = 0, h = 0;
    if (!a.image.empty()) {
      const cv::Mat image = cv::imread(a.image, cv::IMREAD_GRAYSCALE);
      Check(!image.empty(), a.image + ": cannot read the image (for its resolution)");
      w = image.cols, h = image.rows;
    } else {
      char x = 0;
      std::istringstream in(a.size);
      if (a.size.empty() || !(in >> w >> x >> h) || x != 'x' || w <= 0 || h <= 0 ||
          !in.eof()) {
        std::cerr << "gaitkit calibrate plane: --scale without --camera needs --image FILE or "
                     "--size WxH (e.g. 1280x720) for the camera's resolution\n";
        return kExitBadUsage;
      }
    }
    camera = ScaleOnlyCamera(w, h, bar);
    camera_out = (std::filesystem::path(a.out).parent_path() / "camera.yaml").string();
    CheckOutput(camera_out, a.force);
  }
  const WalkingPlane plane = ScaleOnlyPlane(camera, !a.camera.empty(), bar, origin);
  if (!camera_out.empty()) {
    WriteFileAtomically(camera_out, ScaleOnlyCameraFileText(camera), a.force);
    std::cout << "wrote " << camera_out << " (undistorted, " << camera.width_px << "x"
              << camera.height_px << " px; no camera.yaml was given)\n";
  }
  WritePlaneFile(a.out, plane, a.force);
  std::printf("scale %.4f px/mm from %.1f px over %.2f mm; %s\n",
              (bar.first_px - bar.second_px).norm() / (bar.distance_m * 1e3),
              (bar.first_px - bar.second_px).norm(), bar.distance_m * 1e3,
              ScaleOnlyLimitations(plane).c_str());
  std::cout << "wrote " << a.out << "\n";
  return kExitOk;
}

Action SetupPlane(CLI::App* sub) {
  struct Args {
    std::string camera, board, image, out, floor_points, scale, origin, size;
    double floor_offset_mm = 0;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("--camera", a->camera, "camera.yaml from `calibrate intrinsics`");
  sub->add_option("--board", a->board, "Board file or inline spec");
  sub->add_option("--image", a->image,
                  "One image of the board standing in the walking plane (with --scale: any "
                  "frame, for its resolution)");
  sub->add_option("--scale", a->scale,
                  "Ruler-only: two pixels of a scale bar in the plane and their distance, "
                  "U1,V1,U2,V2:DIST_MM (no board; the plane is taken as facing the camera)");
  sub->add_option("--origin", a->origin, "With --scale: the pixel of the plane's origin, U,V");
  sub->add_option("--size", a->size, "With --scale and no camera or image: the resolution WxH");
  sub->add_option("--floor-points", a->floor_points,
                  "Optional CSV of u_px,v_px pixels on the floor (e.g. stance footprints): "
                  "levels X onto the floor line and puts the floor at Y = 0");
  sub->add_option("--floor-offset-mm", a->floor_offset_mm,
                  "Lateral offset of the floor points from the plane (mm, + toward the camera)")
      ->capture_default_str();
  sub->add_option("-o,--out", a->out, "Output plane.yaml (OpenCV FileStorage)")->required();
  sub->add_flag("--force", a->force, "Overwrite an existing output");
  return [a]() -> int {
    if (!a->scale.empty()) return RunScalePlane(*a);
    if (a->camera.empty() || a->board.empty() || a->image.empty()) {
      std::cerr << "gaitkit calibrate plane: give --camera, --board and --image (a board in the "
                   "plane), or --scale U1,V1,U2,V2:DIST_MM (a ruler)\n";
      return kExitBadUsage;
    }
    if (!a->origin.empty() || !a->size.empty()) {
      std::cerr << "gaitkit calibrate plane: --origin and --size go with --scale\n";
      return kExitBadUsage;
    }
    CheckOutput(a->out, a->force);
    const CameraModel camera = ReadCameraFile(a->camera);
    const Board board = ParseBoard(a->board);
    WalkingPlane plane = CalibrateWalkingPlane(camera, a->camera, board, a->image);
    std::string levelling;
    if (!a->floor_points.empty()) {
      const LevellingResult result =
          LevelWalkingPlane(&plane, ReadPixelsCsv(a->floor_points), a->floor_offset_mm * 1e-3);
      char text[256];
      std::snprintf(text, sizeof(text),
                    "levelling: %d floor points, tilt %.2f deg corrected, floor moved %.1f mm "
                    "to Y = 0, scatter %.2f mm RMS\n",
                    result.points, result.tilt_rad * 180 / M_PI, result.floor_shift_m * 1e3,
                    result.residual_rms_m * 1e3);
      levelling = text;
    }
    WritePlaneFile(a->out, plane, a->force);
    std::cout << FormatPlaneSummary(plane) << levelling << "wrote " << a->out << "\n";
    return kExitOk;
  };
}

Action SetupBoard(CLI::App* sub) {
  struct Args {
    std::string board, print;
    double dpi = 300;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("--board", a->board, "Board file or inline spec")->required();
  sub->add_option("--print", a->print,
                  "Printable target: FILE.png (raster at --dpi) or FILE.pdf (vector, exact at "
                  "any printer resolution)")
      ->required();
  sub->add_option("--dpi", a->dpi, "Resolution of a PNG target")->capture_default_str();
  sub->add_flag("--force", a->force, "Overwrite an existing output");
  return [a] {
    const Board board = ParseBoard(a->board);
    WriteBoardTarget(board, a->print, a->dpi, a->force);
    const Eigen::Vector2d size = board.PatternSizeMm();
    std::printf(
        "wrote %s: %s, pattern %.1f x %.1f mm plus %.1f mm margins; print at 100 %% "
        "(no fit-to-page) and measure a square before use\n",
        a->print.c_str(), board.Spec().c_str(), size.x(), size.y(), board.margin_mm);
    return kExitOk;
  };
}

}  // namespace

Command CalibrateCommand() {
  return {"calibrate", "Calibrate the camera: intrinsics, the walking plane, printable boards",
          [](CLI::App* sub) -> Action {
            sub->require_subcommand(1);
            auto chosen = std::make_shared<Action>();
            const auto add = [&](const char* name, const char* help, Action (*setup)(CLI::App*)) {
              CLI::App* child = sub->add_subcommand(name, help);
              Action run = setup(child);
              child->callback([chosen, run] { *chosen = run; });
            };
            add("intrinsics", "Camera matrix and distortion from board views -> camera.yaml",
                SetupIntrinsics);
            add("plane", "Walking-plane pose from one board image -> plane.yaml", SetupPlane);
            add("board", "Write a printable board (PNG or PDF)", SetupBoard);
            return [chosen] { return (*chosen)(); };
          }};
}

}  // namespace gaitkit::cli
