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
#include "gaitkit/gait/treadmill.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

// Streams `video` frame by frame into `out` (H.264, written to a temporary name and renamed
// when complete; never over an existing file unless `force`). Frames beyond the fit are
// copied without drawing. Throws Error for a video that cannot be read or written.
void WriteOverlayVideo(const Subject& subject, const WalkingPlane& plane, const TrialFit& fit,
                       const std::vector<MarkerRow>& markers, const std::filesystem::path& video,
                       const std::filesystem::path& out, bool force,
                       const TreadmillEstimate* treadmill = nullptr);

}  // namespace gaitkit
