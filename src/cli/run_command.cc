// gaitkit run --subject S.yaml --camera camera.yaml --plane plane.yaml --video V -o DIR
// gaitkit run --subject S.yaml --markers FILE [--camera … --plane …] [--mapping M] -o DIR
// gaitkit run --trial trial.yaml -o DIR            (the flags above override the trial file)

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "cli/command.h"
#include "gaitkit/pipeline/trial_run.h"
#include "gaitkit/util/error.h"

namespace gaitkit::cli {
namespace {

// `text` read whole as a number; NaN when it is not one (or has anything after it).
double WholeNumber(const std::string& text) {
  std::size_t used = 0;
  double v = std::nan("");
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
  }
  return used == text.size() ? v : std::nan("");
}

}  // namespace

Command RunCommand() {
  return {"run", "All stages on one trial: track, fit, gait, energy -> summary.json",
          [](CLI::App* sub) -> Action {
            auto o = std::make_shared<RunOptions>();
            auto subject = std::make_shared<std::string>(),
                 camera = std::make_shared<std::string>(), plane = std::make_shared<std::string>(),
                 video = std::make_shared<std::string>(), markers = std::make_shared<std::string>(),
                 mapping = std::make_shared<std::string>(), out = std::make_shared<std::string>();
            auto fps = std::make_shared<double>(0);
            auto no_overlay = std::make_shared<bool>(false);
            auto no_report = std::make_shared<bool>(false);
            auto trial = std::make_shared<std::string>(),
                 treadmill = std::make_shared<std::string>();
            auto incline = std::make_shared<double>(std::nan(""));
            sub->add_option("--subject", *subject, "Subject file (YAML; or from --trial)");
            sub->add_option("--trial", *trial,
                            "trial.yaml: subject, calibration, video or markers, fps, "
                            "treadmill, incline, frame range, notes (other flags override it)");
            sub->add_option("--treadmill", *treadmill,
                            "auto (detect; the default), none, or the belt speed in mm/s");
            sub->add_option("--incline-deg", *incline,
                            "Ramp or belt incline in degrees, rising along travel");
            sub->add_option("--camera", *camera, "camera.yaml (for a video or pixel points)");
            sub->add_option("--plane", *plane, "plane.yaml (for a video or pixel points)");
            sub->add_option("--video", *video, "The gait video to track");
            sub->add_option("--markers", *markers,
                            "Existing points instead of a video: markers.csv, DeepLabCut CSV or "
                            "DLTdv8 xypts CSV");
            sub->add_option("--mapping", *mapping, "Column mapping for DeepLabCut / DLTdv files");
            sub->add_option("--fps", *fps, "Frame rate of imported points (frames/s)")
                ->check(CLI::PositiveNumber);
            sub->add_option("-o,--out", *out, "Output folder")->required();
            sub->add_flag("--force", o->force, "Overwrite existing outputs");
            sub->add_flag("--no-overlay", *no_overlay, "Do not write overlay.mp4");
            sub->add_flag("--no-report", *no_report, "Do not write report.html and figures/");
            auto overlay_scale = std::make_shared<std::string>("auto");
            sub->add_option("--overlay-scale", *overlay_scale,
                            "overlay.mp4's size relative to the video: auto (the default: halved "
                            "until at most 960 px wide), or a number in (0, 1] (1: full size; "
                            "0.5 encodes a quarter of the pixels)");
            return [=] {
              RunOptions options = *o;
              options.subject = *subject, options.camera = *camera, options.plane = *plane;
              options.video = *video, options.markers = *markers, options.mapping = *mapping;
              options.out_dir = *out;
              if (*fps > 0) options.fps = *fps;
              options.overlay = !*no_overlay;
              options.report = !*no_report;
              if (std::isfinite(*incline)) options.incline_deg = *incline;
              try {
                if (*overlay_scale != "auto") {
                  const double v = WholeNumber(*overlay_scale);
                  Check(v > 0 && v <= 1,
                        "--overlay-scale: expected auto or a number in (0, 1], got '" +
                            *overlay_scale + "'");
                  options.overlay_scale = v;
                }
                if (!treadmill->empty()) {
                  if (*treadmill == "auto") {
                    options.treadmill.mode = TreadmillMode::kAuto;
                  } else if (*treadmill == "none") {
                    options.treadmill.mode = TreadmillMode::kNone;
                  } else {
                    const double v = WholeNumber(*treadmill);
                    Check(std::isfinite(v) && v > 0,
                          "--treadmill: expected auto, none or a belt speed in mm/s > 0, got '" +
                              *treadmill + "'");
                    options.treadmill.mode = TreadmillMode::kGiven;
                    options.treadmill.given_belt_speed_m_s = v / 1000;
                  }
                }
              } catch (const Error& e) {
                std::cerr << "gaitkit run: " << e.what() << "\n";
                return kExitBadUsage;
              }
              // A bad trial file is bad input (exit 1, from main).
              if (!trial->empty()) options = WithTrialFile(*trial, options, !treadmill->empty());
              try {
                gaitkit::Check(!options.subject.empty(),
                               "run: --subject (or a trial file with subject:) is required");
                options.Check();
              } catch (const Error& e) {  // a wrong combination of options: bad usage
                std::cerr << "gaitkit run: " << e.what() << "\n";
                return kExitBadUsage;
              }
              const RunResult result = RunTrial(options);
              std::cout << SummaryText(result.summary);
              std::cout << "wrote " << result.files.size() << " files into " << *out << " (";
              for (std::size_t i = 0; i < result.stage_seconds.size(); ++i) {
                std::cout << (i ? ", " : "") << result.stage_seconds[i].first << " "
                          << result.stage_seconds[i].second << " s";
              }
              std::cout << ")\n";
              return kExitOk;
            };
          }};
}

}  // namespace gaitkit::cli
