#pragma once

// `gaitkit track`: the subject's markers (coloured dots, AprilTags, or both) followed through
// a video, written as markers.csv (pixels and walking-plane millimetres at each leg's lateral
// offset; for a tag also its orientation, angle_deg) with a track.json report of frames read,
// frames missing and warnings. Frames are streamed.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

struct TrackReport {
  int frames_read = 0;
  int frames_expected = 0;  // as the container states; 0 when unknown
  double fps = 0;
  double tracked_fraction = 0;  // visible marker-frames ÷ all marker-frames
  std::vector<std::string> warnings;
};

// Tracks `video` and returns the rows; throws Error (naming the file and what was expected)
// for an unreadable video, a frame size that is not the calibration's, a tag of a family the
// detector does not know (naming the marker and the families it knows), or a coloured marker
// on the leg facing the camera whose colour matches nothing in the whole video (naming the
// marker and its hue/saturation/value rule; on the far leg, which the body may hide
// throughout, that is a warning). A video that ends early is kept up to where it broke, with
// a warning. Frames are decoded on their own thread (video/frame_reader.h); `on_frame`, when
// given, sees each decoded frame after it is tracked (e.g. to keep it for the overlay).
using FrameCallback = std::function<void(int frame, const cv::Mat& bgr)>;
std::vector<MarkerRow> TrackVideo(const Subject& subject, const WalkingPlane& plane,
                                  const std::filesystem::path& video, TrackReport* report,
                                  const FrameCallback& on_frame = {});

// track.json: the report of a tracking run.
nlohmann::json TrackJson(const std::filesystem::path& video, const TrackReport& report);

}  // namespace gaitkit
