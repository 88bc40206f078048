#include "gaitkit/util/stats.h"

#include <algorithm>
#include <cmath>

#include "gaitkit/util/units.h"

namespace gaitkit {

double Median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (lower + upper);
}

double UpperMedian(std::vector<double> values) {
  if (values.empty()) return kNaN;
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  return values[mid];
}

double MedianAbsoluteDeviation(const std::vector<double>& values) {
  const double centre = Median(values);
  std::vector<double> deviations;
  deviations.reserve(values.size());
  for (double v : values) deviations.push_back(std::abs(v - centre));
  return Median(std::move(deviations));
}

double RobustSigma(const std::vector<double>& values) {
  return 1.4826 * MedianAbsoluteDeviation(values);
}

double Mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double sum = 0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double SampleSD(const std::vector<double>& values) {
  if (values.size() < 2) return kNaN;
  const double mean = Mean(values);
  double sum_sq = 0;
  for (double v : values) sum_sq += (v - mean) * (v - mean);
  return std::sqrt(sum_sq / static_cast<double>(values.size() - 1));
}

double StandardError(const std::vector<double>& values) {
  if (values.size() < 2) return kNaN;
  return SampleSD(values) / std::sqrt(static_cast<double>(values.size()));
}

double StudentT975(int dof) {
  // Exact table to 30 degrees of freedom, then the Cornish-Fisher expansion about the normal
  // quantile 1.959964 (error below 1e-4 beyond 30).
  static constexpr double kTable[] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646,
                                      2.3060,  2.2622, 2.2281, 2.2010, 2.1788, 2.1604, 2.1448,
                                      2.1314,  2.1199, 2.1098, 2.1009, 2.0930, 2.0860, 2.0796,
                                      2.0739,  2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484,
                                      2.0452,  2.0423};
  if (dof < 1) return kNaN;
  if (dof <= 30) return kTable[dof - 1];
  const double z = 1.959964, n = dof;
  return z + (z * z * z + z) / (4 * n) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * n * n);
}

double Ci95HalfWidth(const std::vector<double>& values) {
  if (values.size() < 2) return kNaN;
  return StudentT975(static_cast<int>(values.size()) - 1) * StandardError(values);
}

}  // namespace gaitkit
