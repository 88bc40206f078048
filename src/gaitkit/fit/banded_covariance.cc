#include "gaitkit/fit/banded_covariance.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace gaitkit {
namespace {

// A pivot of the Cholesky factor below this fraction of its diagonal entry of JᵀJ means the
// column is (to working precision) a combination of the others. Exactly dependent columns
// leave rounding noise of order 1e-16 × the bandwidth; a determined one, at most the inverse
// of JᵀJ's condition number, which is about 1e-10 for the leg fit (sigmas in mm and rad).
constexpr double kMinPivotRatio = 1e-14;

// Lower band storage: entry (i, j), i >= j, i - j <= b, at j * (b + 1) + (i - j).
struct Band {
  int n = 0, b = 0;
  std::vector<double> v;
  double& at(int i, int j) { return v[static_cast<std::size_t>(j) * (b + 1) + (i - j)]; }
  double sym(int i, int j) { return i >= j ? at(i, j) : at(j, i); }
};

}  // namespace

bool ComputeBandedCovariance(ceres::Problem* problem, const std::vector<double*>& band_blocks,
                             const std::vector<double*>& border, BandedCovariance* out) {
  ceres::Problem::EvaluateOptions options;
  options.parameter_blocks = band_blocks;
  options.parameter_blocks.insert(options.parameter_blocks.end(), border.begin(), border.end());
  options.apply_loss_function = true;  // as ceres::Covariance: the robust loss at the optimum
  ceres::CRSMatrix jacobian;
  if (!problem->Evaluate(options, nullptr, nullptr, nullptr, &jacobian)) return false;
  int n = 0;  // band coordinates (tangent sizes)
  for (double* block : band_blocks) n += problem->ParameterBlockTangentSize(block);
  const int m = jacobian.num_cols - n;  // border coordinates
  if (n <= 0 || m < 0) return false;

  // The bandwidth of JᵀJ: the widest spread of band columns within one residual row.
  int b = 0;
  for (int r = 0; r < jacobian.num_rows; ++r) {
    int lo = n, hi = -1;
    for (int p = jacobian.rows[r]; p < jacobian.rows[r + 1]; ++p) {
      const int c = jacobian.cols[p];
      if (c < n) lo = std::min(lo, c), hi = std::max(hi, c);
    }
    if (hi >= lo) b = std::max(b, hi - lo);
  }
  b = std::min(b, n - 1);

  // JᵀJ = [A C; Cᵀ D]: A banded (n × n), C the border columns (n × m), D (m × m).
  Band a{n, b, std::vector<double>(static_cast<std::size_t>(n) * (b + 1), 0.0)};
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, m), d = Eigen::MatrixXd::Zero(m, m);
  for (int r = 0; r < jacobian.num_rows; ++r) {
    const int begin = jacobian.rows[r], end = jacobian.rows[r + 1];
    for (int p = begin; p < end; ++p) {
      const int i = jacobian.cols[p];
      const double vi = jacobian.values[p];
      for (int q = begin; q < end; ++q) {
        const int j = jacobian.cols[q];
        const double vj = jacobian.values[q];
        if (i < n && j < n) {
          if (i >= j) a.at(i, j) += vi * vj;
        } else if (i < n) {
          c(i, j - n) += vi * vj;
        } else if (j >= n) {
          d(i - n, j - n) += vi * vj;
        }
      }
    }
  }

  // Band Cholesky A = L Lᵀ in place (L in a's storage).
  for (int j = 0; j < n; ++j) {
    const double diagonal = a.at(j, j);
    double pivot = diagonal;
    for (int k = std::max(0, j - b); k < j; ++k) pivot -= a.at(j, k) * a.at(j, k);
    if (!(diagonal > 0) || !(pivot > kMinPivotRatio * diagonal)) return false;
    const double ljj = std::sqrt(pivot);
    a.at(j, j) = ljj;
    for (int i = j + 1; i <= std::min(n - 1, j + b); ++i) {
      double s = a.at(i, j);
      for (int k = std::max(0, i - b); k < j; ++k) s -= a.at(i, k) * a.at(j, k);
      a.at(i, j) = s / ljj;
    }
  }
  // W = A⁻¹ C by forward and back substitution in the band.
  Eigen::MatrixXd w = c;
  for (int col = 0; col < m; ++col) {
    for (int i = 0; i < n; ++i) {
      double s = w(i, col);
      for (int k = std::max(0, i - b); k < i; ++k) s -= a.at(i, k) * w(k, col);
      w(i, col) = s / a.at(i, i);
    }
    for (int i = n - 1; i >= 0; --i) {
      double s = w(i, col);
      for (int k = i + 1; k <= std::min(n - 1, i + b); ++k) s -= a.at(k, i) * w(k, col);
      w(i, col) = s / a.at(i, i);
    }
  }
  // The border's covariance is the inverse of its Schur complement S = D − Cᵀ A⁻¹ C.
  Eigen::MatrixXd s_inverse(m, m);
  if (m > 0) {
    const Eigen::MatrixXd s = d - c.transpose() * w;
    const Eigen::LLT<Eigen::MatrixXd> llt(s);
    if (llt.info() != Eigen::Success) return false;
    for (int k = 0; k < m; ++k) {
      if (!(llt.matrixL()(k, k) * llt.matrixL()(k, k) > kMinPivotRatio * d(k, k))) return false;
    }
    s_inverse = llt.solve(Eigen::MatrixXd::Identity(m, m));
  }

  // Takahashi: Z = A⁻¹ on the band, from the last column back. For j >= i,
  // Z(j,i) = (δij / L(i,i) − Σ_{k=i+1..i+b} Z(j,k) L(k,i)) / L(i,i); every Z(j,k) needed lies
  // in the band and is already known.
  Band z{n, b, std::vector<double>(a.v.size(), 0.0)};
  for (int i = n - 1; i >= 0; --i) {
    const int last = std::min(n - 1, i + b);
    for (int j = last; j >= i; --j) {
      double s = j == i ? 1.0 / a.at(i, i) : 0.0;
      for (int k = i + 1; k <= last; ++k) s -= z.sym(j, k) * a.at(k, i);
      z.at(j, i) = s / a.at(i, i);
    }
  }
  // Σ = [A⁻¹ + W S⁻¹ Wᵀ, −W S⁻¹; ·, S⁻¹]: only the diagonal is wanted.
  out->bandwidth = b;
  out->band_variance.resize(n);
  for (int i = 0; i < n; ++i) {
    double v = z.at(i, i);
    if (m > 0) v += w.row(i) * s_inverse * w.row(i).transpose();
    out->band_variance[i] = v;
  }
  out->border_variance.resize(m);
  for (int k = 0; k < m; ++k) out->border_variance[k] = s_inverse(k, k);
  return true;
}

}  // namespace gaitkit
