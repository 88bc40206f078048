#pragma once

// OpenSim motion (.mot) and storage (.sto) files: header lines up to `endheader` (key=value
// pairs such as version, nRows, nColumns, inDegrees, and an optional title line), one line of
// column labels (the first is `time`), then one row of numbers per sample, tab- or
// space-separated. Rotational coordinates are in degrees when the header says inDegrees=yes;
// translations are in metres either way.

#include <Eigen/Core>
#include <filesystem>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace gaitkit {

struct OpenSimMotion {
  std::string source;                         // the file, for messages
  std::string title;                          // the header line without '=', if any
  std::map<std::string, std::string> header;  // every key=value line
  bool in_degrees = false;                    // inDegrees=yes; OpenSim reads a missing key as "no"
  std::vector<std::string> labels;            // labels[0] is "time"
  Eigen::MatrixXd values;                     // rows × labels.size(), column 0 the time in s

  int NumRows() const { return static_cast<int>(values.rows()); }
  bool Has(const std::string& label) const;
  // Column index of `label`; throws Error naming the file and the label.
  int ColumnIndex(const std::string& label) const;
  Eigen::VectorXd Column(const std::string& label) const;
  Eigen::VectorXd TimeS() const { return values.col(0); }
};

// Throws Error naming the file and line for a missing `endheader`, a header value that is not
// what its key needs (inDegrees yes/no, nRows and nColumns integers that match the data), a
// first label other than `time`, a repeated label, a row with the wrong number of values, a
// value that is not a number, and times that do not increase.
OpenSimMotion ReadOpenSimMotion(const std::filesystem::path& path);
// The same from a stream; `source` names it in messages.
OpenSimMotion ParseOpenSimMotion(std::istream& in, const std::string& source);

}  // namespace gaitkit
