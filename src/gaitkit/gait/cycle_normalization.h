#pragma once

// Joint angles normalised to the gait cycle: each whole stride (touchdown to the next
// touchdown of the same foot) is resampled at 0, 1, ..., 100 % of its duration (101 samples;
// 0 % and 100 % are the two touchdowns), by cubic interpolation between frames
// (frame_interpolation.h), and the strides of each leg are averaged sample by sample with
// their SD (sample SD, n − 1; NaN for a single stride). A sample whose nearest frame was
// bridged by the fit is left out of that sample's mean, angle by angle
// (LegTrack::angles_observed); a sample no stride observed is NaN.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "gaitkit/gait/stride_analysis.h"

namespace gaitkit {

inline constexpr int kCycleSamples = 101;

struct CycleCurves {
  std::string leg;
  int strides = 0;
  // [joint][sample]: θ2 (hip), θ3 (knee), θ4 (ankle), rad. Empty when the leg has no stride.
  std::array<std::vector<double>, 3> mean_rad, sd_rad;
};

// One leg's curves over `strides` (only those of `leg_index` are used). Throws Error when the
// leg has no angles per frame.
CycleCurves NormaliseCycles(const std::vector<double>& time_s, const LegTrack& leg, int leg_index,
                            const std::vector<Stride>& strides);

// Every leg of the input, in its order.
std::vector<CycleCurves> NormaliseCycles(const GaitInput& input, const GaitAnalysis& analysis);

}  // namespace gaitkit
