// Determinism (issue 17 item 7): the same input gives bit-identical results whatever the
// heap's state and the other threads' timing. Ten identical video runs once gave two versions
// of fit.json, differing in the 16th digit of the standard deviations: Ceres orders the
// covariance's columns by the parameter blocks' addresses, and those depended on where the
// heap put separate allocations. Here the fit runs ten times on the same markers, each time
// after a different pattern of live and freed allocations has reshaped the heap, and every
// double of the result must be bit-identical to the first run's.
//
// The whole-binary check: `gaitkit fit` ten times on the same file, outputs byte-identical
// apart from fields that name paths or times.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "camera/temp_dir.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/io/trial_tables.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/source_paths.h"

namespace gaitkit {
namespace {

namespace fs = std::filesystem;

// Every double of a fit, in a fixed order, as raw bits (NaN-safe comparison).
std::vector<std::uint64_t> Bits(const TrialFit& fit) {
  std::vector<double> values;
  for (const LegFitResult& leg : fit.legs) {
    for (int s = 0; s < 3; ++s) values.push_back(leg.link_lengths_m[s]);
    for (int s = 0; s < 3; ++s) values.push_back(leg.link_lengths_sd_m[s]);
    for (const auto& q : leg.q) values.insert(values.end(), q.data(), q.data() + 3);
    for (const auto& q : leg.q_sd) values.insert(values.end(), q.data(), q.data() + 3);
    for (const auto& h : leg.hip_m) values.insert(values.end(), h.data(), h.data() + 2);
    values.insert(values.end(), leg.residual_m.begin(), leg.residual_m.end());
    values.push_back(leg.rms_m);
  }
  std::vector<std::uint64_t> bits(values.size());
  std::memcpy(bits.data(), values.data(), values.size() * sizeof(double));
  return bits;
}

TEST(DeterminismTest, FitIsBitIdenticalWhateverTheHeapState) {
  const Subject subject = LoadSubject(fs::path(GAITKIT_SOURCE_DIR) / "pipelines/dove.yaml");
  const std::vector<MarkerRow> rows =
      ReadMarkersCsv(fs::path(GAITKIT_SOURCE_DIR) / "sample_videos/dove_slow/truth_markers.csv");
  const std::vector<std::uint64_t> first = Bits(FitTrial(subject, rows, subject.fit));
  std::mt19937 rng(5);
  std::vector<std::vector<char>> live;
  for (int run = 1; run < 10; ++run) {
    // Reshape the heap: allocations of assorted sizes, half of them freed again, so the
    // fit's own allocations land in other places and in another relative order.
    std::uniform_int_distribution<int> size(8, 8192);
    for (int i = 0; i < 300; ++i) live.emplace_back(size(rng), char(i));
    for (std::size_t i = run % 2; i < live.size(); i += 2) live[i] = std::vector<char>();
    const std::vector<std::uint64_t> again = Bits(FitTrial(subject, rows, subject.fit));
    ASSERT_EQ(again.size(), first.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < first.size(); ++i) differ += again[i] != first[i];
    EXPECT_EQ(differ, 0u) << "run " << run << ": " << differ << " of " << first.size()
                          << " values differ in some bit";
  }
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Lines that name a path or a time are the only ones allowed to differ.
std::string WithoutPathsAndTimes(const std::string& text, const std::string& out_dir) {
  std::istringstream in(text);
  std::string line, kept;
  while (std::getline(in, line)) {
    if (line.find(out_dir) != std::string::npos || line.find("_time") != std::string::npos ||
        line.find("seconds") != std::string::npos || line.find("\"created") != std::string::npos) {
      continue;
    }
    kept += line + "\n";
  }
  return kept;
}

TEST(DeterminismTest, TenFitRunsWriteIdenticalFiles) {
  const fs::path root = GAITKIT_SOURCE_DIR;
  const fs::path work = gaitkit::testing::TempDir("determinism");
  std::map<std::string, std::string> reference;
  for (int run = 0; run < 10; ++run) {
    const fs::path out = work / ("run" + std::to_string(run));
    const std::string command = std::string(GAITKIT_BINARY) + " fit --subject " +
                                (root / "pipelines/dove.yaml").string() + " --markers " +
                                (root / "sample_videos/dove_slow/truth_markers.csv").string() +
                                " -o " + out.string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    int files = 0;
    for (const auto& entry : fs::directory_iterator(out)) {
      ++files;
      const std::string name = entry.path().filename().string();
      const std::string text = WithoutPathsAndTimes(Slurp(entry.path()), out.string());
      if (run == 0) {
        reference[name] = text;
      } else {
        ASSERT_TRUE(reference.count(name)) << name << " only in run " << run;
        EXPECT_EQ(text, reference[name]) << name << " differs in run " << run;
      }
    }
    EXPECT_EQ(files, static_cast<int>(reference.size()));
  }
  EXPECT_GE(reference.size(), 2u);  // fit.json and joints.csv at least
}

}  // namespace
}  // namespace gaitkit
