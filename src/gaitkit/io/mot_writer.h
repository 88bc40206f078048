#pragma once

// OpenSim's motion file (.mot) of the fitted joint angles, written from joints.csv rows, in
// the layout OpenSim's Storage / STOFileAdapter reads (and io/opensim_motion reads back):
//
//   angles                                  <- the name (title line)
//   version=1
//   nRows=79
//   nColumns=7
//   inDegrees=yes
//   endheader
//   time  hip_flexion_l  knee_angle_l  ankle_angle_l  hip_flexion_r  ...
//
// tab-separated, one row per frame. Columns follow OpenSim's gait models' coordinate names
// with the leg as suffix (`_l`/`_r` for legs named left/right, else `_<leg>`), but the values
// are gaitkit's DH joint variables θ2 (hip), θ3 (knee), θ4 (ankle) in degrees, not an OpenSim
// model's anatomical angles: a model that reads them must use the same convention. A leg with
// no row at some frame gets NaN there (OpenSim reads NaN as missing).

#include <string>
#include <vector>

#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

// The column suffix of a leg: "l" for left, "r" for right, else the leg's name.
std::string MotLegSuffix(const std::string& leg);

// Throws Error for no rows, a frame with two times, or times that do not increase.
std::string MotText(const std::vector<JointRow>& rows, const std::string& name);

}  // namespace gaitkit
