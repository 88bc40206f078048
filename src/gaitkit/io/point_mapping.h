#pragma once

// The mapping file: which column of another tool's 2D points is which marker of the subject,
// plus what those files do not say (the frame rate, DeepLabCut's likelihood cutoff, DLTdv's
// camera and y origin). YAML, strict like the subject file: an unknown key, a marker the
// subject does not have, or a value out of range is an Error naming the file, line and key.
//
//   format: deeplabcut        # optional: deeplabcut | dltdv | gaitkit (else sniffed)
//   fps: 60                   # frames per second (neither tool writes it)
//   likelihood_min: 0.6       # DeepLabCut: visible when likelihood >= this
//   individual: bird1         # DeepLabCut multi-animal: the individual to read
//   camera: 1                 # DLTdv: the camera whose columns to read
//   y_origin: top             # DLTdv: top (DLTdv8) | bottom (DLTdv 5-7, Argus)
//   markers:                  # subject marker: DeepLabCut bodypart | DLTdv point number
//     hip_L: hip_left
//     knee_L: 2
//
// Defaults, written down: likelihood_min 0.6 is DeepLabCut's own pcutoff default (the
// cutoff its plots and filtered outputs use); camera 1; y_origin top. Without a mapping (or
// without `markers`), DeepLabCut bodyparts named like the subject's markers map by name;
// DLTdv points have no names, so a DLTdv file needs `markers`.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gaitkit/io/dltdv_xypts.h"
#include "gaitkit/io/pixel_points.h"
#include "gaitkit/config/subject.h"

namespace gaitkit {

inline constexpr double kDefaultLikelihoodMin = 0.6;  // DeepLabCut's pcutoff default

struct PointMappingEntry {
  std::string marker;  // the subject's marker
  std::string column;  // a bodypart name, or a point number ("3") or name ("pt3")
  std::string where;   // "M.yaml:7: markers.knee_L", for messages
};

struct PointMapping {
  std::string source;  // the mapping file; empty when there is none
  std::optional<PointFormat> format;
  std::optional<double> fps;
  std::optional<double> likelihood_min;
  std::optional<std::string> individual;
  std::optional<int> camera;
  std::optional<DltdvYOrigin> y_origin;
  std::vector<PointMappingEntry> markers;  // in file order; empty: map by name

  // "M.yaml: likelihood_min" style places of the keys given, for format checks.
  std::vector<std::pair<std::string, std::string>> keys_given;  // (key, where)
};

PointMapping ReadPointMapping(const std::filesystem::path& path, const Subject& subject);
// `source` names the text in messages.
PointMapping ParsePointMapping(const std::string& yaml_text, const std::string& source,
                               const Subject& subject);

}  // namespace gaitkit
