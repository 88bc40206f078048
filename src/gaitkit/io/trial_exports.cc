#include "gaitkit/io/trial_exports.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "gaitkit/config/subject.h"
#include "gaitkit/io/dlc_writer.h"
#include "gaitkit/io/joints_csv_reader.h"
#include "gaitkit/io/mot_writer.h"
#include "gaitkit/io/trc_writer.h"
#include "gaitkit/util/atomic_file.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace fs = std::filesystem;

ExportFormat ParseExportFormat(const std::string& name) {
  if (name == "trc") return ExportFormat::kTrc;
  if (name == "mot") return ExportFormat::kMot;
  if (name == "dlc") return ExportFormat::kDlc;
  throw Error("export format '" + name + "': expected trc, mot or dlc");
}

std::string ExportFileName(ExportFormat format) {
  switch (format) {
    case ExportFormat::kTrc:
      return "trial.trc";
    case ExportFormat::kMot:
      return "angles.mot";
    case ExportFormat::kDlc:
      return "dlc.csv";
  }
  return "";
}

namespace {

fs::path SubjectOf(const ExportOptions& options) {
  if (!options.subject.empty()) return options.subject;
  const fs::path summary = options.dir / "summary.json";
  std::ifstream in(summary);
  Check(static_cast<bool>(in), summary.string() +
                                   ": not found; pass --subject S.yaml (TRC needs the legs' "
                                   "lateral offsets)");
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(summary.string() + ": not valid JSON (" + e.what() + ")");
  }
  Check(
      s.contains("subject") && s["subject"].is_string() && !s["subject"].get<std::string>().empty(),
      summary.string() + ": no \"subject\" key; pass --subject S.yaml");
  return s["subject"].get<std::string>();
}

}  // namespace

fs::path ExportTrial(const ExportOptions& options, ExportFormat format) {
  const fs::path out = options.dir / ExportFileName(format);
  std::string text;
  switch (format) {
    case ExportFormat::kTrc:
      text = TrcText(ReadMarkersCsv(options.dir / "markers.csv"), LoadSubject(SubjectOf(options)),
                     out.filename().string());
      break;
    case ExportFormat::kMot:
      text = MotText(ReadJointsCsv(options.dir / "joints.csv"), "angles");
      break;
    case ExportFormat::kDlc:
      text = DeepLabCutCsvText(ReadMarkersCsv(options.dir / "markers.csv"));
      break;
  }
  WriteFileAtomically(out, text, options.force);
  return out;
}

}  // namespace gaitkit
