#include "gaitkit/camera/view_selection.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <set>

#include "gaitkit/util/error.h"
#include "gaitkit/util/progress.h"
#include "gaitkit/video/video_decoder.h"

namespace gaitkit {
namespace {

std::string SizeText(cv::Size size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

// Mean corner motion between two views over the corner ids they share; infinite when they
// share fewer than half of the smaller view's corners.
double MeanMotion(const BoardDetection& a, const BoardDetection& b) {
  std::map<int, cv::Point2f> by_id;
  for (std::size_t i = 0; i < a.corner_ids.size(); ++i) by_id[a.corner_ids[i]] = a.corners_px[i];
  double sum = 0;
  int shared = 0;
  for (std::size_t i = 0; i < b.corner_ids.size(); ++i) {
    auto it = by_id.find(b.corner_ids[i]);
    if (it == by_id.end()) continue;
    sum += cv::norm(it->second - b.corners_px[i]);
    ++shared;
  }
  const std::size_t smaller = std::min(a.corner_ids.size(), b.corner_ids.size());
  if (shared == 0 || 2 * static_cast<std::size_t>(shared) < smaller) return INFINITY;
  return sum / shared;
}

// Tilt of the board (deg) from the optical axis and its direction (quadrant), from a pose
// under a guessed pinhole camera: good enough to sort views into tilt bins.
int TiltBin(const BoardDetection& detection, cv::Size image_size) {
  const double f = 0.9 * std::max(image_size.width, image_size.height);
  const cv::Matx33d k(f, 0, image_size.width / 2.0, 0, f, image_size.height / 2.0, 0, 0, 1);
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(detection.corners_in_page, detection.corners_px, k, cv::noArray(), rvec, tvec,
                    false, cv::SOLVEPNP_IPPE)) {
    return -1;
  }
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  const cv::Vec3d normal(r(0, 2), r(1, 2), r(2, 2));
  const double tilt_deg = std::acos(std::min(1.0, std::abs(normal[2]))) * 180 / M_PI;
  const int tilt_bin = std::min(4, static_cast<int>(tilt_deg / 10));
  const int quadrant = (normal[0] * normal[2] > 0 ? 1 : 0) + (normal[1] * normal[2] > 0 ? 2 : 0);
  return tilt_bin == 0 ? 0 : 1 + (tilt_bin - 1) * 4 + quadrant;
}

std::vector<int> CoverageCells(const BoardDetection& detection, cv::Size image_size) {
  std::set<int> cells;
  for (const cv::Point2f& p : detection.corners_px) {
    const int cx = std::clamp(static_cast<int>(p.x * 10 / image_size.width), 0, 9);
    const int cy = std::clamp(static_cast<int>(p.y * 10 / image_size.height), 0, 9);
    cells.insert(cy * 10 + cx);
  }
  return {cells.begin(), cells.end()};
}

}  // namespace

double BoardSharpness(const cv::Mat& gray, const std::vector<cv::Point2f>& corners) {
  cv::Rect box = cv::boundingRect(corners) & cv::Rect(0, 0, gray.cols, gray.rows);
  if (box.area() < 16) return 0;
  cv::Mat laplacian;
  cv::Laplacian(gray(box), laplacian, CV_64F);
  cv::Scalar mean, sd;
  cv::meanStdDev(laplacian, mean, sd);
  return sd[0] * sd[0];
}

void VideoSamplingOptions::Check() const {
  gaitkit::Check(step >= 1, "video sampling: --step must be >= 1");
  gaitkit::Check(max_views >= 3, "video sampling: max_views must be >= 3");
  gaitkit::Check(blur_ratio >= 0 && blur_ratio < 1, "video sampling: blur_ratio must be in [0, 1)");
  gaitkit::Check(duplicate_fraction >= 0, "video sampling: duplicate_fraction must be >= 0");
}

CollectedViews CollectImageViews(const BoardDetector& detector,
                                 const std::vector<std::string>& files) {
  Check(!files.empty(), "no calibration images given");
  CollectedViews out;
  Progress progress("detecting the board", static_cast<int>(files.size()));
  for (const std::string& file : files) {
    progress.Update(out.inspected);
    Check(std::filesystem::exists(file), file + ": file not found");
    cv::Mat image;
    try {
      image = cv::imread(file, cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception&) {
      image.release();
    }
    Check(!image.empty(), file + ": cannot read the image (not an image, corrupt or truncated)");
    if (out.inspected == 0) {
      out.image_size = image.size();
    } else {
      Check(image.size() == out.image_size,
            file + ": image is " + SizeText(image.size()) + " px but " + files.front() + " is " +
                SizeText(out.image_size) + " px; calibrate each resolution separately");
    }
    ++out.inspected;
    std::optional<BoardDetection> detection = detector.Detect(image);
    if (detection) {
      out.views.push_back({file, std::move(*detection)});
    } else {
      out.skipped.push_back(ViewReport::Skipped(file, 0, "board not found"));
    }
  }
  return out;
}

CollectedViews CollectVideoViews(const BoardDetector& detector, const std::string& video,
                                 const VideoSamplingOptions& options) {
  options.Check();
  Check(std::filesystem::exists(video), video + ": file not found");
  std::optional<VideoDecoder> decoder;
  try {
    decoder.emplace(video);
  } catch (const Error&) {
  }
  Check(decoder.has_value(), video + ": cannot open the video (not a video or unsupported codec)");
  CollectedViews out;
  out.from_video = true;
  struct Candidate {
    CalibrationView view;
    double sharpness;
  };
  std::vector<Candidate> candidates;
  cv::Mat frame, gray;
  Progress progress("detecting the board", decoder->frame_count());
  for (int index = 0;; ++index) {
    // Frames between the sampled ones are decoded (the codec needs them) but not converted.
    const bool sampled = index % options.step == 0;
    if (!decoder->Read(sampled ? &frame : nullptr)) break;
    progress.Update(index);
    if (!sampled) continue;
    if (frame.channels() == 1) {
      gray = frame.clone();
    } else {
      cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    }
    if (out.inspected == 0) out.image_size = gray.size();
    ++out.inspected;
    const std::string name = video + "#" + std::to_string(index);
    std::optional<BoardDetection> detection = detector.Detect(gray);
    if (!detection) {
      out.skipped.push_back(ViewReport::Skipped(name, 0, "board not found"));
      continue;
    }
    const double sharpness = BoardSharpness(gray, detection->corners_px);
    candidates.push_back({{name, std::move(*detection)}, sharpness});
  }
  Check(out.inspected > 0, video + ": no frame could be decoded");

  std::vector<double> sharpness;
  for (const Candidate& c : candidates) sharpness.push_back(c.sharpness);
  std::sort(sharpness.begin(), sharpness.end());
  const double median = sharpness.empty() ? 0 : sharpness[sharpness.size() / 2];
  const double diagonal = std::hypot(out.image_size.width, out.image_size.height);
  std::vector<CalibrationView> kept;
  for (Candidate& c : candidates) {
    const int corners = static_cast<int>(c.view.detection.corner_ids.size());
    if (c.sharpness < options.blur_ratio * median) {
      char why[96];
      std::snprintf(why, sizeof(why), "blurred: sharpness %.0f < %.2f x median %.0f", c.sharpness,
                    options.blur_ratio, median);
      out.skipped.push_back(ViewReport::Skipped(c.view.name, corners, why));
      continue;
    }
    const CalibrationView* twin = nullptr;
    for (const CalibrationView& k : kept) {
      if (MeanMotion(k.detection, c.view.detection) < options.duplicate_fraction * diagonal) {
        twin = &k;
        break;
      }
    }
    if (twin) {
      out.skipped.push_back(
          ViewReport::Skipped(c.view.name, corners, "near-duplicate of " + twin->name));
      continue;
    }
    kept.push_back(std::move(c.view));
  }

  if (static_cast<int>(kept.size()) <= options.max_views) {
    out.views = std::move(kept);
    return out;
  }
  // Greedy choice: each pick adds the most new image cells, with a new tilt bin worth as much
  // as five cells, so the set spans both the image and the range of tilts.
  std::vector<std::vector<int>> cells;
  std::vector<int> bins;
  for (const CalibrationView& v : kept) {
    cells.push_back(CoverageCells(v.detection, out.image_size));
    bins.push_back(TiltBin(v.detection, out.image_size));
  }
  std::set<int> covered, bins_seen;
  std::vector<bool> chosen(kept.size(), false);
  for (int pick = 0; pick < options.max_views; ++pick) {
    int best = -1;
    double best_score = -1;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (chosen[i]) continue;
      double score = 0;
      for (int cell : cells[i]) score += covered.count(cell) ? 0 : 1;
      if (!bins_seen.count(bins[i])) score += 5;
      // Ties go to the view with more corners.
      score += 1e-3 * static_cast<double>(kept[i].detection.corner_ids.size());
      if (score > best_score) {
        best_score = score;
        best = static_cast<int>(i);
      }
    }
    chosen[static_cast<std::size_t>(best)] = true;
    covered.insert(cells[static_cast<std::size_t>(best)].begin(),
                   cells[static_cast<std::size_t>(best)].end());
    bins_seen.insert(bins[static_cast<std::size_t>(best)]);
  }
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (chosen[i]) {
      out.views.push_back(std::move(kept[i]));
    } else {
      out.skipped.push_back(
          ViewReport::Skipped(kept[i].name, static_cast<int>(kept[i].detection.corner_ids.size()),
                              "not needed: its image cells and tilt are already covered"));
    }
  }
  return out;
}

IntrinsicCalibration CalibrateCollectedViews(const Board& board, const CollectedViews& collected,
                                             const IntrinsicOptions& options,
                                             const std::string& source) {
  std::map<std::string, int> reasons;
  for (const ViewReport& s : collected.skipped) {
    reasons[s.dropped_because.substr(0, s.dropped_because.find(':'))]++;
  }
  std::string why;
  for (const auto& [reason, count] : reasons) {
    why += (why.empty() ? "" : ", ") + std::to_string(count) + " " + reason;
  }
  if (collected.views.empty()) {
    throw Error(source + ": the board " + board.Spec() + " was not found in any of the " +
                std::to_string(collected.inspected) +
                (collected.from_video ? " sampled frame" : " image") +
                (collected.inspected == 1 ? "" : "s") +
                "; check the board spec (inner corners for a checkerboard) and the lighting");
  }
  IntrinsicCalibration result;
  try {
    result = CalibrateIntrinsics(board, collected.views, collected.image_size, options, source);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + "; of " + std::to_string(collected.inspected) +
                " inspected, skipped: " + (why.empty() ? "none" : why));
  }
  // Too concentrated corners fit the centre and extrapolate badly to the edges.
  Check(result.coverage >= options.min_coverage,
        source + ": poor coverage: the corners of the views used cover only " +
            std::to_string(static_cast<int>(100 * result.coverage)) +
            " % of the image (10x10 grid), at least " +
            std::to_string(static_cast<int>(100 * options.min_coverage)) +
            " % needed; move the board around the whole image");
  for (const ViewReport& s : collected.skipped) result.views.push_back(s);
  return result;
}

}  // namespace gaitkit
