#include "gaitkit/io/marker_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <regex>

#include "gaitkit/io/csv_cells.h"
#include "gaitkit/io/deeplabcut_csv.h"
#include "gaitkit/io/dltdv_xypts.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/input_limits.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

// A visible point may lie this far outside the image (DeepLabCut's location refinement can
// put a point at the very edge a pixel or two out); further out, the points come from another
// resolution or a cropped video, and the plane mapping would be wrong.
constexpr double kOutsideImageTolerancePx = 3;

std::string Joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

bool AllDigits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Which point of the file an entry names: a DeepLabCut bodypart by name; a DLTdv point by
// number (its "ptN" column, or the N-th point when the header names points otherwise) or by
// its header name.
int FindColumn(const PixelPoints& points, PointFormat format, const std::string& column) {
  if (format == PointFormat::kDltdv && AllDigits(column)) {
    const int found = points.Find("pt" + column);
    if (found >= 0) return found;
    const int n = column.size() < 6 ? std::stoi(column) : 0;
    const bool numbered = std::any_of(points.names.begin(), points.names.end(),
                                      [](const std::string& s) { return s.rfind("pt", 0) == 0; });
    if (!numbered && n >= 1 && n <= static_cast<int>(points.names.size())) return n - 1;
    return -1;
  }
  return points.Find(column);
}

void CheckKeysApply(const PointMapping& mapping, PointFormat format,
                    const std::filesystem::path& file) {
  for (const auto& [key, where] : mapping.keys_given) {
    const bool dlc_only = key == "likelihood_min" || key == "individual";
    const bool dltdv_only = key == "camera" || key == "y_origin";
    const bool pixel_only = key == "markers" || key == "fps";
    std::string applies;
    if (dlc_only && format != PointFormat::kDeepLabCut) applies = "DeepLabCut files";
    if (dltdv_only && format != PointFormat::kDltdv) applies = "DLTdv files";
    if (pixel_only && format == PointFormat::kGaitkit) {
      applies = "DeepLabCut and DLTdv files (markers.csv names its markers and carries time_s)";
    }
    Check(applies.empty(), where + ": applies to " + applies + "; " + file.string() + " is a " +
                               PointFormatName(format));
  }
}

}  // namespace

void MarkerSourceOptions::Check() const {
  gaitkit::Check(!file.empty(), "markers: no input file given");
  gaitkit::Check(!fps || (*fps > 0 && std::isfinite(*fps)),
                 "markers: the frame rate must be a number > 0 frames/s, got " +
                     std::to_string(fps.value_or(0)));
}

PointFormat SniffPointFormat(const std::filesystem::path& file) {
  Check(std::filesystem::exists(file), file.string() + ": file not found");
  CheckFileSize(file, kMaxCsvFileBytes, "points file");  // before a first line of any length
  std::ifstream in(file, std::ios::binary);
  Check(static_cast<bool>(in), file.string() + ": cannot be read");
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  if (first.rfind("\x89HDF", 0) == 0) return PointFormat::kDeepLabCut;  // the reader says why not
  for (std::string* s : {&first, &second}) {
    if (!s->empty() && s->back() == '\r') s->pop_back();
  }
  if (first.rfind("\xEF\xBB\xBF", 0) == 0) first.erase(0, 3);
  Check(!first.empty() || !second.empty(), file.string() + ": empty file");
  // DLTdv8's sparse save: a title line, then "rows<TAB>columns<TAB>nonzeros".
  static const std::regex kSparse(R"([0-9]+\t[0-9]+\t[0-9]+)");
  Check(!std::regex_match(second, kSparse),
        file.string() +
            ":2: a DLTdv sparse (.tsv) file; gaitkit reads the flat CSV export "
            "(<prefix>xypts.csv, with pt1_cam1_X,pt1_cam1_Y,... columns): save as CSV in DLTdv");
  if (first.rfind("frame,time_s,", 0) == 0) return PointFormat::kGaitkit;
  const std::optional<std::vector<std::string>> cells = SplitCsvLine(first);
  if (cells && !cells->empty()) {
    if ((*cells)[0] == "scorer") return PointFormat::kDeepLabCut;
    static const std::regex kDltdvColumn(R"(.+_cam[0-9]+_[XY])");
    if (std::regex_match((*cells)[0], kDltdvColumn)) return PointFormat::kDltdv;
  }
  throw Error(file.string() +
              ":1: not a markers file gaitkit knows; expected our markers.csv "
              "header '" +
              std::string(kMarkersCsvHeader) +
              "', DeepLabCut's header rows 'scorer,...' / 'bodyparts,...' / 'coords,...', or "
              "DLTdv's 'pt1_cam1_X,pt1_cam1_Y,...'; got " +
              QuoteForMessage(first));
}

std::vector<MarkerRow> MarkerRowsFromPixels(const Subject& subject, const PixelPoints& points,
                                            const PointMapping& mapping, const WalkingPlane& plane,
                                            double fps, double likelihood_min,
                                            MarkerSourceReport* report) {
  const PointFormat format = points.format;
  const std::string header = points.source.string() + ":" + std::to_string(points.names_line);
  const std::string noun = format == PointFormat::kDltdv ? "point" : "bodypart";
  // (subject marker, column of the file), in the subject's marker order.
  std::vector<std::pair<const MarkerSpec*, int>> used;
  std::vector<std::string> absent;
  if (!mapping.markers.empty()) {
    for (const MarkerSpec& spec : subject.markers) {
      const auto entry =
          std::find_if(mapping.markers.begin(), mapping.markers.end(),
                       [&](const PointMappingEntry& e) { return e.marker == spec.name; });
      if (entry == mapping.markers.end()) {
        absent.push_back(spec.name);
        continue;
      }
      const int column = FindColumn(points, format, entry->column);
      Check(column >= 0, header + ": no " + noun + " '" + entry->column + "' (mapped to " +
                             spec.name + " at " + entry->where + "); the file's " + noun +
                             "s are: " + Joined(points.names));
      used.emplace_back(&spec, column);
    }
  } else {
    Check(format == PointFormat::kDeepLabCut,
          points.source.string() +
              ": DLTdv points have no names, so a mapping file must say which point is which "
              "marker (markers: {hip_L: 1, knee_L: 2, ...})");
    for (const MarkerSpec& spec : subject.markers) {
      const int column = points.Find(spec.name);
      if (column >= 0) {
        used.emplace_back(&spec, column);
      } else {
        absent.push_back(spec.name);
      }
    }
    std::vector<std::string> wanted;
    for (const MarkerSpec& spec : subject.markers) wanted.push_back(spec.name);
    Check(!used.empty(), header + ": no bodypart is named like a marker of " + subject.file + " (" +
                             Joined(wanted) + "); the file's bodyparts are " +
                             Joined(points.names) +
                             "; write a mapping file whose `markers:` pairs them up");
  }
  if (report && !absent.empty()) {
    report->warnings.push_back(points.source.string() + ": no " + noun + " for the subject's " +
                               Joined(absent) + "; the fit goes without them");
  }

  int frames = 0;
  for (int f : points.frames) frames = std::max(frames, f + 1);
  // Rows are made for every frame up to the last; a frame number from an image name can be
  // anything, so a sane bound keeps a typo from asking for gigabytes.
  constexpr int kMaxFrames = 10'000'000;  // 46 h at 60 fps
  Check(frames <= kMaxFrames, points.source.string() + ": frame " + std::to_string(frames - 1) +
                                  " is beyond the " + std::to_string(kMaxFrames) +
                                  " frames gaitkit handles in one trial");
  std::vector<int> row_of_frame(frames, -1);
  for (std::size_t r = 0; r < points.frames.size(); ++r) row_of_frame[points.frames[r]] = r;

  const CameraModel& camera = plane.camera;
  std::vector<MarkerRow> rows;
  rows.reserve(static_cast<std::size_t>(frames) * used.size());
  int visible = 0, missed_plane = 0;
  for (int f = 0; f < frames; ++f) {
    const int r = row_of_frame[f];
    for (const auto& [spec, column] : used) {
      MarkerRow row{f,    f / fps, spec->name, spec->leg, spec->joint, kNaN,
                    kNaN, kNaN,    kNaN,       false,     0.0};
      const PixelSample s = r >= 0 ? points.samples[column][r] : PixelSample{};
      if (s.Present()) {
        row.u_px = s.u_px, row.v_px = s.v_px;
        row.confidence = points.has_likelihood ? s.likelihood : 1.0;
        row.visible = points.has_likelihood ? s.likelihood >= likelihood_min : true;
        const bool inside = s.u_px >= -0.5 - kOutsideImageTolerancePx &&
                            s.v_px >= -0.5 - kOutsideImageTolerancePx &&
                            s.u_px <= camera.width_px - 0.5 + kOutsideImageTolerancePx &&
                            s.v_px <= camera.height_px - 0.5 + kOutsideImageTolerancePx;
        if (row.visible) {
          char where[160];
          std::snprintf(where, sizeof where, ":%d: %s '%s' at (%.1f, %.1f) px", points.lines[r],
                        noun.c_str(), points.names[column].c_str(), s.u_px, s.v_px);
          Check(inside, points.source.string() + where + " lies outside the calibrated " +
                            std::to_string(camera.width_px) + "x" +
                            std::to_string(camera.height_px) +
                            " px image: points from a video of another size, a cropped video, "
                            "or the wrong calibration?");
        }
        if (inside) {
          try {
            const Eigen::Vector2d p = plane.PixelToPlane(Eigen::Vector2d(s.u_px, s.v_px),
                                                         MarkerLateralOffsetM(subject, *spec));
            row.x_mm = p.x() * kMToMm, row.y_mm = p.y() * kMToMm;
          } catch (const Error&) {
            // The pixel's ray misses the plane (above the horizon): not a marker position.
            if (row.visible) ++missed_plane;
            row.visible = false;
          }
        }
      }
      visible += row.visible;
      rows.push_back(row);
    }
  }
  if (report) {
    report->fps = fps;
    report->frames = frames;
    report->markers = static_cast<int>(used.size());
    report->likelihood_min = points.has_likelihood ? likelihood_min : 0;
    report->visible_fraction = rows.empty() ? 0.0 : double(visible) / rows.size();
    if (missed_plane > 0) {
      report->warnings.push_back(points.source.string() + ": " + std::to_string(missed_plane) +
                                 " visible points see no point of the walking plane (above its "
                                 "horizon) and were left out");
    }
  }
  return rows;
}

std::vector<MarkerRow> LoadMarkerSource(const Subject& subject, const MarkerSourceOptions& options,
                                        MarkerSourceReport* report) {
  options.Check();
  MarkerSourceReport local;
  MarkerSourceReport* out = report ? report : &local;
  *out = MarkerSourceReport{};
  const PointMapping mapping = options.mapping_file.empty()
                                   ? PointMapping{}
                                   : ReadPointMapping(options.mapping_file, subject);
  const PointFormat format = SniffPointFormat(options.file);
  out->format = format;
  if (mapping.format && *mapping.format != format) {
    std::string where;
    for (const auto& [key, w] : mapping.keys_given) {
      if (key == "format") where = w;
    }
    throw Error(where + ": says " + PointFormatName(*mapping.format) + ", but " +
                options.file.string() + " is a " + PointFormatName(format) +
                " (from its first line)");
  }
  CheckKeysApply(mapping, format, options.file);

  if (format == PointFormat::kGaitkit) {
    if (options.fps) {
      out->warnings.push_back(options.file.string() +
                              ": markers.csv carries time_s; the frame rate given is not used");
    }
    std::vector<MarkerRow> rows = ReadMarkersCsv(options.file);
    int frames = 0, visible = 0;
    std::vector<std::string> names;
    for (const MarkerRow& r : rows) {
      frames = std::max(frames, r.frame + 1);
      visible += r.visible;
      if (std::find(names.begin(), names.end(), r.marker) == names.end()) names.push_back(r.marker);
    }
    out->frames = frames;
    out->markers = static_cast<int>(names.size());
    out->visible_fraction = rows.empty() ? 0.0 : double(visible) / rows.size();
    return rows;
  }

  const std::string kind = PointFormatName(format);
  Check(options.plane.has_value(),
        options.file.string() + ": a " + kind +
            " is in pixels; mapping it onto the walking plane needs the camera and the plane "
            "(--camera camera.yaml --plane plane.yaml)");
  const std::optional<double> fps = options.fps ? options.fps : mapping.fps;
  Check(fps.has_value(), options.file.string() + ": a " + kind +
                             " carries no frame rate; give it with --fps, or `fps:` in the "
                             "mapping file");
  PixelPoints points;
  if (format == PointFormat::kDeepLabCut) {
    DeepLabCutOptions dlc;
    dlc.individual = mapping.individual.value_or("");
    points = ReadDeepLabCutCsv(options.file, dlc);
  } else {
    DltdvOptions dltdv;
    dltdv.camera = mapping.camera.value_or(1);
    dltdv.y_origin = mapping.y_origin.value_or(DltdvYOrigin::kTop);
    dltdv.image_height_px = options.plane->camera.height_px;
    points = ReadDltdvXypts(options.file, dltdv);
  }
  return MarkerRowsFromPixels(subject, points, mapping, *options.plane, *fps,
                              mapping.likelihood_min.value_or(kDefaultLikelihoodMin), out);
}

}  // namespace gaitkit
