#pragma once

// Other tools' point files made from a sample's truth_markers.csv, for the importer tests
// (tests/pipeline/point_import_test.cc and tests/cli/fit_import_cli_test.cc): the truth
// pixels written as DeepLabCut and DLTdv8 would write them.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gaitkit/config/subject.h"
#include "gaitkit/io/trial_tables.h"

namespace gaitkit::testing {

inline std::map<std::pair<int, std::string>, const MarkerRow*> RowsByFrameAndMarker(
    const std::vector<MarkerRow>& rows, int* frames) {
  std::map<std::pair<int, std::string>, const MarkerRow*> at;
  *frames = 0;
  for (const MarkerRow& r : rows) {
    at[{r.frame, r.marker}] = &r;
    *frames = std::max(*frames, r.frame + 1);
  }
  return at;
}

// A DeepLabCut analyze_videos CSV: one bodypart per subject marker (named like it), x, y
// the truth pixels (OpenCV's convention is DeepLabCut's), likelihood the truth's visible
// share (the truth's visible ⇔ share >= 0.6, DeepLabCut's pcutoff).
inline void WriteDeepLabCutCsv(const Subject& subject, const std::vector<MarkerRow>& truth,
                               const std::filesystem::path& path) {
  int frames = 0;
  const auto at = RowsByFrameAndMarker(truth, &frames);
  std::string text = "scorer";
  for (std::size_t m = 0; m < subject.markers.size() * 3; ++m) {
    text += ",DLC_resnet50_doveDec13shuffle1_100000";
  }
  text += "\nbodyparts";
  for (const MarkerSpec& spec : subject.markers) {
    text += "," + spec.name + "," + spec.name + "," + spec.name;
  }
  text += "\ncoords";
  for (std::size_t m = 0; m < subject.markers.size(); ++m) text += ",x,y,likelihood";
  text += "\n";
  char cell[96];
  for (int f = 0; f < frames; ++f) {
    text += std::to_string(f);
    for (const MarkerSpec& spec : subject.markers) {
      const MarkerRow& r = *at.at({f, spec.name});
      std::snprintf(cell, sizeof cell, ",%.4f,%.4f,%.3f", r.u_px, r.v_px, r.confidence);
      text += cell;
    }
    text += "\n";
  }
  std::ofstream(path, std::ios::binary) << text;
}

// A DLTdv8 xypts.csv (camera 1; point k is the subject's k-th marker) with X, Y = the truth
// pixel + 1 (DLTdv8 counts from 1 at the top-left pixel's centre) and NaN where the truth
// calls the marker hidden, as a person digitising would leave it; and the mapping file that
// goes with it.
inline void WriteDltdvXypts(const Subject& subject, const std::vector<MarkerRow>& truth,
                            const std::filesystem::path& path,
                            const std::filesystem::path& mapping_path) {
  int frames = 0;
  const auto at = RowsByFrameAndMarker(truth, &frames);
  std::string text, mapping = "format: dltdv\nfps: 60\nmarkers:\n";
  for (std::size_t p = 0; p < subject.markers.size(); ++p) {
    const std::string pt = "pt" + std::to_string(p + 1) + "_cam1_";
    text += (p ? "," : "") + pt + "X," + pt + "Y";
    mapping += "  " + subject.markers[p].name + ": " + std::to_string(p + 1) + "\n";
  }
  text += "\n";
  char cell[96];
  for (int f = 0; f < frames; ++f) {
    for (std::size_t p = 0; p < subject.markers.size(); ++p) {
      const MarkerRow& r = *at.at({f, subject.markers[p].name});
      if (r.visible) {
        std::snprintf(cell, sizeof cell, "%s%.4f,%.4f", p ? "," : "", r.u_px + 1, r.v_px + 1);
      } else {
        std::snprintf(cell, sizeof cell, "%sNaN,NaN", p ? "," : "");
      }
      text += cell;
    }
    text += "\n";
  }
  std::ofstream(path, std::ios::binary) << text;
  std::ofstream(mapping_path, std::ios::binary) << mapping;
}

}  // namespace gaitkit::testing
