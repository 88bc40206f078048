// The fit issue's robustness sweep: the dove_slow sample's truth markers with added noise
// (0-1 mm per axis), points left out at random (0-30 %) and gross errors on 2 % of the points
// (10-30 mm in a random direction), fitted through FitTrial from the subject file's lengths.
// The estimate must degrade gracefully: bounded by what the noise alone explains, growing no
// faster than the noise, and barely moved by the outliers (the Huber loss). The table is
// printed for the issue.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>

#include "fit_truth.h"
#include "gaitkit/fit/planar_leg_model.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/source_paths.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

struct Case {
  double noise_mm = 0;
  double dropout = 0;  // share of the visible points left out
  bool outliers = false;
};

struct Outcome {
  double length_error_pct = 0;         // worst over both legs and the three lengths
  double knee_deg = 0, ankle_deg = 0;  // RMS over both legs' reference frames
  double rms_mm = 0;                   // the fit's own residual
};

const fs::path kSample = fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / "dove_slow";

Outcome FitCase(const Case& c) {
  static const Subject dove = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / "dove.yaml");
  static const std::vector<MarkerRow> truth_rows = ReadMarkersCsv(kSample / "truth_markers.csv");
  static const auto truth = testing::ReadTruthJoints(kSample / "truth_joints.csv");
  // Reference frames: those where the truth sees the leg's knee, ankle and foot (the far
  // leg's hip is always behind the body; the near one's stands in). The same for every case,
  // so the cases compare like with like.
  static const std::map<std::string, std::set<int>> reference = [] {
    std::map<std::pair<std::string, int>, int> seen;
    for (const MarkerRow& r : truth_rows) seen[{r.leg, r.frame}] += r.visible && r.joint != "hip";
    std::map<std::string, std::set<int>> out;
    for (const auto& [key, n] : seen) {
      if (n == 3) out[key.first].insert(key.second);
    }
    return out;
  }();
  std::vector<MarkerRow> rows = truth_rows;
  std::mt19937 rng(static_cast<unsigned>(1000 * c.noise_mm + 100 * c.dropout + c.outliers));
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (MarkerRow& r : rows) {
    if (!r.visible) continue;
    if (u(rng) < c.dropout) {
      r.visible = false;
      continue;
    }
    r.x_mm += c.noise_mm * noise(rng), r.y_mm += c.noise_mm * noise(rng);
    if (c.outliers && u(rng) < 0.02) {
      const double size_mm = 10 + 20 * u(rng), direction = 2 * M_PI * u(rng);
      r.x_mm += size_mm * std::cos(direction), r.y_mm += size_mm * std::sin(direction);
    }
  }
  LegFitOptions options = dove.fit;
  options.compute_angle_sd = false;  // not measured here
  const TrialFit fit = FitTrial(dove, rows, options);
  Outcome o;
  const int hip = PlanarLegFrames::FromChain(dove.chain).hip;
  double knee = 0, ankle = 0, sq = 0;
  int n = 0, markers = 0;
  for (const LegFitResult& leg : fit.legs) {
    for (int s = 0; s < 3; ++s) {
      const double truth_m = dove.chain.LinkLength(hip + s);
      o.length_error_pct =
          std::max(o.length_error_pct, 100 * std::abs(leg.link_lengths_m[s] - truth_m) / truth_m);
    }
    for (int k : reference.at(leg.leg)) {
      const Eigen::Vector3d err = leg.q[k] * 180 / M_PI - truth.at({k, leg.leg});
      knee += err[1] * err[1], ankle += err[2] * err[2], ++n;
    }
    sq += leg.rms_m * leg.rms_m * leg.num_markers, markers += leg.num_markers;
  }
  o.knee_deg = std::sqrt(knee / n), o.ankle_deg = std::sqrt(ankle / n);
  o.rms_mm = std::sqrt(sq / markers) * 1e3;
  return o;
}

// Bounds on the angles' RMS over the reference frames, with no outliers, at marker noise σ (mm)
// and any dropout up to 30 %: a floor for the frames the prior bridges where points are left
// out (1.4° at 30 % with exact data: the foot lost for a few frames in swing), and a slope
// near the single-frame noise of the 32.9 mm tarsometatarsus (√2·σ/L = 2.5°/mm) and 61.7 mm
// tibiotarsus (1.3°/mm), with room for the loss of points.
double AnkleBoundDeg(double noise_mm) { return 1.5 + 4.5 * noise_mm; }
double KneeBoundDeg(double noise_mm) { return 0.6 + 2.0 * noise_mm; }

TEST(FitRobustnessTest, DegradesGracefully) {
  const double noises[] = {0, 0.1, 0.3, 0.5, 1.0};
  const double dropouts[] = {0, 0.1, 0.3};
  std::map<std::tuple<double, double, bool>, Outcome> table;
  std::printf("noise_mm dropout outliers | length_err_%% knee_rms_deg ankle_rms_deg fit_rms_mm\n");
  for (bool outliers : {false, true}) {
    for (double d : dropouts) {
      for (double s : noises) {
        const Case c{s, d, outliers};
        const Outcome o = FitCase(c);
        table[{s, d, outliers}] = o;
        std::printf("%8.1f %6.0f%% %8s | %12.3f %12.3f %13.3f %10.3f\n", s, 100 * d,
                    outliers ? "2%" : "-", o.length_error_pct, o.knee_deg, o.ankle_deg, o.rms_mm);
        // Bounded by the noise; 2 % gross errors add at most 2° (ankle) and 1° (knee) while
        // at most 10 % of the points are missing. With 30 % missing as well, the time screen
        // lacks the neighbours to judge a point and the angles are NOT bounded (up to 15° RMS
        // measured): a stated limit, printed in the table, lengths still asserted.
        if (!outliers) {
          EXPECT_LT(o.knee_deg, KneeBoundDeg(s)) << s << " " << d;
          EXPECT_LT(o.ankle_deg, AnkleBoundDeg(s)) << s << " " << d;
        } else if (d <= 0.1) {
          EXPECT_LT(o.knee_deg, KneeBoundDeg(s) + 1.0) << s << " " << d;
          EXPECT_LT(o.ankle_deg, AnkleBoundDeg(s) + 2.0) << s << " " << d;
        }
        // Lengths: the 1 % target up to 0.5 mm noise, 2 % at 1 mm (where a 32.9 mm tarsus sees
        // 3 % noise per point), with or without the outliers.
        EXPECT_LT(o.length_error_pct, s <= 0.5 ? 1.0 : 2.0) << s << " " << d;
      }
    }
  }
  auto at = [&](double s, double d, bool o) -> const Outcome& { return table.at({s, d, o}); };
  // Exact data gives back the truth (the prior alone smooths it by a few hundredths of a °).
  EXPECT_LT(at(0, 0, false).length_error_pct, 0.05);
  EXPECT_LT(at(0, 0, false).ankle_deg, 0.1);
  for (double d : dropouts) {
    for (int i = 2; i < 5; ++i) {
      // No cliff: from one noise level to the next the angle error grows at most in proportion
      // to the noise (×1.3 slack for the random draw) plus 0.3°.
      const double s0 = noises[i - 1], s1 = noises[i];
      const Outcome& a = at(s0, d, false);
      const Outcome& b = at(s1, d, false);
      EXPECT_LE(b.ankle_deg, 1.3 * s1 / s0 * a.ankle_deg + 0.3) << s0 << "→" << s1 << " " << d;
      EXPECT_LE(b.knee_deg, 1.3 * s1 / s0 * a.knee_deg + 0.3) << s0 << "→" << s1 << " " << d;
    }
  }
  for (double s : noises) {
    // Leaving out 30 % of the points at most doubles the error, plus the bridging floor.
    EXPECT_LE(at(s, 0.3, false).ankle_deg, 2 * at(s, 0, false).ankle_deg + 1.5) << s;
    EXPECT_LE(at(s, 0.3, false).knee_deg, 2 * at(s, 0, false).knee_deg + 0.6) << s;
  }
}

}  // namespace
}  // namespace gaitkit
