#include "gaitkit/gait/cycle_normalization.h"

#include <algorithm>
#include <cmath>

#include "gaitkit/gait/frame_interpolation.h"
#include "gaitkit/util/error.h"

namespace gaitkit {

CycleCurves NormaliseCycles(const std::vector<double>& time_s, const LegTrack& leg, int leg_index,
                            const std::vector<Stride>& strides) {
  Check(leg.q_rad.size() == time_s.size(), "cycles: leg '" + leg.name +
                                               "' needs joint angles for each of the " +
                                               std::to_string(time_s.size()) + " frames");
  CycleCurves c;
  c.leg = leg.name;
  std::vector<std::array<Eigen::Vector3d, kCycleSamples>> curves;
  const double t0 = time_s.front();
  const double dt = (time_s.back() - t0) / std::max<std::size_t>(1, time_s.size() - 1);
  auto measured = [&](double t, int j) {
    if (leg.angles_observed.empty()) return true;
    const long k = std::lround((t - t0) / dt);
    return k >= 0 && k < static_cast<long>(leg.angles_observed.size()) &&
           leg.angles_observed[k][j];
  };
  for (const Stride& s : strides) {
    if (s.leg != leg_index) continue;
    std::array<Eigen::Vector3d, kCycleSamples> curve;
    for (int i = 0; i < kCycleSamples; ++i) {
      const double t = s.touchdown_s + s.duration_s * i / (kCycleSamples - 1);
      curve[i] = InterpolateFrames(time_s, leg.q_rad, t);
      for (int j = 0; j < 3; ++j) {
        if (!measured(t, j)) curve[i][j] = std::nan("");
      }
    }
    curves.push_back(curve);
  }
  c.strides = static_cast<int>(curves.size());
  if (curves.empty()) return c;
  for (int j = 0; j < 3; ++j) {
    c.mean_rad[j].assign(kCycleSamples, 0.0);
    c.sd_rad[j].assign(kCycleSamples, std::nan(""));
    for (int i = 0; i < kCycleSamples; ++i) {
      std::vector<double> v;
      for (const auto& curve : curves)
        if (std::isfinite(curve[i][j])) v.push_back(curve[i][j]);
      const MeanSd m = MeanAndSd(v);
      c.mean_rad[j][i] = m.mean;
      c.sd_rad[j][i] = m.sd;
    }
  }
  return c;
}

std::vector<CycleCurves> NormaliseCycles(const GaitInput& input, const GaitAnalysis& analysis) {
  std::vector<CycleCurves> out;
  for (std::size_t l = 0; l < input.legs.size(); ++l) {
    out.push_back(
        NormaliseCycles(input.time_s, input.legs[l], static_cast<int>(l), analysis.strides));
  }
  return out;
}

}  // namespace gaitkit
