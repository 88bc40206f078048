#pragma once

// A finished trial's output folder as the report reads it: summary.json (required) and every
// other output when it is there (joints.csv, strides.csv, cycles.csv, energy.csv, markers.csv,
// events.csv, steps.csv, fit.json, track.json, overlay.mp4). Tables are read by column name, so
// columns other stages add later (a stride `status`, belt speed) do not break the report; a
// file that is absent or unreadable is recorded with the reason, and the figures that need it
// are left out with that reason.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gaitkit {

// A CSV table addressed by column name.
class CsvTable {
 public:
  CsvTable() = default;
  // Throws Error naming the file when it cannot be read, is empty, or a row has another
  // number of cells than the header.
  static CsvTable Read(const std::filesystem::path& path);

  const std::filesystem::path& file() const { return file_; }
  std::size_t Rows() const { return rows_.size(); }
  bool Has(const std::string& column) const { return index_.count(column) > 0; }
  // The cell as text ("" for a column the file does not have).
  const std::string& Text(std::size_t row, const std::string& column) const;
  // The cell as a number: NaN for an empty or NaN cell and for a column the file does not
  // have. Throws Error (file, line, column) for a cell that is not a number.
  double Number(std::size_t row, const std::string& column) const;

 private:
  std::filesystem::path file_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;  // file line of each row
};

struct TrialFolder {
  std::filesystem::path dir;
  nlohmann::json summary;   // always present
  nlohmann::json fit;       // fit.json, null when absent
  nlohmann::json track;     // track.json, null when absent (point import)
  std::optional<CsvTable> joints, strides, cycles, energy, markers, events, steps;
  std::filesystem::path overlay;  // overlay.mp4, empty when absent
  // Why an input is not available, by file name ("absent", or the reader's message).
  std::map<std::string, std::string> unavailable;

  // "joints.csv is absent" style reason for figures that need `file`.
  std::string Reason(const std::string& file) const;
};

// Throws Error when summary.json is absent or not JSON (the report needs it); every other
// file is optional.
TrialFolder ReadTrialFolder(const std::filesystem::path& dir);
// Sets `t->overlay` (or its reason in `unavailable`) from whether DIR/overlay.mp4 is there now:
// ReadTrialFolder's own look, again for a report whose overlay was still being encoded.
void FindOverlay(const std::filesystem::path& dir, TrialFolder* t);

// A number at a dotted key path of `j` ("table1.step_length_mm"), nullopt when absent or null.
std::optional<double> JsonNumberAt(const nlohmann::json& j, const std::string& dotted_key);

}  // namespace gaitkit
