#pragma once

// The one set of summary statistics (DESIGN.md §6, util/). Every layer uses these, so that a
// median or an SD means the same thing in every output. Empty input gives NaN, never a throw:
// a caller that needs a value checks for it.

#include <vector>

namespace gaitkit {

// The middle value; for an even count the mean of the two middle values.
double Median(std::vector<double> values);
// The upper of the two middle values for an even count (what one std::nth_element at n / 2
// gives); NaN for none. The fit's robust screens, its residual medians and the contact levels
// were tuned with this one, so they keep it: the outputs stay as they were.
double UpperMedian(std::vector<double> values);
// Median absolute deviation from the median (unscaled).
double MedianAbsoluteDeviation(const std::vector<double>& values);
// 1.4826 × MAD: the SD of a normal sample, robust to outliers.
double RobustSigma(const std::vector<double>& values);
double Mean(const std::vector<double>& values);
// Sample standard deviation (n − 1); NaN for fewer than 2 values.
double SampleSD(const std::vector<double>& values);
// SD / √n; NaN for fewer than 2 values.
double StandardError(const std::vector<double>& values);
// Half-width of the two-sided 95 % confidence interval of the mean (Student's t with n − 1
// degrees of freedom); NaN for fewer than 2 values.
double Ci95HalfWidth(const std::vector<double>& values);
// The two-sided 97.5 % quantile of Student's t with `dof` degrees of freedom (dof ≥ 1).
double StudentT975(int dof);

}  // namespace gaitkit
