#pragma once

// overlay.mp4: the trial's video with the fitted skeleton drawn over it, the first thing a
// user opens to judge whether to trust the numbers. Per frame: each leg's fitted hip, knee,
// ankle and foot joined by segments, green in stance and orange in swing (from the detected
// contacts), the far leg thinner; every marker the tracker reported as a white ring (a hidden
// marker gets nothing: nothing was measured there); the frame number, time and each leg's
// phase in the corner; on a treadmill also the belt speed in that frame, and a stance foot
// reads "on belt". Fitted points go back to pixels through the walking plane at each
// leg's lateral offset, unmirrored for a right-to-left walk.

#include <filesystem>
#include <vector>

#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/gait/contact_detection.h"
#include "gaitkit/gait/treadmill.h"
#include "gaitkit/fit/trial_fit.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/video/frame_cache.h"

namespace gaitkit {

struct OverlayOptions {
  // The overlay's size relative to the video (0.5: half the width and height, a quarter of
  // the pixels to encode); the drawing scales with it.
  double scale = 1.0;
  // The frames as decoded for tracking (at `scale`), so the video is not decoded again;
  // null, or overflowed, decodes `video` (on its own thread).
  const FrameCache* frames = nullptr;
  // On a treadmill: the belt speed per frame is shown and a stance foot reads "on belt".
  const TreadmillEstimate* treadmill = nullptr;
};

// Streams the frames into `out` (H.264 from an ffmpeg process with x264's ultrafast preset,
// video/piped_video_writer.h; written to a temporary name and renamed when complete; never
// over an existing file unless `force`). `contacts` (one per leg, the gait stage's) colour the
// phases. Frames beyond the fit are copied without drawing. Returns the number of frames
// written. Throws Error for a video that cannot be read or written.
int WriteOverlayVideo(const Subject& subject, const WalkingPlane& plane, const TrialFit& fit,
                      const std::vector<ContactEvents>& contacts,
                      const std::vector<MarkerRow>& markers, const std::filesystem::path& video,
                      const std::filesystem::path& out, bool force,
                      const OverlayOptions& options = {});

// Opens `file` again and counts its frames: a full disk or a killed encoder leaves a file that
// does not open or holds fewer frames. Throws Error naming the file and both counts unless it
// holds `frames_expected`.
void CheckVideoFrames(const std::filesystem::path& file, int frames_expected,
                      const std::string& shown_name);

}  // namespace gaitkit
