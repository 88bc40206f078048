// The colour-marker detector on the bundled dove samples (H.264, noise, motion blur,
// occlusion), against their truth_markers.csv.

#include "gaitkit/detect/color_blob_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "gaitkit/config/subject.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/source_paths.h"
#include "exposure_alpha.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

struct Score {
  int whole = 0, found = 0, partial = 0, partial_found = 0, false_reports = 0, hidden_reports = 0;
  int marker_frames = 0;
  double sum_sq = 0;
};

Score ScoreSample(const std::string& sample, double px_per_mm) {
  const fs::path dir = fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / sample;
  const Subject dove = LoadSubject(DefaultDoveSubjectPath());
  std::map<std::pair<int, std::string>, MarkerRow> truth;
  for (const MarkerRow& r : ReadMarkersCsv(dir / "truth_markers.csv"))
    truth[{r.frame, r.marker}] = r;
  cv::VideoCapture video((dir / "video.mp4").string());
  EXPECT_TRUE(video.isOpened());
  // 6 mm dots at 2.0-2.5 px/mm are 110-180 px²; motion blur stretches them.
  ColorBlobOptions options;
  options.expected_area_px = 3.14159265 * std::pow(3.0 * px_per_mm, 2);
  options.min_area_px = 25;
  options.max_area_px = 600;
  options.min_circularity = 0.35;  // a dot smeared by motion blur over 2.5 diameters
  Score score;
  cv::Mat frame, hsv;
  for (int f = 0; video.read(frame); ++f) {
    cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
    for (const MarkerSpec& marker : dove.markers) {
      const MarkerRow& t = truth.at({f, marker.name});
      const std::vector<ColorBlob> blobs = DetectColorBlobs(hsv, *marker.color, options);
      const Eigen::Vector2d expected(t.u_px, t.v_px);
      double best = 1e9, best_confidence = 0;
      for (const ColorBlob& b : blobs) {
        if ((b.centre_px - expected).norm() < best)
          best = (b.centre_px - expected).norm(), best_confidence = b.confidence;
      }
      for (const ColorBlob& b : blobs) {
        if ((b.centre_px - expected).norm() > 3.0) ++score.false_reports;
      }
      ++score.marker_frames;
      if (t.visible && t.confidence >= 0.95) {
        ++score.whole;
        if (best < 2.0) ++score.found, score.sum_sq += best * best;
      } else if (t.visible) {
        // Partly hidden (60-95 % shows): its visible part's centroid is not its centre.
        ++score.partial;
        if (best < 4.0) ++score.partial_found;
      } else if (t.confidence < 0.3 && best < 3.0 && best_confidence >= 0.5) {
        ++score.hidden_reports;  // reported confidently where at most 30 % of the marker shows
      }
    }
  }
  return score;
}

// The detector alone, before any tracking: every wholly visible marker (>= 95 % of it seen)
// found with its centre <= 0.3 px RMS from the truth (the tracking issue's target), nearly
// every partly hidden one found, nothing reported with confidence >= 0.5 where at most 30 %
// of a marker shows, and
// blobs away from the marker of their colour on under 1 % of marker-frames (colour bleed of
// blurred neighbours and the image edge; the tracker's prediction gate removes them).
void ExpectTargets(const std::string& sample, double px_per_mm) {
  const Score s = ScoreSample(sample, px_per_mm);
  const double rms = std::sqrt(s.sum_sq / std::max(1, s.found));
  std::printf(
      "%s: %d of %d wholly visible markers found, centre RMS %.3f px; %d of %d partly "
      "hidden found; %d stray blobs in %d marker-frames; %d reports on hidden markers\n",
      sample.c_str(), s.found, s.whole, rms, s.partial_found, s.partial, s.false_reports,
      s.marker_frames, s.hidden_reports);
  EXPECT_GE(s.found, 0.99 * s.whole) << sample;
  EXPECT_LT(rms, 0.3) << sample;
  EXPECT_GE(s.partial_found, 0.8 * s.partial) << sample;
  EXPECT_LT(s.false_reports, 0.01 * s.marker_frames) << sample;
  EXPECT_EQ(s.hidden_reports, 0) << sample;
}

// The cameras' scale at the walking plane: fx ÷ distance (1150 px / 460 mm, 1050 px / 520 mm).
TEST(ColorBlobDetectorTest, DoveSlowSample) { ExpectTargets("dove_slow", 2.50); }
TEST(ColorBlobDetectorTest, DoveModerateSample) { ExpectTargets("dove_moderate", 2.02); }

// Red wraps: a rule at hue 178 ± 6 must take hues 172-180 and 0-4.
TEST(ColorBlobDetectorTest, HueWrapsAtRed) {
  cv::Mat hsv(60, 60, CV_8UC3, cv::Scalar(90, 20, 200));
  cv::circle(hsv, {20, 30}, 6, cv::Scalar(2, 230, 220), -1);
  cv::circle(hsv, {45, 30}, 6, cv::Scalar(176, 230, 220), -1);
  const auto blobs = DetectColorBlobs(hsv, ColorRule{178, 6, 120, 80}, ColorBlobOptions{});
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_NEAR(std::min(blobs[0].centre_px.x(), blobs[1].centre_px.x()), 20, 0.05);
  EXPECT_NEAR(std::max(blobs[0].centre_px.x(), blobs[1].centre_px.x()), 45, 0.05);
  // A line of the same colour fails the circularity gate.
  cv::Mat line(60, 60, CV_8UC3, cv::Scalar(90, 20, 200));
  cv::line(line, {5, 30}, {55, 32}, cv::Scalar(60, 230, 220), 3);
  EXPECT_TRUE(DetectColorBlobs(line, ColorRule{60, 6, 120, 80}, ColorBlobOptions{}).empty());
}

// A disc drawn 4× supersampled and averaged down, so its rim is anti-aliased like a render.
cv::Mat DiscHsv(double radius_px, double cut_from_centre_px, double smear_px) {
  const int k = 4, size = 60;
  cv::Mat big(size * k, size * k, CV_8UC3, cv::Scalar(120, 120, 120));
  const cv::Scalar marker(0, 200, 0);  // BGR green: HSV hue 60
  // A smear is the disc swept along x (motion blur), drawn as overlapping copies.
  const int copies = smear_px > 0 ? 9 : 1;
  cv::Mat sum(big.size(), CV_32FC3, cv::Scalar::all(0));
  for (int c = 0; c < copies; ++c) {
    cv::Mat layer = big.clone();
    const double dx = copies > 1 ? smear_px * (c / (copies - 1.0) - 0.5) : 0;
    cv::circle(layer, cv::Point(static_cast<int>((30 + dx) * k), 30 * k),
               static_cast<int>(radius_px * k), marker, -1, cv::LINE_AA);
    // An occluder in front: everything right of the cut is grey body.
    if (cut_from_centre_px < radius_px) {
      cv::rectangle(layer, cv::Point(static_cast<int>((30 + cut_from_centre_px) * k), 0),
                    cv::Point(size * k, size * k), cv::Scalar(130, 130, 140), -1);
    }
    cv::accumulate(layer, sum);
  }
  cv::Mat bgr, small, hsv;
  sum.convertTo(bgr, CV_8UC3, 1.0 / copies);
  cv::resize(bgr, small, cv::Size(size, size), 0, 0, cv::INTER_AREA);
  cv::cvtColor(small, hsv, cv::COLOR_BGR2HSV);
  return hsv;
}

// The partial-occlusion confidence on hand-made dots of radius 6 px: whole and motion-blurred
// dots keep it (>= 0.9), a dot cut at 0.35 R from its centre (about 72 % of it showing, its
// centroid about 1.5 px off) falls below 0.5, and one cut through its centre to about 0.
TEST(ColorBlobDetectorTest, ConfidenceFallsForPartlyHiddenDots) {
  ColorBlobOptions options;
  options.expected_area_px = std::numbers::pi * 36;
  options.min_area_px = 10;
  options.max_area_px = 1000;
  options.min_circularity = 0.3;
  const ColorRule green{60, 8, 120, 80};
  auto only = [&](const cv::Mat& hsv) {
    const auto blobs = DetectColorBlobs(hsv, green, options);
    EXPECT_EQ(blobs.size(), 1u);
    return blobs.empty() ? ColorBlob{} : blobs[0];
  };
  // Big pixel 120 is small pixel (120 + 0.5) / 4 - 0.5 = 29.625 with centres at integers.
  const double centre_px = 30 - 0.375;
  const ColorBlob whole = only(DiscHsv(6, 99, 0));
  EXPECT_NEAR(whole.centre_px.x(), centre_px, 0.05);
  EXPECT_GE(whole.confidence, 0.9);
  const ColorBlob smeared = only(DiscHsv(6, 99, 12));  // blurred over two diameters
  EXPECT_NEAR(smeared.centre_px.x(), centre_px, 0.05);
  EXPECT_GE(smeared.confidence, 0.9);
  const ColorBlob cut = only(DiscHsv(6, 0.35 * 6, 0));
  EXPECT_GT(centre_px - cut.centre_px.x(), 1.0);  // the centroid moves away from the occluder
  EXPECT_LT(cut.confidence, 0.5);
  const ColorBlob half = only(DiscHsv(6, 0, 0));
  EXPECT_LT(half.confidence, 0.1);
  std::printf("confidence: whole %.2f, smeared %.2f, cut at 0.35 R %.2f (%.2f px off), half %.2f\n",
              whole.confidence, smeared.confidence, cut.confidence, centre_px - cut.centre_px.x(),
              half.confidence);
}

// A dot under ~6 px keeps a confidence over 0.5 even cut (no part of it lies beyond 2.5 px
// of its centre), but a blob both narrower and lighter than a cut dot is no evidence of a dot
// at all (a sliver, a speck, or the copy of a foot's dot that H.264 leaves at its footprint):
// under 0.5. A 4.8 px dot: whole >= 0.9; with 35 % of it showing (minor-axis ratio and colour
// mass both under 0.6 of a dot's) under 0.5, where the offset model alone gave 0.67.
TEST(ColorBlobDetectorTest, SmallSliverIsNotConfident) {
  ColorBlobOptions options;
  options.expected_area_px = std::numbers::pi * 2.4 * 2.4;
  options.min_area_px = 2;
  options.max_area_px = 200;
  options.min_circularity = 0.2;
  options.opening_px = 0;
  const ColorRule green{60, 8, 120, 80};
  const auto whole = DetectColorBlobs(DiscHsv(2.4, 99, 0), green, options);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_GE(whole[0].confidence, 0.9);
  const auto sliver = DetectColorBlobs(DiscHsv(2.4, -0.6, 0), green, options);
  ASSERT_EQ(sliver.size(), 1u);
  EXPECT_LT(sliver[0].minor_ratio, 0.6);
  EXPECT_LT(sliver[0].colour_mass_px, 0.6 * options.expected_area_px);
  EXPECT_LT(sliver[0].confidence, 0.5);
}

// A dot smeared by the exposure, its colour washed out toward one end (as H.264 at CRF 28-30
// left a foot's and an ankle's smears in the seed-12 stress_09 and stress_02 scenes): the
// colour gate passes only the strong end, and the centroid lies behind the dot's centre at
// mid-exposure. Such a blob (gated area under 0.55 of the dot, colour mass under 0.9) is
// reported under 0.5; the same smear with its colour even keeps its centre and its
// confidence. A 10 px dot swept 24 px along x, its centre at mid-exposure at x = 30; washed,
// its gated area is 0.39 of the dot and its colour mass 0.76, and it lies 4.5 px behind.
TEST(ColorBlobDetectorTest, SmearWhoseGatePassedOnlyOneEndIsNotConfident) {
  const cv::Size size(70, 60);
  const double radius_px = 5, mid_x = 30;
  const cv::Mat1d alpha =
      testing::ExposureAlpha(size, {mid_x - 12, 30}, {mid_x + 12, 30}, radius_px);
  const cv::Vec3d floor(120, 120, 120), marker(0, 200, 0);  // BGR; the marker is HSV hue 60
  auto frame = [&](double leading_strength) {
    cv::Mat3b bgr(size);
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        // The colour's strength falls linearly along the smear, to leading_strength at its
        // leading (right) end.
        const double t = std::clamp((x - (mid_x - 13)) / 26.0, 0.0, 1.0);
        const double a = alpha(y, x) * (1 - (1 - leading_strength) * t);
        const cv::Vec3d c = a * marker + (1 - a) * floor;
        bgr(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                              cv::saturate_cast<uchar>(c[2]));
      }
    }
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    return hsv;
  };
  ColorBlobOptions options;
  options.expected_area_px = std::numbers::pi * radius_px * radius_px;
  options.min_area_px = 5;
  options.max_area_px = 1000;
  options.min_circularity = 0.3;
  const ColorRule green{60, 8, 120, 80};
  const auto even = DetectColorBlobs(frame(1.0), green, options);
  ASSERT_EQ(even.size(), 1u);
  const auto washed = DetectColorBlobs(frame(0.45), green, options);
  ASSERT_EQ(washed.size(), 1u);
  std::printf("even: x %.2f area %.2f mass %.2f conf %.2f; washed: x %.2f area %.2f mass %.2f "
              "conf %.2f (of the dot)\n",
              even[0].centre_px.x(), even[0].area_px / options.expected_area_px,
              even[0].colour_mass_px / options.expected_area_px, even[0].confidence,
              washed[0].centre_px.x(), washed[0].area_px / options.expected_area_px,
              washed[0].colour_mass_px / options.expected_area_px, washed[0].confidence);
  EXPECT_NEAR(even[0].centre_px.x(), mid_x, 0.3);
  EXPECT_GE(even[0].confidence, 0.9);
  EXPECT_LT(washed[0].centre_px.x(), mid_x - 2);  // behind: a confident point would be wrong
  EXPECT_LT(washed[0].confidence, 0.5);
}

}  // namespace
}  // namespace gaitkit
