#pragma once

// Calibration inside a study (study.csv's `board`, `calibration_images` and `plane_image`
// columns, io/study_manifest.h): the shared calibration jobs of pipelines/Snakefile.
//
// A camera job calibrates the intrinsics once per distinct set of views: its id hashes the
// board spec and the sorted list of image paths, so every row naming the same views (by the
// same glob, another glob or the folder) shares one job and one camera.yaml, and a row with
// other views gets its own. A plane job calibrates the walking plane from one image of the
// board lying on it, against a camera job's camera.yaml or a given camera.yaml; its id hashes
// the board, the image and that camera. Ids are stable across runs and row orders, so
// Snakemake reruns a job only when its images (or board file) change.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gaitkit {

struct StudyCameraJob {
  std::string id;                            // "c" + 12 hex digits
  std::string board;                         // an inline spec, or a board file (absolute)
  std::vector<std::filesystem::path> images;  // absolute, sorted
  std::vector<int> lines;                     // the manifest rows that use it

  // Relative to the study's output folder.
  std::filesystem::path Folder() const { return "calibration/camera-" + id; }
  std::filesystem::path CameraFile() const { return Folder() / "camera.yaml"; }
  // The images and the board file (when the board is one).
  std::vector<std::filesystem::path> Inputs() const;
};

struct StudyPlaneJob {
  std::string id;                 // "p" + 12 hex digits
  std::string board;              // as in StudyCameraJob
  std::filesystem::path image;    // absolute: the board lying on the walking plane
  std::string camera_job;         // the camera job it builds on, or empty when ...
  std::filesystem::path camera;   // ... the row gave this camera.yaml (absolute)
  std::vector<int> lines;

  std::filesystem::path Folder() const { return "calibration/plane-" + id; }
  std::filesystem::path PlaneFile() const { return Folder() / "plane.yaml"; }
  // The image, the board file and a given camera.yaml (not a camera job's output).
  std::vector<std::filesystem::path> Inputs() const;
};

// The fewest views `gaitkit calibrate intrinsics` accepts by default (its --min-views).
inline constexpr int kStudyMinCalibrationViews = 4;

// The images a `calibration_images` cell names, sorted: a folder (its .jpg, .jpeg, .png, .bmp,
// .tif and .tiff files) or a glob such as calib/day1/*.jpg, relative to `base` unless
// absolute. Returns nullopt with `error` set when it names nothing usable.
std::optional<std::vector<std::filesystem::path>> ListCalibrationImages(
    const std::filesystem::path& base, const std::string& cell, std::string* error);

// The board cell as `gaitkit calibrate --board` takes it: an inline spec in its canonical form,
// or the board file's absolute path (relative to `base`). Throws Error when it is neither.
std::string ResolveStudyBoard(const std::filesystem::path& base, const std::string& cell);

// The job ids: "c" / "p" + the first 12 hex digits of a 64-bit FNV-1a hash of the key.
std::string StudyCameraJobId(const std::string& board,
                             const std::vector<std::filesystem::path>& images);
std::string StudyPlaneJobId(const std::string& board, const std::filesystem::path& image,
                            const std::string& camera_key);

}  // namespace gaitkit
