#include "gaitkit/gait/floor_line.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "gaitkit/util/error.h"
#include "gaitkit/util/units.h"
#include "gaitkit/util/stats.h"

namespace gaitkit {
namespace {

struct LineFit {
  double a = 0, b = 0, rms = 0, b_sd = 0;
};

LineFit FitLine(const std::vector<Eigen::Vector2d>& p) {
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
  if (n > 2) {
    const double s2 = r.squaredNorm() / (n - 2);
    f.b_sd = std::sqrt(s2 * (A.transpose() * A).inverse()(1, 1));
  }
  return f;
}

}  // namespace

void FloorLineOptions::Check() const {
  gaitkit::Check(still_speed_m_s > 0 && min_still_s >= 0 && min_span_m >= 0,
                 "floor line options: expected still_speed > 0, min_still >= 0, min_span >= 0");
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
  auto still = [&](int k) {
    const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
    const bool seen = observed.empty() || (observed[a] && observed[k] && observed[b]);
    return seen && (foot_m[b] - foot_m[a]).norm() / ((b - a) * dt) < options.still_speed_m_s;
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
  LineFit fit = FitLine(footprints_m);
  // One round of outlier rejection: a foot resting on something, or a still mid-air path.
  const double gate = 3 * std::max(fit.rms, 1e-3);
  std::vector<Eigen::Vector2d> kept;
  for (const Eigen::Vector2d& p : footprints_m) {
    if (std::abs(p.y() - fit.a - fit.b * p.x()) <= gate) kept.push_back(p);
  }
  if (kept.size() >= 2 && kept.size() < footprints_m.size())
    fit = FitLine(kept);
  else
    kept = footprints_m;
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
