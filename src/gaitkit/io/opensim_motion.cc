#include "gaitkit/io/opensim_motion.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "gaitkit/util/error.h"

namespace gaitkit {
namespace {

std::string Trim(const std::string& s) {
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  const auto begin = std::find_if_not(s.begin(), s.end(), space);
  const auto end = std::find_if_not(s.rbegin(), s.rend(), space).base();
  return begin < end ? std::string(begin, end) : std::string();
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Labels are tab-separated in files OpenSim writes (a label may then hold a space); a file
// without tabs is split on any whitespace.
std::vector<std::string> SplitLabels(const std::string& line) {
  std::vector<std::string> out;
  const bool tabs = line.find('\t') != std::string::npos;
  std::stringstream in(line);
  std::string field;
  if (tabs) {
    while (std::getline(in, field, '\t')) {
      field = Trim(field);
      if (!field.empty()) out.push_back(field);
    }
  } else {
    while (in >> field) out.push_back(field);
  }
  return out;
}

int HeaderInteger(const std::string& where, const std::string& key, const std::string& value) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(value.c_str(), &end, 10);
  Check(!value.empty() && *end == '\0' && errno == 0 && v >= 0 && v <= 1 << 30,
        where + ": " + key + "=" + value + ": expected a whole number >= 0");
  return static_cast<int>(v);
}

}  // namespace

bool OpenSimMotion::Has(const std::string& label) const {
  return std::find(labels.begin(), labels.end(), label) != labels.end();
}

int OpenSimMotion::ColumnIndex(const std::string& label) const {
  const auto it = std::find(labels.begin(), labels.end(), label);
  if (it == labels.end()) throw Error(source + ": no column is labelled '" + label + "'");
  return static_cast<int>(it - labels.begin());
}

Eigen::VectorXd OpenSimMotion::Column(const std::string& label) const {
  return values.col(ColumnIndex(label));
}

OpenSimMotion ParseOpenSimMotion(std::istream& in, const std::string& source) {
  OpenSimMotion m;
  m.source = source;
  std::string line;
  int line_no = 0;
  const auto where = [&](int n) { return source + ":" + std::to_string(n); };

  // Header.
  bool ended = false;
  std::map<std::string, int> key_line;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string text = Trim(line);
    if (text.empty()) continue;
    if (Lower(text) == "endheader") {
      ended = true;
      break;
    }
    const auto eq = text.find('=');
    if (eq == std::string::npos) {
      if (m.title.empty() && m.header.empty()) m.title = text;
      continue;  // free text (a title or a comment) carries no data
    }
    const std::string key = Trim(text.substr(0, eq)), value = Trim(text.substr(eq + 1));
    Check(!key.empty(), where(line_no) + ": a header line '" + text + "' has no key before '='");
    m.header[key] = value;
    key_line[key] = line_no;
  }
  Check(ended, source + ": no 'endheader' line; an OpenSim .mot/.sto header ends with one");

  if (auto it = m.header.find("inDegrees"); it != m.header.end()) {
    const std::string v = Lower(it->second);
    Check(v == "yes" || v == "no",
          where(key_line["inDegrees"]) + ": inDegrees=" + it->second + ": expected yes or no");
    m.in_degrees = v == "yes";
  }

  // Column labels.
  int labels_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (Trim(line).empty()) continue;
    labels_line = line_no;
    m.labels = SplitLabels(line);
    break;
  }
  Check(labels_line > 0, source + ": no column labels after 'endheader'");
  Check(Lower(m.labels[0]) == "time",
        where(labels_line) + ": the first column is '" + m.labels[0] + "'; expected 'time'");
  std::set<std::string> seen;
  for (const std::string& l : m.labels) {
    Check(seen.insert(l).second, where(labels_line) + ": the column '" + l + "' appears twice");
  }
  if (auto it = m.header.find("nColumns"); it != m.header.end()) {
    const int n = HeaderInteger(where(key_line["nColumns"]), "nColumns", it->second);
    Check(n == static_cast<int>(m.labels.size()),
          where(key_line["nColumns"]) + ": nColumns=" + it->second + " but line " +
              std::to_string(labels_line) + " has " + std::to_string(m.labels.size()) +
              " column labels");
  }

  // Rows.
  const int columns = static_cast<int>(m.labels.size());
  std::vector<double> data;
  int rows = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (Trim(line).empty()) continue;
    std::stringstream fields(line);
    std::string token;
    int k = 0;
    while (fields >> token) {
      ++k;
      Check(k <= columns, where(line_no) + ": more than " + std::to_string(columns) +
                              " values; expected one per column label");
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      Check(*end == '\0',
            where(line_no) + ": column '" + m.labels[k - 1] + "': '" + token + "' is not a number");
      data.push_back(v);
    }
    Check(k == columns, where(line_no) + ": " + std::to_string(k) + " values; expected " +
                            std::to_string(columns) + " (one per column label)");
    const double t = data[data.size() - columns];
    Check(std::isfinite(t), where(line_no) + ": the time is not a finite number");
    if (rows > 0) {
      const double previous = data[data.size() - 2 * columns];
      Check(t > previous, where(line_no) + ": time " + std::to_string(t) +
                              " s does not increase (the row before is at " +
                              std::to_string(previous) + " s)");
    }
    ++rows;
  }
  Check(rows > 0, source + ": no data rows after the column labels (line " +
                      std::to_string(labels_line) + ")");
  if (auto it = m.header.find("nRows"); it != m.header.end()) {
    const int n = HeaderInteger(where(key_line["nRows"]), "nRows", it->second);
    Check(n == rows, where(key_line["nRows"]) + ": nRows=" + it->second + " but the file has " +
                         std::to_string(rows) + " data rows");
  }
  m.values =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          data.data(), rows, columns);
  return m;
}

OpenSimMotion ReadOpenSimMotion(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path.string() + ": file not found");
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot be read");
  return ParseOpenSimMotion(in, path.string());
}

}  // namespace gaitkit
