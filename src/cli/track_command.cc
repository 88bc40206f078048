// gaitkit track --subject S.yaml --camera camera.yaml --plane plane.yaml --video V -o DIR

#include <iostream>
#include <memory>
#include <string>

#include "cli/command.h"
#include "gaitkit/io/marker_source.h"
#include "gaitkit/pipeline/stage_runs.h"
#include "gaitkit/util/error.h"

namespace gaitkit::cli {

Command TrackCommand() {
  return {
      "track", "Follow the subject's markers through a video into markers.csv",
      [](CLI::App* sub) -> Action {
        auto subject = std::make_shared<std::string>();
        auto camera = std::make_shared<std::string>();
        auto plane = std::make_shared<std::string>();
        auto video = std::make_shared<std::string>();
        auto out = std::make_shared<std::string>();
        auto force = std::make_shared<bool>(false);
        sub->add_option("--subject", *subject, "Subject file (YAML)")->required();
        sub->add_option("--camera", *camera, "camera.yaml from calibrate intrinsics")->required();
        sub->add_option("--plane", *plane, "plane.yaml from calibrate plane")->required();
        sub->add_option("--video", *video, "The gait video")->required();
        sub->add_option("-o,--out", *out, "Output folder")->required();
        sub->add_flag("--force", *force, "Overwrite existing outputs");
        return [=] {
          const WalkingPlane walking_plane = ReadCameraAndPlane(*camera, *plane);
          const TrackReport report =
              RunTrack(LoadSubject(*subject), walking_plane, *video, *out, *force);
          for (const std::string& w : report.warnings) std::cerr << "warning: " << w << "\n";
          std::cout << "track: " << report.frames_read << " frames at " << report.fps << " fps, "
                    << 100 * report.tracked_fraction << " % of marker-frames tracked, wrote "
                    << *out << "/markers.csv\n";
          return kExitOk;
        };
      }};
}

}  // namespace gaitkit::cli
