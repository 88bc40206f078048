#pragma once

// OpenSim's marker file (.trc, the Motion Analysis "track row column" text that OpenSim's
// TRCFileAdapter reads), written from markers.csv rows. Tab-separated:
//
//   PathFileType  4  (X/Y/Z)  trial.trc
//   DataRate  CameraRate  NumFrames  NumMarkers  Units  OrigDataRate  OrigDataStartFrame
//   OrigNumFrames 60  60  79  6  mm  60  1  79 Frame#  Time  hip_L      knee_L ...
//                 X1  Y1  Z1  X2  Y2  Z2 ...
//   (blank line, as in OpenSim's example files)
//   1  0  -330  103  12 ...
//
// Positions are the walking-plane frame in mm (X right in the image, Y up), and Z is the
// marker's lateral offset from the calibrated plane (mm, toward the camera): the depth at
// which its pixels were mapped, so the 3D point is the one the 2D mapping assumed. A marker
// that was not seen has three empty cells. Frame# is the video frame + 1 (TRC counts from 1).

#include <string>
#include <vector>

#include "gaitkit/config/subject.h"
#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

// `file_name` goes into the first line (OpenSim ignores it; it says where the file came from).
// Markers are in the subject's order, then any others in order of first appearance. Throws
// Error for rows with no frames, or frames whose times do not increase.
std::string TrcText(const std::vector<MarkerRow>& rows, const Subject& subject,
                    const std::string& file_name);

}  // namespace gaitkit
