#pragma once

// study.csv: one row per trial of a study (DESIGN.md §4). Columns, by name in the header:
//
//   trial      the trial id (letters, digits, '_', '-', '.'): its output folder's name
//   subject    the subject file (YAML)
//   video      the gait video, or
//   markers    existing points (markers.csv, DeepLabCut CSV, DLTdv xypts CSV)
//   camera     camera.yaml   } needed with a video, or with pixel points
//   plane      plane.yaml    }
//   mapping    optional: the DeepLabCut / DLTdv mapping file
//   fps        optional: the frame rate of imported points
//   treadmill  optional: none (the default), auto, or a belt speed in mm/s
//
// Every other column is free (bird, condition, date, ...) and is carried into the study
// tables and grouped over. Paths are relative to the manifest's folder. A row that is wrong
// (an empty required cell, a file that does not exist, both a video and markers, a repeated
// trial id) is kept out with an error naming its line and column; the other rows still run.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gaitkit {

struct StudyTrial {
  int line = 0;  // 1-based line in study.csv
  std::string id;
  std::filesystem::path subject, video, markers, camera, plane, mapping;  // absolute
  std::optional<double> fps;
  std::string treadmill = "none";
  std::vector<std::pair<std::string, std::string>> free;  // free column name, cell

  // The `gaitkit run` arguments of this trial (without -o), and every input file.
  std::vector<std::string> RunArguments() const;
  std::vector<std::filesystem::path> Inputs() const;
};

struct StudyRowError {
  int line = 0;
  int column = 0;           // 1-based; 0 when the row as a whole is wrong
  std::string column_name;  // empty with column 0
  std::string trial_id;     // as written in the row (may be empty)
  std::string message;      // "study.csv:5: column 3 (video): ..."
};

struct StudyManifest {
  std::filesystem::path file;
  std::vector<std::string> free_columns;  // in header order
  std::vector<StudyTrial> trials;         // the rows that can run
  std::vector<StudyRowError> errors;      // the rows that cannot
};

// Throws Error (naming the file and line) only when the file as a whole is unusable: missing,
// empty, a header without `trial` or `subject` or without either of `video` / `markers`, or
// a repeated column name. Row problems go to `errors`.
StudyManifest ReadStudyManifest(const std::filesystem::path& path);

}  // namespace gaitkit
