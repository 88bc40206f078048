#include "gaitkit/gait/floor_line.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

struct LineFit {
  double a = 0, b = 0, rms = 0, b_sd = 0;
};

LineFit FitLine(const std::vector<Eigen::Vector2d>& p, double footprint_sd_m) {
  const int n = static_cast<int>(p.size());
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    A(i, 0) = 1.0;
    A(i, 1) = p[i].x();
    y[i] = p[i].y();
  }
  const Eigen::Vector2d ab = A.colPivHouseholderQr().solve(y);
  LineFit f{ab[0], ab[1]};
  const Eigen::VectorXd r = y - A * ab;
  f.rms = std::sqrt(r.squaredNorm() / n);
  // Two footprints fit any line exactly: their residual says nothing about the tilt's error.
  const double s2 = n > 2 ? r.squaredNorm() / (n - 2) : footprint_sd_m * footprint_sd_m;
  f.b_sd = std::sqrt(s2 * (A.transpose() * A).inverse()(1, 1));
  return f;
}

// The lowest well-supported line (floor_line.h): indices of its inliers.
std::vector<int> FloorInliers(const std::vector<Eigen::Vector2d>& p, double tol) {
  const int n = static_cast<int>(p.size());
  std::vector<int> best;
  double best_height = 1e300;
  auto consider = [&](double a, double b) {
    std::vector<int> in;
    int below = 0;
    double height = 0;
    for (int i = 0; i < n; ++i) {
      const double r = p[i].y() - a - b * p[i].x();
      if (std::abs(r) <= tol) in.push_back(i);
      if (r < -tol) ++below;
      height += a + b * p[i].x();
    }
    if (below > 0.1 * n) return;
    if (in.size() > best.size() || (in.size() == best.size() && height < best_height))
      best = std::move(in), best_height = height;
  };
  for (int i = 0; i < n; ++i) {
    consider(p[i].y(), 0);  // level through one footprint
    for (int j = i + 1; j < n; ++j) {
      if (p[j].x() == p[i].x()) continue;
      const double b = (p[j].y() - p[i].y()) / (p[j].x() - p[i].x());
      consider(p[i].y() - b * p[i].x(), b);
    }
  }
  return best;
}

}  // namespace

void FloorLineOptions::Check() const {
  gaitkit::Check(still_speed_m_s > 0 && still_fraction_of_walk >= 0 && min_still_s >= 0 &&
                     min_span_m >= 0 && inlier_m > 0 && footprint_sd_m > 0,
                 "floor line options: expected still_speed > 0, still fraction >= 0, min_still "
                 ">= 0, min_span >= 0, inlier and footprint SD > 0");
}

double FloorLine::TiltRad() const { return std::atan(slope); }

Eigen::Vector2d FloorLine::Level(const Eigen::Vector2d& point_m) const {
  const double tilt = TiltRad(), c = std::cos(tilt), s = std::sin(tilt);
  const Eigen::Vector2d p = point_m - Eigen::Vector2d(0, height_at_origin_m);
  return {c * p.x() + s * p.y(), -s * p.x() + c * p.y()};
}

std::vector<Eigen::Vector2d> StillFootprints(const std::vector<double>& time_s,
                                             const std::vector<Eigen::Vector2d>& foot_m,
                                             const std::vector<bool>& observed,
                                             const FloorLineOptions& options) {
  options.Check();
  const int n = static_cast<int>(time_s.size());
  Check(static_cast<int>(foot_m.size()) == n &&
            (observed.empty() || observed.size() == foot_m.size()),
        "floor line: need one foot position (and one observed flag) per frame");
  std::vector<Eigen::Vector2d> out;
  if (n < 3) return out;
  const double dt = (time_s.back() - time_s.front()) / (n - 1);
  const int min_frames = std::max(2, static_cast<int>(std::ceil(options.min_still_s / dt)));
  const double walk_m_s = std::abs(foot_m.back().x() - foot_m.front().x()) /
                          std::max(time_s.back() - time_s.front(), 1e-9);
  const double still_m_s =
      std::max(options.still_speed_m_s, options.still_fraction_of_walk * walk_m_s);
  auto still = [&](int k) {
    const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
    const bool seen = observed.empty() || (observed[a] && observed[k] && observed[b]);
    return seen && (foot_m[b] - foot_m[a]).norm() / ((b - a) * dt) < still_m_s;
  };
  for (int k = 0; k < n;) {
    if (!still(k)) {
      ++k;
      continue;
    }
    int end = k;
    while (end < n && still(end)) ++end;
    if (end - k >= min_frames) {
      std::vector<double> x, y;
      for (int j = k; j < end; ++j) x.push_back(foot_m[j].x()), y.push_back(foot_m[j].y());
      out.emplace_back(Median(x), Median(y));
    }
    k = end;
  }
  return out;
}

FloorLine FitFloorLine(const std::vector<Eigen::Vector2d>& footprints_m,
                       const FloorLineOptions& options) {
  options.Check();
  FloorLine line;
  line.footprints = static_cast<int>(footprints_m.size());
  double x_min = 1e300, x_max = -1e300;
  for (const Eigen::Vector2d& p : footprints_m) {
    Check(p.allFinite(), "floor line: a footprint is NaN");
    x_min = std::min(x_min, p.x()), x_max = std::max(x_max, p.x());
  }
  std::ostringstream note;
  if (footprints_m.size() < 2 || x_max - x_min < options.min_span_m) {
    note << "floor tilt not determined: " << footprints_m.size() << " footprint(s)";
    if (!footprints_m.empty()) note << " spanning " << (x_max - x_min) * kMToMm << " mm";
    note << " (need 2 over " << options.min_span_m * kMToMm << " mm); the floor is taken as "
         << "horizontal";
    line.note = note.str();
    if (!footprints_m.empty()) {
      std::vector<double> y;
      for (const Eigen::Vector2d& p : footprints_m) y.push_back(p.y());
      line.height_at_origin_m = Median(y);
    }
    return line;
  }
  std::vector<Eigen::Vector2d> kept;
  for (int i : FloorInliers(footprints_m, options.inlier_m)) kept.push_back(footprints_m[i]);
  double kept_min = 1e300, kept_max = -1e300;
  for (const Eigen::Vector2d& p : kept)
    kept_min = std::min(kept_min, p.x()), kept_max = std::max(kept_max, p.x());
  if (kept.size() < 2 || kept_max - kept_min < options.min_span_m) kept = footprints_m;
  const LineFit fit = FitLine(kept, options.footprint_sd_m);
  if (kept.size() == 2) {
    line.note = "floor tilt from 2 footprints only: its SD assumes a " +
                std::to_string(options.footprint_sd_m * kMToMm).substr(0, 4) +
                " mm footprint scatter";
  }
  line.height_at_origin_m = fit.a;
  line.slope = fit.b;
  line.rms_m = fit.rms;
  line.tilt_sd_rad = fit.b_sd / (1 + fit.b * fit.b);
  line.footprints = static_cast<int>(kept.size());
  line.dropped = static_cast<int>(footprints_m.size() - kept.size());
  line.determined = true;
  return line;
}

}  // namespace gaitkit
