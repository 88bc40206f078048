#include "gaitkit/dynamics/savitzky_golay.h"

#include <Eigen/QR>
#include <cmath>
#include <numbers>

#include "gaitkit/util/error.h"

namespace gaitkit {

void SavitzkyGolayOptions::Check() const {
  gaitkit::Check(order >= 2, "Savitzky-Golay: order must be >= 2 to give accelerations, got " +
                                 std::to_string(order));
  gaitkit::Check(half_width >= 1 && 2 * half_width + 1 > order,
                 "Savitzky-Golay: the window (2·" + std::to_string(half_width) +
                     "+1 samples) must be longer than the order " + std::to_string(order));
  gaitkit::Check(sample_rate_hz > 0 && std::isfinite(sample_rate_hz),
                 "Savitzky-Golay: the sample rate must be > 0");
}

SavitzkyGolay::SavitzkyGolay(const SavitzkyGolayOptions& options) : options_(options) {
  options_.Check();
  const int m = options_.half_width, n = options_.order, len = 2 * m + 1;
  // Vandermonde of the window about its centre; its least-squares inverse maps samples to the
  // local polynomial's coefficients, from which each evaluation point's value and derivatives
  // follow. The Vandermonde has full column rank (2M+1 > N distinct nodes), so a plain
  // Householder QR solve against the identity gives (VᵀV)⁻¹Vᵀ, the same as the pseudo-inverse,
  // without the rank-revealing complete orthogonal decomposition (Eigen 3.4's
  // completeOrthogonalDecomposition().pseudoInverse() was where the sanitizer build reported a
  // heap-buffer-overflow, issue 17; see the known-coefficient test). The old call, put back
  // and run under GCC 12's ASan + UBSan at -O1 and -O3 (pipeline_test's energy tests,
  // dynamics_test, and a standalone loop over orders 2-5 and half-widths up to 40), gave no
  // report, so the cause of that report is not established; this solve is kept as the simpler
  // one.
  Eigen::MatrixXd vandermonde(len, n + 1);
  for (int i = 0; i < len; ++i) {
    for (int p = 0; p <= n; ++p) vandermonde(i, p) = std::pow(double(i - m), p);
  }
  const Eigen::MatrixXd coefficients_from_samples =
      vandermonde.householderQr().solve(Eigen::MatrixXd::Identity(len, len));
  for (int s = 0; s < len; ++s) {
    const double x = s - m;
    Eigen::Matrix<double, 3, Eigen::Dynamic> eval(3, n + 1);
    for (int p = 0; p <= n; ++p) {
      eval(0, p) = std::pow(x, p);
      eval(1, p) = p >= 1 ? p * std::pow(x, p - 1) : 0.0;
      eval(2, p) = p >= 2 ? p * (p - 1) * std::pow(x, p - 2) : 0.0;
    }
    weights_.push_back(eval * coefficients_from_samples);
  }
}

double SavitzkyGolay::Response(double frequency_hz) const {
  const int m = options_.half_width;
  const Eigen::VectorXd w = weights_[m].row(0).transpose();
  double h = 0;
  for (int i = 0; i < WindowLength(); ++i) {
    h += w[i] * std::cos(2 * std::numbers::pi * frequency_hz * (i - m) / options_.sample_rate_hz);
  }
  return std::abs(h);
}

double SavitzkyGolay::CutoffHz() const {
  // Scan up to Nyquist, then bisect the first crossing of 1/√2.
  const double nyquist = options_.sample_rate_hz / 2, target = std::sqrt(0.5);
  const int steps = 2000;
  double lo = 0;
  for (int k = 1; k <= steps; ++k) {
    const double f = nyquist * k / steps;
    if (Response(f) <= target) {
      double hi = f;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (Response(mid) > target ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    lo = f;
  }
  return nyquist;
}

int SavitzkyGolay::HalfWidthForCutoff(double cutoff_hz, int order, double sample_rate_hz,
                                      int max_half_width) {
  Check(cutoff_hz > 0 && std::isfinite(cutoff_hz), "Savitzky-Golay: cutoff must be > 0 Hz");
  const int smallest = order / 2 + 1;  // 2M+1 > order
  int m = smallest;
  for (; m < max_half_width; ++m) {
    if (SavitzkyGolay({m, order, sample_rate_hz}).CutoffHz() <= cutoff_hz) break;
  }
  return std::max(smallest, std::min(m, max_half_width));
}

SmoothedSignal SavitzkyGolay::Apply(const std::vector<double>& signal) const {
  const int m = options_.half_width, len = WindowLength();
  const int n = static_cast<int>(signal.size());
  Check(n >= len, "Savitzky-Golay: " + std::to_string(n) + " samples are fewer than the " +
                      std::to_string(len) + "-sample window");
  for (int i = 0; i < n; ++i) {
    Check(std::isfinite(signal[i]),
          "Savitzky-Golay: sample " + std::to_string(i) + " is not finite");
  }
  const double dt = 1.0 / options_.sample_rate_hz;
  SmoothedSignal out;
  out.value.resize(n), out.rate.resize(n), out.acceleration.resize(n);
  for (int i = 0; i < n; ++i) {
    const int start = std::clamp(i - m, 0, n - len);  // slide inward at the ends
    const Eigen::Map<const Eigen::VectorXd> window(signal.data() + start, len);
    const Eigen::Vector3d d = weights_[i - start] * window;
    out.value[i] = d[0];
    out.rate[i] = d[1] / dt;
    out.acceleration[i] = d[2] / (dt * dt);
  }
  return out;
}

}  // namespace gaitkit
