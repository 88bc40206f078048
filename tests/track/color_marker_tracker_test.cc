// The colour tracker's confidence rules (color_marker_tracker.h) on drawn frames: exact colours
// on a grey floor, no codec, so each rule is seen alone. Dots are 10 px across (5 mm at
// 2000 px/m), at 60 fps.

#include "gaitkit/track/color_marker_tracker.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "exposure_alpha.h"
#include "gaitkit/detect/color_blob_detector.h"

namespace gaitkit {
namespace {

constexpr double kPxPerM = 2000;

MarkerSpec Dot(const std::string& name, const std::string& leg, double hue, double hue_tol = 8) {
  MarkerSpec m;
  m.name = name, m.leg = leg, m.joint = name;
  m.size_m = 0.005;
  m.color = ColorRule{hue, hue_tol, 120, 120};
  return m;
}

ColorMarkerTracker Tracker(const std::vector<MarkerSpec>& markers) {
  ColorTrackerOptions options;
  options.px_per_m = kPxPerM;
  options.fps = 60;
  const std::vector<std::vector<double>> no_links(markers.size(),
                                                  std::vector<double>(markers.size(), 0.0));
  return ColorMarkerTracker(markers, no_links, options);
}

// A red hip and a magenta foot whose gates (hue, tolerance) were learned near each other,
// from the subject file's 0 and 165.
ColorMarkerTracker HipAndFoot(double hip_hue, double hip_tol, double foot_hue, double foot_tol,
                              double fps = 60) {
  ColorTrackerOptions options;
  options.px_per_m = kPxPerM;
  options.fps = fps;
  return ColorMarkerTracker({Dot("hip", "left", hip_hue, hip_tol),
                             Dot("foot", "right", foot_hue, foot_tol)},
                            std::vector<std::vector<double>>(2, std::vector<double>(2, 0.0)),
                            options, {0.0, 165.0});
}

// A 320x240 grey frame with a 10 px dot of OpenCV hue `hue` (saturation and value 220) at
// each of `centres`.
cv::Mat Frame(const std::vector<std::pair<cv::Point2d, double>>& dots) {
  cv::Mat hsv(240, 320, CV_8UC3, cv::Scalar(0, 0, 110));
  for (const auto& [centre, hue] : dots) {
    // Drawn at 16x sub-pixel precision, so the centre is where it is asked to be.
    cv::circle(hsv, cv::Point(static_cast<int>(centre.x * 16), static_cast<int>(centre.y * 16)),
               5 * 16, cv::Scalar(hue, 220, 220), cv::FILLED, cv::LINE_8, 4);
  }
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr;
}

// A first detection is held below 0.5; the next frame, finding the dot where its motion
// allows and confidently, hands back the first one's own confidence (previous_confidence),
// once. A dot seen in one frame only gets nothing back.
TEST(ColorMarkerTrackerTest, FirstDetectionIsConfirmedInHindsight) {
  ColorMarkerTracker tracker = Tracker({Dot("knee", "left", 60), Dot("foot", "left", 120)});
  std::vector<TrackedMarker> out = tracker.Track(Frame({{{100, 100}, 60}, {{200, 150}, 120}}));
  for (const TrackedMarker& m : out) {
    ASSERT_TRUE(m.visible);
    EXPECT_LT(m.confidence, 0.5);
    EXPECT_LT(m.previous_confidence, 0);
  }
  // The foot is gone in the second frame; the knee moved 3 px.
  out = tracker.Track(Frame({{{103, 100}, 60}}));
  ASSERT_TRUE(out[0].visible);
  EXPECT_GE(out[0].confidence, 0.9);
  EXPECT_GE(out[0].previous_confidence, 0.9);
  EXPECT_FALSE(out[1].visible);
  EXPECT_LT(out[1].previous_confidence, 0);
  out = tracker.Track(Frame({{{106, 100}, 60}}));
  EXPECT_GE(out[0].confidence, 0.9);
  EXPECT_LT(out[0].previous_confidence, 0);  // only the streak's second frame confirms
}

// A dot cut by the image's border is reported, but never confidently: its centroid lies inward
// of its centre by up to a radius, whatever its shape says.
TEST(ColorMarkerTrackerTest, DotAtTheImageBorderIsNotConfident) {
  ColorMarkerTracker tracker = Tracker({Dot("foot", "left", 120)});
  for (int f = 0; f < 4; ++f) {
    const std::vector<TrackedMarker> out = tracker.Track(Frame({{{2.0 + f, 120}, 120}}));
    ASSERT_TRUE(out[0].visible) << "frame " << f;
    EXPECT_LT(out[0].confidence, 0.5) << "frame " << f;
    EXPECT_LT(out[0].previous_confidence, 0.5) << "frame " << f;
  }
  // The same dot whole, 20 px in: confident from its second frame.
  ColorMarkerTracker inside = Tracker({Dot("foot", "left", 120)});
  inside.Track(Frame({{{20, 120}, 120}}));
  EXPECT_GE(inside.Track(Frame({{{21, 120}, 120}}))[0].confidence, 0.9);
}

// A blob whose hue lies more than 3/8 of the way from its marker's colour to another marker's
// may be that other marker's rim or a blend: never confident. Hues 60 and 75 (15 apart,
// gates ± 8): a dot of hue 66 (6 from its own, 9 from the other) is capped, one of hue 62 is
// not.
TEST(ColorMarkerTrackerTest, BlobBetweenTwoColoursIsNotConfident) {
  for (const auto& [hue, confident] : {std::pair{66.0, false}, std::pair{62.0, true}}) {
    ColorMarkerTracker tracker = Tracker({Dot("ankle", "left", 60), Dot("knee", "right", 75)});
    tracker.Track(Frame({{{100, 100}, hue}}));
    const std::vector<TrackedMarker> out = tracker.Track(Frame({{{102, 100}, hue}}));
    ASSERT_TRUE(out[0].visible) << "hue " << hue;
    EXPECT_EQ(out[0].confidence >= 0.5, confident) << "hue " << hue << ": " << out[0].confidence;
  }
}

// Gates learned from a video can drift together (seed-3 scene 8: a red hip at 175, a magenta
// foot at 170, nominally 0 and 165). A blob inside the gate of a marker placed nowhere this
// frame may be that marker's: not confident. With both markers in view, each accounts for
// itself and both stay confident.
TEST(ColorMarkerTrackerTest, BlobAnUnplacedMarkerCouldClaimIsNotConfident) {
  const auto make = [] { return HipAndFoot(175, 7, 170, 6); };
  // Hue 169: clearly the foot's by distance (1 against 6, so not between the two colours),
  // but inside the hip's gate (175 ± 7), and the hip is placed nowhere.
  ColorMarkerTracker alone = make();
  alone.Track(Frame({{{100, 100}, 169}}));
  std::vector<TrackedMarker> out = alone.Track(Frame({{{102, 100}, 169}}));
  EXPECT_FALSE(out[0].visible);
  ASSERT_TRUE(out[1].visible);
  EXPECT_LT(out[1].confidence, 0.5);
  ColorMarkerTracker both = make();
  both.Track(Frame({{{100, 60}, 176}, {{200, 180}, 169}}));
  out = both.Track(Frame({{{102, 60}, 176}, {{202, 180}, 169}}));
  for (const TrackedMarker& m : out) {
    ASSERT_TRUE(m.visible);
    EXPECT_GE(m.confidence, 0.9);
  }
}

// A dot's colour fringe (H.264 rings a saturated dot in the opposite hue, a chroma sample past
// its rim) is not taken for a marker just found (seed-3 scene 8: a hidden far hip placed on the
// ring under a blue foot, 185 px from the hip). An orange patch 11 px below a blue dot's centre
// (beyond the 10 px diameter, within it and 2 px) is left unplaced in every frame; the same
// patch 40 px away, beside nothing, is the hip's.
TEST(ColorMarkerTrackerTest, FringeBesideADotIsNotTakenForAnotherMarker) {
  const auto frame = [](const cv::Point2d& foot, double patch_dy) {
    cv::Mat bgr = Frame({{foot, 120}});
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    const cv::Point centre(static_cast<int>(foot.x * 16), static_cast<int>((foot.y + patch_dy) * 16));
    cv::ellipse(hsv, centre, cv::Size(4 * 16, 2 * 16), 0, 0, 360, cv::Scalar(15, 200, 220),
                cv::FILLED, cv::LINE_8, 4);
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    return bgr;
  };
  ColorMarkerTracker tracker = Tracker({Dot("foot", "left", 120), Dot("hip", "right", 15)});
  for (int f = 0; f < 3; ++f) {
    const std::vector<TrackedMarker> out = tracker.Track(frame({100.0 + 2 * f, 100}, 11));
    ASSERT_TRUE(out[0].visible) << "frame " << f;
    EXPECT_NEAR(out[0].pixel.x(), 100.0 + 2 * f, 0.5) << "frame " << f;
    EXPECT_FALSE(out[1].visible) << "frame " << f << ": the hip on the fringe at "
                                 << out[1].pixel.transpose();
  }
  ColorMarkerTracker apart = Tracker({Dot("foot", "left", 120), Dot("hip", "right", 15)});
  const std::vector<TrackedMarker> out = apart.Track(frame({100, 100}, 40));
  ASSERT_TRUE(out[1].visible);
  EXPECT_NEAR(out[1].pixel.y(), 140, 1.0);
}

// A blob nearer another marker's colour than its own is that marker's only when that marker
// is not placed elsewhere: small dots after H.264 blend with what lies around them (seed-3
// scene 8: a magenta foot on a brown floor at hue 174, its gate 170, the red hip's 175). With
// the hip's dot 150 px away, the foot's dot of hue 174 is the foot's.
TEST(ColorMarkerTrackerTest, BlobNearerAnotherColourIsKeptWhenThatMarkerIsElsewhere) {
  ColorMarkerTracker tracker = HipAndFoot(175, 7, 170, 6);
  for (int f = 0; f < 3; ++f) {
    const std::vector<TrackedMarker> out =
        tracker.Track(Frame({{{100.0 + 2 * f, 60}, 176}, {{200.0 + 2 * f, 180}, 174}}));
    ASSERT_TRUE(out[0].visible) << "frame " << f;
    ASSERT_TRUE(out[1].visible) << "frame " << f;
    EXPECT_NEAR((out[1].pixel - Eigen::Vector2d(200.0 + 2 * f, 180)).norm(), 0, 0.5);
  }
}

// Learned gates of near colours can drift within a few hue units (seed-33 stress_05, CRF 29,
// 4 px dots: a red hip learned at 176, a magenta foot at 168.5). With the foot hidden, the
// hip's own dot at hue 171 (nearer the foot's 168.5 than its own 176) is still the hip's where
// the hip's motion puts it: followed for frames, at its prediction. It was refused, and the
// hip, lost, took the foot's ghost 100 px away for six frames.
TEST(ColorMarkerTrackerTest, DotOnItsOwnTrackIsKeptWhenItsHueDriftsTowardAHiddenMarkers) {
  ColorMarkerTracker tracker = HipAndFoot(176, 6, 168.5, 6);
  for (int f = 0; f < 8; ++f) {
    const cv::Point2d at(100.0 + 2 * f, 60);
    const std::vector<TrackedMarker> out =
        f < 4 ? tracker.Track(Frame({{at, 176}, {{200.0 + 2 * f, 180}, 168}}))
              : tracker.Track(Frame({{at, 171}}));  // the foot hidden, the hip's hue drifted
    ASSERT_TRUE(out[0].visible) << "frame " << f;
    EXPECT_NEAR((out[0].pixel - Eigen::Vector2d(at.x, at.y)).norm(), 0, 0.5) << "frame " << f;
    if (f >= 4) {
      EXPECT_FALSE(out[1].visible) << "frame " << f;
    }
  }
}

// A marker seen a few frames ago can have moved at most a maximal step per frame since: a dot
// beyond that reach is not its, however near its colour. At 240 fps (33 px a frame at most)
// the foot, last seen two frames ago 200 px away, cannot be the hip's dot of drifted hue
// found again after the hip's own two-frame gap (no tight prediction then).
TEST(ColorMarkerTrackerTest, MarkerSeenLatelyFarAwayDoesNotClaimADot) {
  ColorMarkerTracker tracker = HipAndFoot(176, 6, 168.5, 6, 240);
  const cv::Point2d hip_at(100, 60), foot_at(250, 200);
  for (int f = 0; f < 4; ++f) tracker.Track(Frame({{hip_at, 176}, {foot_at, 168}}));
  tracker.Track(Frame({{foot_at, 168}}));  // the hip hidden
  tracker.Track(Frame({}));               // both hidden
  const std::vector<TrackedMarker> out = tracker.Track(Frame({{hip_at, 171}}));
  ASSERT_TRUE(out[0].visible);
  EXPECT_NEAR((out[0].pixel - Eigen::Vector2d(hip_at.x, hip_at.y)).norm(), 0, 0.5);
  EXPECT_FALSE(out[1].visible);
}

// A marker whose dot is consistently smaller than the scale says (the far leg, or a dot seen
// obliquely) is not taken for a cut one once its own clean blobs show its size: a 7.4 px dot
// where the scale expects 10 px (0.55 of the area) starts with confidence 0 and, once ten of
// its point-symmetric blobs are in, is confident; the same dot half hidden afterwards is not.
TEST(ColorMarkerTrackerTest, DotSmallerThanTheScaleIsLearnedNotTakenForCut) {
  const auto dot = [](const cv::Point2d& centre, bool half_hidden) {
    cv::Mat hsv(240, 320, CV_8UC3, cv::Scalar(0, 0, 110));
    cv::circle(hsv, cv::Point(static_cast<int>(centre.x * 16), static_cast<int>(centre.y * 16)),
               static_cast<int>(3.7 * 16), cv::Scalar(120, 220, 220), cv::FILLED, cv::LINE_8, 4);
    if (half_hidden)
      cv::rectangle(hsv, cv::Rect(static_cast<int>(centre.x), 0, 320, 240),
                    cv::Scalar(0, 0, 110), cv::FILLED);
    cv::Mat bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    return bgr;
  };
  ColorMarkerTracker tracker = Tracker({Dot("foot", "left", 120)});
  std::vector<TrackedMarker> out;
  for (int f = 0; f < 20; ++f) {
    out = tracker.Track(dot({100.0 + 2 * f, 120}, false));
    ASSERT_TRUE(out[0].visible) << "frame " << f;
    EXPECT_NEAR(out[0].pixel.x(), 100.0 + 2 * f, 0.3) << "frame " << f;
    if (f == 2) {
      EXPECT_LT(out[0].confidence, 0.5) << "the scale's disc is 10 px";
      EXPECT_EQ(tracker.ExpectedAreaShare(0), 1.0);
    }
  }
  EXPECT_GE(out[0].confidence, 0.9) << "after 20 frames of a whole 7.4 px dot";
  // (7.4 / 10)² = 0.55 of the disc; the colour mass counts the anti-aliased rim in part.
  EXPECT_NEAR(tracker.ExpectedAreaShare(0), 0.55, 0.08);
  out = tracker.Track(dot({140, 120}, true));
  ASSERT_TRUE(out[0].visible);
  EXPECT_LT(out[0].confidence, 0.5) << "half of it hidden, centroid at " << out[0].pixel.x();
}

// A 320x240 grey frame with one dot of hue 120 smeared along x over `smear_px` (a 10 px
// wide stroke with round ends, as a dot swept by the exposure), centred at `centre`.
cv::Mat Smear(const cv::Point2d& centre, double smear_px) {
  cv::Mat hsv(240, 320, CV_8UC3, cv::Scalar(0, 0, 110));
  const auto at = [](double x, double y) {
    return cv::Point(static_cast<int>(x * 16), static_cast<int>(y * 16));
  };
  cv::line(hsv, at(centre.x - smear_px / 2, centre.y), at(centre.x + smear_px / 2, centre.y),
           cv::Scalar(120, 220, 220), 10, cv::LINE_8, 4);
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr;
}

// A smear is at most as long as the marker's path over a frame (plus the dot): a foot moving
// 20 px a frame smeared over 15 px stays confident; one moving 3 px a frame whose blob is
// suddenly 30 px longer than the dot (a trail of its colour joined it) is not, though its
// centroid agrees with its motion; the plain dot after it is confident again.
TEST(ColorMarkerTrackerTest, BlobLongerThanItsStepIsNotConfident) {
  ColorMarkerTracker fast = Tracker({Dot("foot", "left", 120)});
  for (int f = 0; f < 4; ++f) {
    const std::vector<TrackedMarker> out = fast.Track(Smear({60.0 + 20 * f, 120}, 15));
    ASSERT_TRUE(out[0].visible) << "frame " << f;
    if (f > 0) {
      EXPECT_GE(out[0].confidence, 0.9) << "frame " << f;
    }
  }
  ColorMarkerTracker slow = Tracker({Dot("foot", "left", 120)});
  for (int f = 0; f < 3; ++f) slow.Track(Smear({100.0 + 3 * f, 120}, 0));
  std::vector<TrackedMarker> out = slow.Track(Smear({109, 120}, 30));
  ASSERT_TRUE(out[0].visible);
  EXPECT_NEAR(out[0].pixel.x(), 109, 0.5);
  EXPECT_LT(out[0].confidence, 0.5);
  out = slow.Track(Smear({112, 120}, 0));
  EXPECT_GE(out[0].confidence, 0.9);
}

// A frame of an exposure: the grey floor with the 10 px dot of hue 120 swept from `from` to
// `to` while the shutter is open (the mean over 64 positions), so each pixel is α·dot +
// (1 − α)·floor; from == to is a sharp dot.
cv::Mat Exposure(const cv::Point2d& from, const cv::Point2d& to) {
  const cv::Vec3d floor(110, 110, 110), dot(220, 30.2, 30.2);  // BGR of HSV (120, 220, 220)
  const cv::Mat1d alpha = testing::ExposureAlpha(cv::Size(320, 240), from, to, 5);
  cv::Mat3b bgr(alpha.size());
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3d c = (1 - alpha(y, x)) * floor + alpha(y, x) * dot;
      bgr(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                            cv::saturate_cast<uchar>(c[2]));
    }
  return bgr;
}

// A foot at rest for 6 frames, then swept 36 px a frame with the shutter open all frame (36 px
// smears of a 10 px dot: α at most 0.28, saturation under the gate's 120, so its colour gate
// finds nothing there), then at rest again. The smears are found by matting, each within
// 0.5 px of its mid-exposure centre and confident, and the dot at rest after them is found as
// before. The same swing with the leading half of one smear hidden (the floor drawn over it,
// as where the leg passes in front) gives no confident point in that frame.
TEST(ColorMarkerTrackerTest, SmearedDotIsFollowedAlongItsPath) {
  const auto swing = [](ColorMarkerTracker* tracker, bool cut) -> std::vector<TrackedMarker> {
    std::vector<TrackedMarker> out;
    for (int f = 0; f < 6; ++f) {
      out = tracker->Track(Exposure({60, 120}, {60, 120}));
      EXPECT_TRUE(out[0].visible) << "frame " << f;
    }
    EXPECT_GE(out[0].confidence, 0.9);
    for (int f = 1; f <= 3; ++f) {
      const double centre = 60 + 36 * f;
      const bool half = cut && f == 2;
      cv::Mat frame = Exposure({centre - 18, 120}, {centre + 18, 120});
      if (half) frame(cv::Rect(static_cast<int>(centre), 0, 80, 240)).setTo(cv::Scalar::all(110));
      if (f == 1) {
        cv::Mat hsv;
        cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
        ColorBlobOptions gate;
        gate.min_area_px = 4, gate.max_area_px = 2000;
        EXPECT_TRUE(DetectColorBlobs(hsv, ColorRule{120, 6, 120, 120}, gate, {}).empty())
            << "the colour gate alone must miss the smear, or this test shows nothing";
      }
      out = tracker->Track(frame);
      if (half) {
        EXPECT_FALSE(out[0].visible && out[0].confidence >= 0.5)
            << "a smear missing half its colour, at " << out[0].pixel.x();
        continue;
      }
      if (cut) continue;
      EXPECT_TRUE(out[0].visible) << "smear " << f;
      if (!out[0].visible) continue;
      EXPECT_NEAR(out[0].pixel.x(), centre, 0.5) << "smear " << f;
      EXPECT_NEAR(out[0].pixel.y(), 120, 0.5) << "smear " << f;
      EXPECT_GE(out[0].confidence, 0.9) << "smear " << f;
    }
    return tracker->Track(Exposure({176, 120}, {176, 120}));
  };
  ColorMarkerTracker tracker = Tracker({Dot("foot", "left", 120, 6)});
  const std::vector<TrackedMarker> after = swing(&tracker, false);
  ASSERT_TRUE(after[0].visible);
  EXPECT_NEAR(after[0].pixel.x(), 176, 0.5);
  EXPECT_GE(after[0].confidence, 0.9);
  ColorMarkerTracker cut = Tracker({Dot("foot", "left", 120, 6)});
  swing(&cut, true);

  // After a frame where the dot is gone (hidden), the next smear is a first detection: under
  // 0.5, and given its confidence in hindsight when the smear after it is found confidently.
  ColorMarkerTracker gap = Tracker({Dot("foot", "left", 120, 6)});
  for (int f = 0; f < 6; ++f) gap.Track(Exposure({60, 120}, {60, 120}));
  EXPECT_FALSE(gap.Track(Exposure({-100, -100}, {-100, -100}))[0].visible);
  std::vector<TrackedMarker> out = gap.Track(Exposure({114, 120}, {150, 120}));
  ASSERT_TRUE(out[0].visible);
  EXPECT_NEAR(out[0].pixel.x(), 132, 0.5);
  EXPECT_LT(out[0].confidence, 0.5);
  out = gap.Track(Exposure({150, 120}, {186, 120}));
  ASSERT_TRUE(out[0].visible);
  EXPECT_NEAR(out[0].pixel.x(), 168, 0.5);
  EXPECT_GE(out[0].confidence, 0.9);
  EXPECT_GE(out[0].previous_confidence, 0.9);
}

// One leg's chain for the hip rules (HipsAboveFeet): a hip (orange, hue 15), a knee (hue 90),
// an ankle and a foot (hue `foot_hue`) linked 25, 30 and 20 mm (50, 60, 40 px), and a lower
// joint of the other leg (hue 140) whose hip is not tracked. With `heights`, the image's up is
// the plane's (height = -v / scale).
ColorMarkerTracker HipChain(bool heights, double foot_hue = 120) {
  const auto joint = [](const std::string& name, const std::string& leg, int frame, double hue) {
    MarkerSpec m = Dot(name, leg, hue, 6);
    m.frame = frame;
    return m;
  };
  const std::vector<MarkerSpec> markers = {
      joint("hip", "right", 1, 15),          joint("knee", "right", 2, 90),
      joint("ankle", "right", 3, 60),        joint("foot", "right", 4, foot_hue),
      joint("ankle_L", "left", 3, 140)};
  std::vector<std::vector<double>> links(5, std::vector<double>(5, 0.0));
  const auto link = [&](int a, int b, double m) { links[a][b] = links[b][a] = m; };
  link(0, 1, 0.025), link(1, 2, 0.030), link(2, 3, 0.020);
  ColorTrackerOptions options;
  options.px_per_m = kPxPerM;
  options.fps = 60;
  if (heights) {
    options.height_m = [](std::size_t, const Eigen::Vector2d& pixel) -> std::optional<double> {
      return -pixel.y() / kPxPerM;
    };
  }
  return ColorMarkerTracker(markers, links, options);
}

// The hidden hip's knee hidden too; the ankle at v = 170 over the foot standing at v = 210,
// moving 1 px a frame, and `more` dots.
cv::Mat StandingLeg(int f, const std::vector<std::pair<cv::Point2d, double>>& more,
                    double foot_hue = 120) {
  std::vector<std::pair<cv::Point2d, double>> dots = {{{150.0 + f, 170}, 60},
                                                      {{150.0 + f, 210}, foot_hue}};
  dots.insert(dots.end(), more.begin(), more.end());
  return Frame(dots);
}

// An orange speck 5 px above the floor, alone in the hip's colour, is the hip's in every frame
// when heights are unknown, and never when they are known (from frame 0, when no floor is known
// yet, because the ankle stands above it); the hip's own dot 120 px above the floor then is.
// The same dot below the other leg's ankle, raised in a swing, is not.
TEST(ColorMarkerTrackerTest, HipIsNeverPlacedBelowTheLowerLeg) {
  const cv::Point2d speck(60, 205);
  ColorMarkerTracker blind = HipChain(false), seeing = HipChain(true);
  bool blind_confident = false;
  for (int f = 0; f < 6; ++f) {
    const std::vector<TrackedMarker> a = blind.Track(StandingLeg(f, {{speck, 15}}));
    blind_confident = blind_confident || (a[0].visible && a[0].confidence >= 0.5);
    const std::vector<TrackedMarker> b = seeing.Track(StandingLeg(f, {{speck, 15}}));
    EXPECT_FALSE(b[0].visible) << "frame " << f << ": the hip on the speck";
    EXPECT_TRUE(b[2].visible && b[3].visible) << "frame " << f;
  }
  EXPECT_TRUE(blind_confident) << "without heights the speck is the hip's: the test shows nothing";
  std::vector<TrackedMarker> out;
  for (int f = 6; f < 9; ++f)
    out = seeing.Track(StandingLeg(f, {{speck, 15}, {{165.0 + f, 90}, 15}}));
  ASSERT_TRUE(out[0].visible);
  EXPECT_NEAR((out[0].pixel - Eigen::Vector2d(173, 90)).norm(), 0, 0.5);
  EXPECT_GE(out[0].confidence, 0.9);
  // The other leg's ankle swung up to v = 70, above the hip (v = 90): the hip is dropped.
  out = seeing.Track(StandingLeg(9, {{{174, 90}, 15}, {{120, 70}, 140}}));
  ASSERT_TRUE(out[4].visible);
  EXPECT_FALSE(out[0].visible);
}

// A candidate by the floor is refused while the hip is searched for, not only dropped after:
// a hip found again with no motion to go by takes its most confident candidate, and the
// floor's speck (a whole dot) outranks the hip's own dot, a third of it hidden. The hip is
// placed on its own dot.
TEST(ColorMarkerTrackerTest, HipSearchPassesOverACandidateByTheFloor) {
  ColorMarkerTracker tracker = HipChain(true);
  const cv::Point2d speck(60, 205), hip(170, 90);
  for (int f = 0; f < 3; ++f) tracker.Track(StandingLeg(f, {{speck, 15}}));
  cv::Mat frame = StandingLeg(3, {{speck, 15}, {hip, 15}});
  frame(cv::Rect(static_cast<int>(hip.x) + 2, static_cast<int>(hip.y) - 6, 6, 12)) =
      cv::Scalar(110, 110, 110);  // the floor grey (value 110, no saturation)
  const std::vector<TrackedMarker> out = tracker.Track(frame);
  ASSERT_TRUE(out[0].visible);
  EXPECT_LT((out[0].pixel - Eigen::Vector2d(hip.x, hip.y)).norm(), 3.0) << out[0].pixel.transpose();
}

// Nor can a hidden hip claim a dot by the floor as its colour (seed-33 stress_09: a magenta
// foot refused for four frames as a red hip's). The foot's gate is learned at hue 24 and its
// dot shows 19, nearer the hip's 15: without heights the foot is refused as the hidden hip's
// in every frame; with them it is the foot's from the frame after the floor is known.
TEST(ColorMarkerTrackerTest, HiddenHipDoesNotClaimADotByTheFloor) {
  ColorMarkerTracker blind = HipChain(false, 24), seeing = HipChain(true, 24);
  for (int f = 0; f < 5; ++f) {
    const std::vector<TrackedMarker> a = blind.Track(StandingLeg(f, {}, 19));
    EXPECT_FALSE(a[3].visible) << "frame " << f << ": without heights the test shows nothing";
    const std::vector<TrackedMarker> b = seeing.Track(StandingLeg(f, {}, 19));
    EXPECT_FALSE(b[0].visible) << "frame " << f;
    if (f >= 1) {
      ASSERT_TRUE(b[3].visible) << "frame " << f;
      EXPECT_NEAR((b[3].pixel - Eigen::Vector2d(150.0 + f, 210)).norm(), 0, 0.5) << "frame " << f;
    }
  }
}

}  // namespace
}  // namespace gaitkit
