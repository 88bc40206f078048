#pragma once

// Where `gaitkit fit` (and `run --markers`) gets its markers: our own markers.csv, or 2D
// points from DeepLabCut or DLTdv (DESIGN.md §1, §3). The format is sniffed from the file's
// first line; a mapping file (io/point_mapping.h) says which column is which marker.
// Pixel formats are mapped onto the walking plane exactly as `gaitkit track` does: each
// marker at its leg's lateral offset (WalkingPlane::PixelToPlane), so an imported file and a
// tracked one give the same plane coordinates for the same pixels.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gaitkit/camera/camera_and_plane.h"
#include "gaitkit/camera/walking_plane.h"
#include "gaitkit/io/pixel_points.h"
#include "gaitkit/io/point_mapping.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

struct MarkerSourceOptions {
  std::filesystem::path file;
  std::filesystem::path mapping_file;  // empty: none (DeepLabCut bodyparts map by name)
  std::optional<WalkingPlane> plane;   // required for the pixel formats
  std::optional<double> fps;           // frames/s; overrides the mapping's `fps`

  void Check() const;
};

struct MarkerSourceReport {
  PointFormat format = PointFormat::kGaitkit;
  double fps = 0;             // 0 for markers.csv, which carries time_s itself
  int frames = 0;             // 0 .. the last frame in the file
  int markers = 0;            // subject markers found in the file
  double likelihood_min = 0;  // the DeepLabCut cutoff used
  double visible_fraction = 0;
  std::vector<std::string> warnings;
};

// Which of the three formats the file is, from its first line. Throws Error naming the file,
// line 1 and the three headers expected; a DLTdv sparse .tsv is refused with what to export.
PointFormat SniffPointFormat(const std::filesystem::path& file);

// The file's points as markers.csv rows: one row per mapped marker and frame, frames 0 to
// the last in the file (frames the file skips come out not visible), time_s = frame / fps.
// DeepLabCut: confidence = likelihood, visible = likelihood >= likelihood_min. DLTdv:
// confidence 1 where digitised, NaN gaps not visible. A point below the cutoff keeps its
// pixel and plane position (visible 0), to be looked at; a gap has none. Throws Error (naming the
// file, line, column or key and what was expected) for every failure listed in the readers, a
// mapped bodypart or point missing from the file, a mapping key that does not apply to the format,
// pixel input without a plane, no frame rate, and a visible point outside the calibrated
// image.
std::vector<MarkerRow> LoadMarkerSource(const Subject& subject, const MarkerSourceOptions& options,
                                        MarkerSourceReport* report = nullptr);

// Pixel points already read, matched to markers and mapped onto the plane (the second half
// of LoadMarkerSource, for callers that read the points themselves).
std::vector<MarkerRow> MarkerRowsFromPixels(const Subject& subject, const PixelPoints& points,
                                            const PointMapping& mapping, const WalkingPlane& plane,
                                            double fps, double likelihood_min,
                                            MarkerSourceReport* report);

}  // namespace gaitkit
