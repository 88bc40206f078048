#pragma once

// The track stage's frame loop: the subject's markers (coloured dots, AprilTags, or both)
// followed through a video, each frame's tracked pixels mapped to walking-plane millimetres
// at each marker's lateral offset (for a tag also its orientation, angle_deg), with a report
// of frames read, frames missing and warnings. Frames are streamed. What it needs of the
// subject file comes as a plain TrackModel (config/stage_models.h builds it), so this layer
// need not know the Subject.

#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "gaitkit/camera/apriltag_detector.h"
#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/geometry/dh_chain.h"
#include "gaitkit/geometry/marker_set.h"
#include "gaitkit/track/colour_gate_learner.h"
#include "gaitkit/track/marker_row.h"

namespace gaitkit {

struct TrackModel {
  std::string source;  // the subject file, named in messages
  std::vector<MarkerSpec> markers;
  // Per marker: its depth from the calibrated plane, m, positive toward the camera.
  std::vector<double> lateral_offset_m;
  DhChain chain;             // link lengths: neighbouring joint dots are one link apart
  AprilTagOptions apriltag;  // the tag detector's settings
  // Learn the colour gates from the video (colour_gate_learner.h); false: the subject file's
  // rules as they are (for comparing two tracks of one clip with the same gates).
  bool learn_colour_gates = true;
};

struct TrackReport {
  int frames_read = 0;
  int frames_expected = 0;  // as the container states; 0 when unknown
  double fps = 0;
  double tracked_fraction = 0;  // visible marker-frames ÷ all marker-frames
  std::vector<std::string> warnings;
  // Per coloured marker, in the subject's order: the gate the tracker used, learned from the
  // video (colour_gate_learner.h), and the video's common hue offset.
  std::vector<LearnedColourGate> colour_gates;
  double colour_hue_shift = 0;
  int colour_learning_frames = 0;  // frames the learner examined
  // The AprilTag quad decimation used (the subject's, or what its `auto` resolved to, from the
  // tags' size in the image); 0 when no tag was tracked.
  double apriltag_quad_decimate = 0;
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
std::vector<MarkerRow> TrackVideo(const TrackModel& model, const WalkingPlane& plane,
                                  const std::filesystem::path& video, TrackReport* report,
                                  const FrameCallback& on_frame = {});

}  // namespace gaitkit
