#include "gaitkit/io/study_calibration.h"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <set>

#include "gaitkit/camera/board.h"
#include "gaitkit/util/error.h"

namespace gaitkit {
namespace fs = std::filesystem;
namespace {

const std::set<std::string> kImageExtensions = {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff"};

bool IsImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return kImageExtensions.count(ext) > 0 && fs::is_regular_file(p);
}

bool IsInlineBoard(const std::string& cell) {
  const auto colon = cell.find(':');
  if (colon == std::string::npos) return false;
  const std::string type = cell.substr(0, colon);
  return type == "checkerboard" || type == "charuco" || type == "aprilgrid";
}

// A folder name taken literally inside a glob pattern: glob(3) reads \ * ? [ as special.
std::string EscapeGlob(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\\' || c == '*' || c == '?' || c == '[') out += '\\';
    out += c;
  }
  return out;
}

// 64-bit FNV-1a: a stable hash (std::hash may differ between builds), enough to keep the few
// calibration sets of a study apart.
std::string HashId(char prefix, const std::string& key) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : key) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char text[20];
  std::snprintf(text, sizeof text, "%c%012llx", prefix,
                static_cast<unsigned long long>(h >> 16));
  return text;
}

void AppendFile(std::vector<fs::path>* files, const std::string& board) {
  if (!IsInlineBoard(board)) files->push_back(board);
}

}  // namespace

std::vector<fs::path> StudyCameraJob::Inputs() const {
  std::vector<fs::path> inputs = images;
  AppendFile(&inputs, board);
  return inputs;
}

std::vector<fs::path> StudyPlaneJob::Inputs() const {
  std::vector<fs::path> inputs = {image};
  AppendFile(&inputs, board);
  if (camera_job.empty()) inputs.push_back(camera);
  return inputs;
}

std::optional<std::vector<fs::path>> ListCalibrationImages(const fs::path& base,
                                                           const std::string& cell,
                                                           std::string* error) {
  const fs::path given = fs::path(cell).is_absolute() ? fs::path(cell) : base / cell;
  std::vector<fs::path> images;
  std::error_code ec;
  if (fs::is_directory(given, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(given, ec)) {
      if (IsImageFile(e.path())) images.push_back(e.path().lexically_normal());
    }
    if (images.empty()) {
      *error = "folder '" + cell + "' (" + given.lexically_normal().string() +
               ") holds no images (.jpg, .jpeg, .png, .bmp, .tif, .tiff)";
      return std::nullopt;
    }
  } else if (cell.find_first_of("*?[") != std::string::npos) {
    const std::string pattern =
        fs::path(cell).is_absolute() ? cell : EscapeGlob(base.string()) + "/" + cell;
    glob_t found{};
    const int code = glob(pattern.c_str(), 0, nullptr, &found);
    for (std::size_t i = 0; code == 0 && i < found.gl_pathc; ++i) {
      const fs::path p = fs::path(found.gl_pathv[i]).lexically_normal();
      if (fs::is_regular_file(p)) images.push_back(p);
    }
    globfree(&found);
    if (images.empty()) {
      *error = "the glob '" + cell + "' matches no files (looked for " +
               (base / cell).lexically_normal().string() + ")";
      return std::nullopt;
    }
  } else {
    *error = "'" + cell + "' is neither a folder nor a glob (looked for " +
             given.lexically_normal().string() +
             "); expected the folder of the board views or a glob such as calib/*.jpg";
    return std::nullopt;
  }
  std::sort(images.begin(), images.end());
  images.erase(std::unique(images.begin(), images.end()), images.end());
  if (static_cast<int>(images.size()) < kStudyMinCalibrationViews) {
    *error = "'" + cell + "' names " + std::to_string(images.size()) +
             " image(s); the intrinsic calibration needs at least " +
             std::to_string(kStudyMinCalibrationViews) + " views of the board";
    return std::nullopt;
  }
  return images;
}

std::string ResolveStudyBoard(const fs::path& base, const std::string& cell) {
  if (IsInlineBoard(cell)) {
    ParseBoard(cell);  // throws naming what is wrong
    return cell;
  }
  const fs::path file = (fs::path(cell).is_absolute() ? fs::path(cell) : base / cell);
  Check(fs::is_regular_file(file),
        "board '" + cell + "': neither an inline spec (e.g. checkerboard:9x6:20) nor a board "
        "file (looked for " + file.lexically_normal().string() + ")");
  ParseBoard(file.lexically_normal().string());
  return file.lexically_normal().string();
}

std::string StudyCameraJobId(const std::string& board, const std::vector<fs::path>& images) {
  std::string key = "camera\n" + board + "\n";
  for (const fs::path& p : images) key += p.string() + "\n";
  return HashId('c', key);
}

std::string StudyPlaneJobId(const std::string& board, const fs::path& image,
                            const std::string& camera_key) {
  return HashId('p', "plane\n" + board + "\n" + image.string() + "\n" + camera_key + "\n");
}

}  // namespace gaitkit
