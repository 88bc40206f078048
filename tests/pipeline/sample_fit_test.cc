// The leg fit on the bundled samples' truth markers: only the markers the truth calls
// visible, so the far leg's hidden hip and the occlusions by the near leg and the body are
// real gaps. The positions get 0.15 mm of Gaussian noise per axis: the tracking issue's 0.3 px
// target on these cameras (2.0-2.5 px/mm). The fit starts from the subject file's lengths.
// (At 0.3 mm the ankle, on a 33 mm segment, reaches ~1.0° RMS: the degradation is graceful.)

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "gaitkit/fit/planar_leg_model.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"
#include "camera/temp_dir.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

struct TruthAngles {
  std::map<std::pair<int, std::string>, Eigen::Vector3d> q_deg;
};

TruthAngles ReadTruthJoints(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  TruthAngles t;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    t.q_deg[{std::stoi(c[0]), c[2]}] =
        Eigen::Vector3d(std::stod(c[3]), std::stod(c[4]), std::stod(c[5]));
  }
  return t;
}

void FitSample(const std::string& sample, const std::string& subject_file) {
  const fs::path dir = fs::path(GAITKIT_SOURCE_DIR) / "sample_videos" / sample;
  const Subject subject = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines" / subject_file);
  std::vector<MarkerRow> rows = ReadMarkersCsv(dir / "truth_markers.csv");
  const TruthAngles truth = ReadTruthJoints(dir / "truth_joints.csv");
  std::ifstream truth_in(dir / "truth.json");
  const nlohmann::json events = nlohmann::json::parse(truth_in)["events"];
  std::mt19937 rng(7);
  std::normal_distribution<double> noise_mm(0.0, 0.15);
  for (MarkerRow& r : rows) {
    if (r.visible) r.x_mm += noise_mm(rng), r.y_mm += noise_mm(rng);
  }
  // The trial fit reads the direction, mirrors into the sagittal frame, lends the visible hip
  // to the leg whose hip is hidden, and finds the contacts.
  const TrialFit trial = FitTrial(subject, rows, LegFitOptions{});
  const int frames = static_cast<int>(trial.time_s.size());
  for (std::size_t l = 0; l < subject.legs.size(); ++l) {
    const LegSpec& leg = subject.legs[l];
    const LegFitResult& fit = trial.legs[l];
    // Link lengths within 1 % of the truth (the subject file's, which the samples use).
    for (int s = 0; s < 3; ++s) {
      const double length =
          subject.chain.LinkLength(PlanarLegFrames::FromChain(subject.chain).hip + s);
      EXPECT_NEAR(fit.link_lengths_m[s], length, 0.01 * length)
          << sample << " " << leg.name << " link " << s;
    }
    // Knee and ankle within 1° RMS over the frames where the leg's markers were all seen.
    double sum[3] = {0, 0, 0};
    int n = 0;
    for (int k = 0; k < frames; ++k) {
      if (fit.bridged[k] || std::isnan(fit.residual_m[k])) continue;
      const Eigen::Vector3d err = fit.q[k] * 180 / 3.14159265358979 - truth.q_deg.at({k, leg.name});
      for (int j = 0; j < 3; ++j) sum[j] += err[j] * err[j];
      ++n;
    }
    ASSERT_GT(n, 10) << sample << " " << leg.name;
    EXPECT_LT(std::sqrt(sum[1] / n), 1.0) << sample << " " << leg.name << " knee";
    EXPECT_LT(std::sqrt(sum[2] / n), 1.0) << sample << " " << leg.name << " ankle";
    // Contacts from the fitted foot path against the truth's footfalls: each within one frame
    // (16.7 ms; the duty-factor target of 0.02 is 9 ms of a 0.44 s stride, so the mean error
    // is asserted below half a frame). Only footfalls the camera saw count: the foot marker
    // visible around the event (the bird enters and leaves the view).
    const ContactEvents contacts = DetectContacts(trial.time_s, fit.foot_m, subject.contact);
    std::set<int> foot_seen;
    for (const MarkerRow& r : rows) {
      if (r.leg == leg.name && r.joint == "foot" && r.visible) foot_seen.insert(r.frame);
    }
    double worst = 0, sum_abs = 0;
    int matched = 0;
    for (const auto& e : events) {
      const int f0 = static_cast<int>(std::floor(e["time_s"].get<double>() * 60));
      if (e["leg"] != leg.name || !foot_seen.count(f0 - 1) || !foot_seen.count(f0 + 2)) continue;
      const auto& found = e["type"] == "touchdown" ? contacts.touchdown_s : contacts.liftoff_s;
      double nearest = 1e9;
      for (double t : found) nearest = std::min(nearest, std::abs(t - e["time_s"].get<double>()));
      worst = std::max(worst, nearest);
      sum_abs += nearest;
      ++matched;
    }
    EXPECT_GT(matched, 3) << sample << " " << leg.name;
    EXPECT_LT(worst, 1.0 / 60) << sample << " " << leg.name;
    EXPECT_LT(sum_abs / matched, 0.5 / 60) << sample << " " << leg.name;
    std::printf(
        "%s %s: lengths %.3f %.3f %.3f mm, knee %.3f°, ankle %.3f° RMS over %d frames; "
        "%d footfalls within %.1f ms (mean %.1f ms)\n",
        sample.c_str(), leg.name.c_str(), fit.link_lengths_m[0] * 1e3, fit.link_lengths_m[1] * 1e3,
        fit.link_lengths_m[2] * 1e3, std::sqrt(sum[1] / n), std::sqrt(sum[2] / n), n, matched,
        1e3 * worst, 1e3 * sum_abs / matched);
  }
}

TEST(SampleFitTest, DoveSlow) { FitSample("dove_slow", "dove.yaml"); }
TEST(SampleFitTest, DoveModerate) { FitSample("dove_moderate", "dove.yaml"); }

TEST(SampleFitTest, MarkersCsvErrorsNameFileAndLine) {
  const fs::path path = gaitkit::testing::TempDir("bad_markers") / "gaitkit_bad_markers.csv";
  std::ofstream(path) << kMarkersCsvHeader << "\n0,0.0,hip_L,left,hip,1,2,abc,4,1,1\n";
  try {
    ReadMarkersCsv(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gaitkit_bad_markers.csv:2: column 8 (x_mm)"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(path) << "frame,time,marker\n";
  EXPECT_THROW(ReadMarkersCsv(path), Error);
}

}  // namespace
}  // namespace gaitkit
