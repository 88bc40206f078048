#include "gaitkit/io/study_manifest.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "gaitkit/io/csv_cells.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/number_format.h"

namespace gaitkit {
namespace fs = std::filesystem;
namespace {

const std::set<std::string> kKnownColumns = {
    "trial", "subject", "video",     "markers", "camera",           "plane",
    "mapping", "fps",   "treadmill", "board",   "calibration_images", "plane_image"};

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool ValidTrialId(const std::string& id) {
  if (id.empty() || id == "." || id == ".." || id == "study") return false;
  for (char c : id) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<std::string> StudyTrial::RunArguments() const {
  std::vector<std::string> args = {"--subject", subject.string()};
  if (!video.empty()) args.insert(args.end(), {"--video", video.string()});
  if (!markers.empty()) args.insert(args.end(), {"--markers", markers.string()});
  if (!camera.empty()) args.insert(args.end(), {"--camera", camera.string()});
  if (!camera_job.empty()) {
    StudyCameraJob job;
    job.id = camera_job;
    args.insert(args.end(), {"--camera", job.CameraFile().string()});
  }
  if (!plane.empty()) args.insert(args.end(), {"--plane", plane.string()});
  if (!plane_job.empty()) {
    StudyPlaneJob job;
    job.id = plane_job;
    args.insert(args.end(), {"--plane", job.PlaneFile().string()});
  }
  if (!mapping.empty()) args.insert(args.end(), {"--mapping", mapping.string()});
  if (fps) args.insert(args.end(), {"--fps", FormatSignificant(*fps, 10)});
  // The manifest's default is overground ("none"); auto detects the belt, a number states it.
  args.insert(args.end(), {"--treadmill", treadmill});
  return args;
}

std::vector<fs::path> StudyTrial::Inputs() const {
  std::vector<fs::path> inputs;
  for (const fs::path* p : {&subject, &video, &markers, &camera, &plane, &mapping}) {
    if (!p->empty()) inputs.push_back(*p);
  }
  return inputs;
}

StudyManifest ReadStudyManifest(const fs::path& path) {
  const std::vector<CsvLine> lines = ReadCsvLines(path);
  Check(!lines.empty(), path.string() +
                            ": empty file; expected a header naming the columns "
                            "trial,subject,video|markers,camera,plane,...");
  StudyManifest m;
  m.file = path;
  const fs::path base = fs::absolute(path).parent_path();
  const CsvLine& header = lines[0];
  const std::string head = path.string() + ":" + std::to_string(header.number);
  std::map<std::string, int> column;  // name -> 0-based index
  for (std::size_t c = 0; c < header.cells.size(); ++c) {
    const std::string name = Trim(header.cells[c]);
    Check(!name.empty(), head + ": column " + std::to_string(c + 1) + " has no name");
    Check(column.emplace(name, static_cast<int>(c)).second,
          head + ": column '" + name + "' is named twice");
    if (!kKnownColumns.count(name)) m.free_columns.push_back(name);
  }
  for (const char* name : {"trial", "subject"}) {
    Check(column.count(name) > 0, head + ": no '" + name + "' column (the header has " +
                                      std::to_string(header.cells.size()) + " columns)");
  }
  Check(column.count("video") || column.count("markers"),
        head + ": no 'video' or 'markers' column: each trial needs its video or its points");

  std::set<std::string> seen_ids;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const CsvLine& line = lines[i];
    const std::string where = path.string() + ":" + std::to_string(line.number);
    StudyTrial t;
    t.line = line.number;
    std::vector<StudyRowError> row_errors;
    auto fail = [&](const std::string& name, const std::string& what) {
      StudyRowError e;
      e.line = line.number;
      // A check may name a column the header lacks (camera without plane): the row is wrong,
      // not the reader (fuzz regression study_csv/plane_without_camera_column.csv).
      const auto at = name.empty() ? column.end() : column.find(name);
      e.column = at == column.end() ? 0 : at->second + 1;
      e.column_name = name;
      e.message = where + ": " +
                  (name.empty()   ? std::string()
                   : e.column > 0 ? "column " + std::to_string(e.column) + " (" + name + "): "
                                  : "no '" + name + "' column: ") +
                  what;
      row_errors.push_back(e);
    };
    auto cell = [&](const std::string& name) -> std::string {
      const auto it = column.find(name);
      if (it == column.end() || it->second >= static_cast<int>(line.cells.size())) return "";
      return Trim(line.cells[it->second]);
    };
    if (line.cells.size() != header.cells.size()) {
      fail("", "expected " + std::to_string(header.cells.size()) + " cells as in the header, got " +
                   std::to_string(line.cells.size()));
    }
    t.id = cell("trial");
    if (!ValidTrialId(t.id)) {
      fail("trial", "trial id '" + t.id +
                        "': expected a non-empty name of letters, digits, '_', '-' or '.' (it "
                        "names the trial's output folder)");
    } else if (!seen_ids.insert(t.id).second) {
      fail("trial", "trial id '" + t.id + "' is used by an earlier row");
    }
    auto file = [&](const std::string& name, bool required) -> fs::path {
      const std::string text = cell(name);
      if (text.empty()) {
        if (required) fail(name, "empty; expected a file path (relative to the manifest)");
        return {};
      }
      const fs::path p = fs::path(text).is_absolute() ? fs::path(text) : base / text;
      if (!fs::is_regular_file(p)) {
        fail(name,
             "file '" + text + "' not found (looked for " + p.lexically_normal().string() + ")");
      }
      return p.lexically_normal();
    };
    t.subject = file("subject", true);
    t.video = file("video", false);
    t.markers = file("markers", false);
    if (!cell("video").empty() && !cell("markers").empty()) {
      fail("markers", "both a video and markers are given; a trial has one or the other");
    } else if (cell("video").empty() && cell("markers").empty()) {
      fail(column.count("video") ? "video" : "markers",
           "empty; each trial needs a video (with camera and plane) or a markers file");
    }
    // Where the camera and the plane come from: given files, or board views calibrated by the
    // workflow (io/study_calibration.h).
    const std::string camera_cell = cell("camera"), plane_cell = cell("plane");
    const std::string images_cell = cell("calibration_images"), plane_image_cell = cell("plane_image");
    t.camera = file("camera", false);
    t.plane = file("plane", false);
    const fs::path plane_image = file("plane_image", false);
    // The column to blame for a missing camera / plane: the first the header has.
    auto present = [&](const std::string& a, const std::string& b) -> std::string {
      if (column.count(a)) return a;
      if (column.count(b)) return b;
      return column.count("video") ? "video" : "markers";
    };
    if (!camera_cell.empty() && !images_cell.empty()) {
      fail("calibration_images",
           "both camera and calibration_images are given; a row gives its camera.yaml or the "
           "board views to calibrate it from, not both");
    }
    if (!plane_cell.empty() && !plane_image_cell.empty()) {
      fail("plane_image",
           "both plane and plane_image are given; a row gives its plane.yaml or the board "
           "image to calibrate it from, not both");
    }
    if (!images_cell.empty() && !plane_cell.empty()) {
      fail("plane",
           "a plane.yaml belongs to the camera.yaml it was calibrated with; with "
           "calibration_images give plane_image (the board lying on the walking plane)");
    }
    const bool has_camera = !camera_cell.empty() || !images_cell.empty();
    const bool has_plane = !plane_cell.empty() || !plane_image_cell.empty();
    // A video needs both calibrations, each as its file or as the board images to make it from.
    auto require = [&](const std::string& file_column, const std::string& images_column,
                       const std::string& file_name, const std::string& images) {
      fail(present(file_column, images_column),
           column.count(file_column) || column.count(images_column)
               ? "empty; a video needs " + file_name + " (" + file_column + ") or " + images + " (" +
                     images_column + ")"
               : "a video needs camera.yaml and plane.yaml, but the manifest has no '" +
                     file_column + "' or '" + images_column + "' column");
    };
    if (!cell("video").empty()) {
      if (!has_camera) require("camera", "calibration_images", "camera.yaml", "board views");
      if (!has_plane) {
        require("plane", "plane_image", "plane.yaml",
                "an image of the board on the walking plane");
      }
    } else if (has_camera != has_plane) {
      fail(has_camera ? present("plane", "plane_image") : present("camera", "calibration_images"),
           "camera and plane go together (the plane is calibrated with the camera)");
    }
    std::vector<fs::path> images;
    if (!images_cell.empty()) {
      std::string error;
      if (auto listed = ListCalibrationImages(base, images_cell, &error)) {
        images = *listed;
      } else {
        fail("calibration_images", error);
      }
    }
    std::string board;
    if (!images_cell.empty() || !plane_image_cell.empty()) {
      const std::string board_cell = cell("board");
      if (board_cell.empty()) {
        fail(present("board", images_cell.empty() ? "plane_image" : "calibration_images"),
             std::string(column.count("board") ? "empty" : "no 'board' column") +
                 "; board views need the board: an inline spec such as checkerboard:9x6:20 "
                 "(inner corners, square mm) or a board file (calib/boards/*.yaml)");
      } else {
        try {
          board = ResolveStudyBoard(base, board_cell);
        } catch (const Error& e) {
          fail("board", e.what());
        }
      }
    }
    t.mapping = file("mapping", false);
    if (const std::string fps = cell("fps"); !fps.empty()) {
      char* end = nullptr;
      const double v = std::strtod(fps.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v) || v <= 0) {
        fail("fps", "'" + fps + "': expected a frame rate > 0 (frames/s)");
      } else {
        t.fps = v;
      }
    }
    if (const std::string tm = cell("treadmill"); !tm.empty()) {
      char* end = nullptr;
      const double v = std::strtod(tm.c_str(), &end);
      if (tm == "none" || tm == "auto" || (*end == '\0' && std::isfinite(v) && v >= 0)) {
        t.treadmill = tm;
      } else {
        fail("treadmill", "'" + tm + "': expected none, auto, or a belt speed in mm/s");
      }
    }
    for (const std::string& name : m.free_columns) t.free.emplace_back(name, cell(name));
    if (row_errors.empty()) {
      if (!images.empty()) {
        t.camera_job = StudyCameraJobId(board, images);
        auto job = std::find_if(m.camera_jobs.begin(), m.camera_jobs.end(),
                                [&](const StudyCameraJob& j) { return j.id == t.camera_job; });
        if (job == m.camera_jobs.end()) {
          m.camera_jobs.push_back({t.camera_job, board, images, {}});
          job = m.camera_jobs.end() - 1;
        }
        job->lines.push_back(t.line);
      }
      if (!plane_image.empty()) {
        // Keyed by what it is calibrated against: the camera job, or the given camera.yaml.
        t.plane_job = StudyPlaneJobId(board, plane_image,
                                      t.camera_job.empty() ? t.camera.string() : t.camera_job);
        auto job = std::find_if(m.plane_jobs.begin(), m.plane_jobs.end(),
                                [&](const StudyPlaneJob& j) { return j.id == t.plane_job; });
        if (job == m.plane_jobs.end()) {
          m.plane_jobs.push_back({t.plane_job, board, plane_image, t.camera_job,
                                  t.camera_job.empty() ? t.camera : fs::path(), {}});
          job = m.plane_jobs.end() - 1;
        }
        job->lines.push_back(t.line);
      }
      m.trials.push_back(t);
    } else {
      for (StudyRowError& e : row_errors) e.trial_id = t.id;
      m.errors.insert(m.errors.end(), row_errors.begin(), row_errors.end());
    }
  }
  return m;
}

}  // namespace gaitkit
