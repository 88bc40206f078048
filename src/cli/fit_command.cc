// gaitkit fit --subject S.yaml --markers FILE [--camera camera.yaml --plane plane.yaml]
//             [--mapping M.yaml] [--fps F] -o DIR [--force]
//
// FILE is our markers.csv, a DeepLabCut CSV or a DLTdv8 xypts CSV (sniffed); the last two
// are in pixels and need the camera and plane (io/marker_source.h).

#include <iostream>
#include <memory>
#include <string>

#include "cli/command.h"
#include "gaitkit/io/marker_source.h"
#include "gaitkit/config/stage_models.h"
#include "gaitkit/pipeline/stage_runs.h"

namespace gaitkit::cli {

Command FitCommand() {
  return {
      "fit",
      "Fit the leg model to markers (markers.csv, DeepLabCut or DLTdv points): link lengths and "
      "joint angles -> joints.csv",
      [](CLI::App* sub) -> Action {
        auto subject = std::make_shared<std::string>();
        auto markers = std::make_shared<std::string>();
        auto camera = std::make_shared<std::string>();
        auto plane = std::make_shared<std::string>();
        auto mapping = std::make_shared<std::string>();
        auto fps = std::make_shared<double>(0);
        auto out = std::make_shared<std::string>();
        auto force = std::make_shared<bool>(false);
        sub->add_option("--subject", *subject, "Subject file (YAML)")->required();
        sub->add_option("--markers", *markers,
                        "markers.csv from gaitkit track, a DeepLabCut CSV or a DLTdv8 xypts CSV")
            ->required();
        CLI::Option* camera_opt = sub->add_option(
            "--camera", *camera, "camera.yaml (for DeepLabCut or DLTdv points, in pixels)");
        CLI::Option* plane_opt = sub->add_option(
            "--plane", *plane, "plane.yaml (for DeepLabCut or DLTdv points, in pixels)");
        camera_opt->needs(plane_opt);
        plane_opt->needs(camera_opt);
        sub->add_option("--mapping", *mapping,
                        "Mapping file (YAML): which bodypart or point is which marker, fps, "
                        "likelihood_min, camera");
        CLI::Option* fps_opt = sub->add_option("--fps", *fps, "Frame rate of the points (frames/s)")
                                   ->check(CLI::PositiveNumber);
        sub->add_option("-o,--out", *out, "Output folder")->required();
        sub->add_flag("--force", *force, "Overwrite existing outputs");
        return [=] {
          const Subject s = LoadSubject(*subject);
          MarkerSourceOptions options;
          options.file = *markers;
          options.mapping_file = *mapping;
          if (!plane->empty()) options.plane = ReadCameraAndPlane(*camera, *plane);
          if (fps_opt->count() > 0) options.fps = *fps;
          MarkerSourceReport report;
          const TrialFit fit = RunFitFromSource(s, options, *out, *force, &report).fit;
          std::cout << "markers: " << PointFormatName(report.format) << ", " << report.frames
                    << " frames";
          if (report.fps > 0) std::cout << " at " << report.fps << " fps";
          std::cout << ", " << report.markers << " markers, " << 100 * report.visible_fraction
                    << " % of marker-frames visible";
          if (report.likelihood_min > 0) {
            std::cout << " (likelihood >= " << report.likelihood_min << ")";
          }
          std::cout << "\n";
          for (const std::string& w : report.warnings) std::cerr << "warning: " << w << "\n";
          for (const std::string& w : fit.warnings) std::cerr << "warning: " << w << "\n";
          const std::vector<std::string> names = LinkNames(s);  // the subject's segments
          for (const LegFitResult& leg : fit.legs) {
            std::cout << "fit " << leg.leg << ":";
            for (int k = 0; k < 3; ++k) {
              std::cout << (k ? ", " : " ") << names[k] << " " << leg.link_lengths_m[k] * 1e3
                        << " ± " << leg.link_lengths_sd_m[k] * 1e3;
            }
            std::cout << " mm; RMS " << leg.rms_m * 1e3 << " mm\n";
          }
          std::cout << "wrote " << *out << "/joints.csv and fit.json"
                    << (report.format == PointFormat::kGaitkit ? "" : " and markers.csv") << "\n";
          return kExitOk;
        };
      }};
}

}  // namespace gaitkit::cli
