// gaitkit run --subject S.yaml --camera camera.yaml --plane plane.yaml --video V -o DIR
// gaitkit run --subject S.yaml --markers FILE [--camera … --plane …] [--mapping M] -o DIR

#include <iostream>
#include <memory>
#include <string>

#include "cli/command.h"
#include "gaitkit/pipeline/trial_run.h"
#include "gaitkit/util/error.h"

namespace gaitkit::cli {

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
            sub->add_option("--subject", *subject, "Subject file (YAML)")->required();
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
            sub->add_option("--overlay-scale", o->overlay_scale,
                            "overlay.mp4's size relative to the video, in (0, 1] (default 1; "
                            "0.5 encodes a quarter of the pixels)");
            return [=] {
              RunOptions options = *o;
              options.subject = *subject, options.camera = *camera, options.plane = *plane;
              options.video = *video, options.markers = *markers, options.mapping = *mapping;
              options.out_dir = *out;
              if (*fps > 0) options.fps = *fps;
              options.overlay = !*no_overlay;
              options.report = !*no_report;
              try {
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
