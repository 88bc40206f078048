#pragma once

// Reads our own joints.csv (the fit's, with or without the *_sd_deg columns) or a synth
// truth_joints.csv back into rows, for the exports and for library users.

#include <filesystem>
#include <vector>

#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

// Columns are found by name in the header: the contract's twelve are required, `bridged`
// and the *_sd_deg columns are optional. Throws Error naming the file and line for a missing
// column, a short row, or a cell that is not a number (an sd may be empty).
std::vector<JointRow> ReadJointsCsv(const std::filesystem::path& path);

}  // namespace gaitkit
