#include "gaitkit/report/trial_folder.h"

#include <fstream>
#include <limits>
#include <sstream>

#include "gaitkit/io/csv_cells.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace fs = std::filesystem;

CsvTable CsvTable::Read(const fs::path& path) {
  CsvTable t;
  t.file_ = path;
  std::vector<CsvLine> lines = ReadCsvLines(path);
  Check(!lines.empty(), path.string() + ": empty file, expected a header line");
  for (std::size_t c = 0; c < lines[0].cells.size(); ++c) t.index_[lines[0].cells[c]] = c;
  const std::size_t width = lines[0].cells.size();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    Check(lines[i].cells.size() == width,
          path.string() + ":" + std::to_string(lines[i].number) + ": " +
              std::to_string(lines[i].cells.size()) + " cells, expected " + std::to_string(width) +
              " as in the header");
    t.rows_.push_back(std::move(lines[i].cells));
    t.lines_.push_back(lines[i].number);
  }
  return t;
}

const std::string& CsvTable::Text(std::size_t row, const std::string& column) const {
  static const std::string kEmpty;
  const auto it = index_.find(column);
  return it == index_.end() ? kEmpty : rows_.at(row)[it->second];
}

double CsvTable::Number(std::size_t row, const std::string& column) const {
  const auto it = index_.find(column);
  if (it == index_.end()) return std::numeric_limits<double>::quiet_NaN();
  return CsvNumber(rows_.at(row)[it->second], file_, lines_[row], static_cast<int>(it->second) + 1,
                   column);
}

std::string TrialFolder::Reason(const std::string& file) const {
  const auto it = unavailable.find(file);
  return it == unavailable.end() ? "" : file + " " + it->second;
}

TrialFolder ReadTrialFolder(const fs::path& dir) {
  TrialFolder t;
  t.dir = dir;
  const fs::path summary = dir / "summary.json";
  Check(fs::is_regular_file(summary),
        summary.string() + ": not found; gaitkit report reads a gaitkit run output folder");
  try {
    std::ifstream in(summary);
    t.summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(summary.string() + ": not valid JSON (" + e.what() + ")");
  }
  Check(t.summary.is_object(), summary.string() + ": expected a JSON object");

  auto json_file = [&](const char* name, nlohmann::json* out) {
    const fs::path p = dir / name;
    if (!fs::is_regular_file(p)) {
      t.unavailable[name] = "is absent";
      return;
    }
    try {
      std::ifstream in(p);
      *out = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      t.unavailable[name] = std::string("is not valid JSON (") + e.what() + ")";
    }
  };
  json_file("fit.json", &t.fit);
  json_file("track.json", &t.track);

  auto table = [&](const char* name, std::optional<CsvTable>* out) {
    const fs::path p = dir / name;
    if (!fs::is_regular_file(p)) {
      t.unavailable[name] = "is absent";
      return;
    }
    try {
      *out = CsvTable::Read(p);
    } catch (const Error& e) {
      t.unavailable[name] = std::string("could not be read: ") + e.what();
    }
  };
  table("joints.csv", &t.joints);
  table("strides.csv", &t.strides);
  table("cycles.csv", &t.cycles);
  table("energy.csv", &t.energy);
  table("markers.csv", &t.markers);
  table("events.csv", &t.events);
  table("steps.csv", &t.steps);
  FindOverlay(dir, &t);
  return t;
}

void FindOverlay(const fs::path& dir, TrialFolder* t) {
  t->overlay.clear();
  t->unavailable.erase("overlay.mp4");
  if (fs::is_regular_file(dir / "overlay.mp4")) {
    t->overlay = dir / "overlay.mp4";
  } else {
    t->unavailable["overlay.mp4"] = "is absent (points were imported, or --no-overlay)";
  }
}

std::optional<double> JsonNumberAt(const nlohmann::json& j, const std::string& dotted_key) {
  const nlohmann::json* node = &j;
  std::stringstream keys(dotted_key);
  for (std::string key; std::getline(keys, key, '.');) {
    if (!node->is_object() || !node->contains(key)) return std::nullopt;
    node = &(*node)[key];
  }
  if (!node->is_number()) return std::nullopt;
  return node->get<double>();
}

}  // namespace gaitkit
