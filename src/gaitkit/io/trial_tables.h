#pragma once

// The tidy per-frame tables of DESIGN.md §4: markers.csv (one row per marker per frame) and
// joints.csv (one row per leg per frame). Values are in file units (px, mm, deg).

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "gaitkit/track/marker_row.h"

namespace gaitkit {

struct JointRow {
  int frame = 0;
  double time_s = 0;
  std::string leg;
  double hip_deg = 0, knee_deg = 0, ankle_deg = 0;
  double hip_x_mm = 0, hip_y_mm = 0, foot_x_mm = 0, foot_y_mm = 0;  // sagittal frame
  bool contact = false;
  double fit_residual_mm = 0;
  // A trailing column beyond the contract's: 1 where a marker of the leg was missing in this
  // frame, so the angles there come from the smoothness prior (a gap bridged by the fit).
  bool bridged = false;
  // Trailing columns of the fit's joints.csv: the standard deviation of each angle
  // (ceres::Covariance of the frame's angle block), larger inside a bridged gap. NaN where it
  // could not be computed; the synth's truth_joints.csv leaves these columns out.
  double hip_sd_deg = std::numeric_limits<double>::quiet_NaN();
  double knee_sd_deg = std::numeric_limits<double>::quiet_NaN();
  double ankle_sd_deg = std::numeric_limits<double>::quiet_NaN();
};

inline constexpr const char* kMarkersCsvHeader =
    "frame,time_s,marker,leg,joint,u_px,v_px,x_mm,y_mm,visible,confidence";
inline constexpr const char* kMarkersAngleColumn = "angle_deg";
inline constexpr const char* kJointsCsvHeader =
    "frame,time_s,leg,hip_deg,knee_deg,ankle_deg,hip_x_mm,hip_y_mm,foot_x_mm,foot_y_mm,contact,"
    "fit_residual_mm,bridged";
inline constexpr const char* kJointsSdColumns = "hip_sd_deg,knee_sd_deg,ankle_sd_deg";

std::string MarkersCsv(const std::vector<MarkerRow>& rows);
// With `with_sd`, the three *_sd_deg columns follow `bridged` (the fit's output; a NaN sd is
// written as an empty cell).
std::string JointsCsv(const std::vector<JointRow>& rows, bool with_sd = false);

// Reads our own markers.csv (or a synth truth_markers.csv), with or without the trailing
// angle_deg column (io/markers_csv_reader.cc). Throws Error naming the file, line and field
// for a wrong header (a BOM is ignored), a short row, a value that is not a decimal number,
// a frame that is not an integer in 0..kMaxFrameIndex, frames that do not run 0, 1, 2, ...
// without a gap, a time that does not increase from frame to frame (or differs within one),
// a pixel beyond ±kMaxAbsPixel or a plane coordinate beyond ±kMaxAbsPlaneMm, a confidence
// outside [0, 1] (it may be empty or NaN only where visible is 0), and a marker listed twice
// in one frame with different values (an exact repeat is dropped). A position may be NaN or
// empty only where visible is 0.
std::vector<MarkerRow> ReadMarkersCsv(const std::filesystem::path& path);

}  // namespace gaitkit
