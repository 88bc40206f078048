#pragma once

// One marker in one frame: the track stage's result and the fit stage's input (markers.csv's
// row, DESIGN.md §4; read and written by io/trial_tables.h). Values in file units (px, mm).

#include <limits>
#include <string>

namespace gaitkit {

struct MarkerRow {
  int frame = 0;
  double time_s = 0;
  std::string marker, leg, joint;
  double u_px = 0, v_px = 0, x_mm = 0, y_mm = 0;  // x, y in the plane frame
  bool visible = false;
  double confidence = 0;
  // The marker's own orientation in the plane frame, deg, counter-clockwise (an AprilTag's
  // x axis); NaN for a coloured dot. Written as a trailing `angle_deg` column only when some
  // row has one, so colour-marker files keep the contract's eleven columns.
  double angle_deg = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace gaitkit
