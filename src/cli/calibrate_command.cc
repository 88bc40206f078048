// gaitkit calibrate {intrinsics, plane, board}: camera calibration (DESIGN.md §3-4).
//   intrinsics --board B (--images FILE... | --video FILE [--step N]) -o camera.yaml
//   plane --camera camera.yaml --board B --image FILE -o plane.yaml [--floor-points CSV]
//   plane --scale U1,V1,U2,V2:DIST_MM [--origin U,V] [--camera camera.yaml | --image FILE |
//         --size WxH] -o plane.yaml        (ruler-only; camera.yaml written beside it if none)
//   board --board B --print FILE.png|FILE.pdf [--dpi N]

#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "gaitkit/camera/calibrate_run.h"
#include "gaitkit/util/error.h"

namespace gaitkit::cli {
namespace {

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
    IntrinsicsRunOptions run;
    run.board = a->board, run.images = a->images, run.video = a->video;
    run.step = a->step, run.max_views = a->max_views;
    run.options = a->options;
    run.options.min_views = a->min_views;
    run.out = a->out, run.force = a->force;
    std::cout << RunIntrinsicsCalibration(run);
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
  ScalePlaneRunOptions run;
  run.bar = bar, run.origin_px = origin;
  run.camera = a.camera;
  run.out = a.out, run.force = a.force;
  run.image = a.image;
  if (a.camera.empty()) {
    if (a.image.empty()) {
      int w = 0, h = 0;
      char x = 0;
      std::istringstream in(a.size);
      if (a.size.empty() || !(in >> w >> x >> h) || x != 'x' || w <= 0 || h <= 0 || !in.eof()) {
        std::cerr << "gaitkit calibrate plane: --scale without --camera needs --image FILE or "
                     "--size WxH (e.g. 1280x720) for the camera's resolution\n";
        return kExitBadUsage;
      }
      run.width_px = w, run.height_px = h;
    }
  }
  std::cout << RunScalePlaneCalibration(run);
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
    PlaneRunOptions run;
    run.camera = a->camera, run.board = a->board, run.image = a->image;
    run.floor_points = a->floor_points;
    run.floor_offset_m = a->floor_offset_mm * 1e-3;
    run.out = a->out, run.force = a->force;
    std::cout << RunPlaneCalibration(run);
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
    std::cout << RunBoardPrint(a->board, a->print, a->dpi, a->force);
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
