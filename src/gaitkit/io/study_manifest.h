#pragma once

// study.csv: one row per trial of a study (DESIGN.md §4). Columns, by name in the header:
//
//   trial      the trial id (letters, digits, '_', '-', '.'): its output folder's name
//   subject    the subject file (YAML)
//   video      the gait video, or
//   markers    existing points (markers.csv, DeepLabCut CSV, DLTdv xypts CSV)
//   camera     camera.yaml   } needed with a video, or with pixel points
//   plane      plane.yaml    }
//
// or, instead of those files, the board views to calibrate from (io/study_calibration.h;
// pipelines/Snakefile calibrates each distinct set once and shares it between the rows):
//   calibration_images  a folder of intrinsic board views, or a glob (calib/day1/*.jpg):
//                       `gaitkit calibrate intrinsics` -> camera.yaml (at least 4 views)
//   plane_image         one image of the board lying on the walking plane:
//                       `gaitkit calibrate plane` -> plane.yaml (with calibration_images, or
//                       with a given camera.yaml)
//   board               the board of both: an inline spec (checkerboard:9x6:20) or a board
//                       file (calib/boards/*.yaml)
// A row gives camera or calibration_images, plane or plane_image, never both of a pair; a
// plane.yaml cannot go with calibration_images (it belongs to the camera.yaml it was made
// with).
//
//   mapping    optional: the DeepLabCut / DLTdv mapping file
//   fps        optional: the frame rate of imported points
//   treadmill  optional: none (the default), auto, or a belt speed in mm/s
//
// Every other column is free (bird, condition, date, ...) and is carried into the study
// tables and grouped over. Paths are relative to the manifest's folder. A row that is wrong
// (an empty required cell, a file that does not exist, both a video and markers, a repeated
// trial id, a glob that matches nothing, both a camera.yaml and board views) is kept out
// with an error naming its line and column; the other rows still run.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitkit/io/study_calibration.h"

namespace gaitkit {

struct StudyTrial {
  int line = 0;  // 1-based line in study.csv
  std::string id;
  std::filesystem::path subject, video, markers, camera, plane, mapping;  // absolute
  std::optional<double> fps;
  std::string treadmill = "none";
  std::vector<std::pair<std::string, std::string>> free;  // free column name, cell
  // With board views instead of camera / plane files: the ids of its shared calibration jobs
  // (StudyManifest::camera_jobs / plane_jobs); camera / plane are then empty.
  std::string camera_job, plane_job;

  // The `gaitkit run` arguments of this trial (without -o), and every input file. A
  // calibration job's camera.yaml / plane.yaml is named relative to the study's output folder
  // (StudyCameraJob::CameraFile); those and the board views are not among Inputs().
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
  // The calibration jobs of the rows that can run, each once, in the order rows first use them.
  std::vector<StudyCameraJob> camera_jobs;
  std::vector<StudyPlaneJob> plane_jobs;
};

// Throws Error (naming the file and line) only when the file as a whole is unusable: missing,
// empty, a header without `trial` or `subject` or without either of `video` / `markers`, or
// a repeated column name. Row problems go to `errors`.
StudyManifest ReadStudyManifest(const std::filesystem::path& path);

}  // namespace gaitkit
