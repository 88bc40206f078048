#include "gaitkit/fit/leg_fit.h"

#include <ceres/ceres.h>

#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>

#include "gaitkit/fit/banded_covariance.h"
#include "gaitkit/fit/cost_functions.h"
#include "gaitkit/fit/pose_determination.h"
#include "gaitkit/geometry/planar_leg_ik.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/stats.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

// Fills NaN entries by linear interpolation in time, and holds the ends flat.
void FillGaps(std::vector<double>* values) {
  const int n = static_cast<int>(values->size());
  int prev = -1;
  for (int k = 0; k < n; ++k) {
    if (std::isnan((*values)[k])) continue;
    if (prev < 0) {
      for (int j = 0; j < k; ++j) (*values)[j] = (*values)[k];
    } else {
      for (int j = prev + 1; j < k; ++j) {
        const double w = double(j - prev) / (k - prev);
        (*values)[j] = (1 - w) * (*values)[prev] + w * (*values)[k];
      }
    }
    prev = k;
  }
  if (prev >= 0) {
    for (int j = prev + 1; j < n; ++j) (*values)[j] = (*values)[prev];
  }
}

// Removes 2π jumps between consecutive defined samples.
void Unwrap(std::vector<double>* angles) {
  double last = kNaN;
  for (double& a : *angles) {
    if (std::isnan(a)) continue;
    if (!std::isnan(last)) a = last + WrapAngle(a - last);
    last = a;
  }
}

}  // namespace

void LegFitOptions::Check() const {
  gaitkit::Check(marker_sigma_m > 0 && huber_m > 0 && angle_jerk_sigma_rad_s3 > 0 &&
                     hip_accel_sigma_m_s2 > 0 && segment_angle_sigma_rad > 0 && max_iterations > 0,
                 "fit options: every sigma, the Huber scale and max_iterations must be > 0");
  gaitkit::Check(doubtful_admit_m > 0 && doubtful_confidence >= 0 && doubtful_confidence <= 1,
                 "fit options: doubtful_admit_m must be > 0 and doubtful_confidence in [0, 1]");
}

namespace {

// What every step of the fit reads: the chain and its planar form, the observations and the
// options, the trial's frame count and step.
struct LegFitContext {
  const DhChain& chain;
  const LegObservations& obs;
  const LegFitOptions& options;
  PlanarLeg leg;
  PlanarLegFrames frames;
  int n = 0;
  double dt = 0;
  int seg_frames[3];   // the frame each fitted segment hangs on (hip, knee, ankle)
  int next_frames[3];  // and its far end's (knee, ankle, foot)
};

// The unknowns: the three link lengths and, per frame, the joint angles and the hip (maps
// into one buffer: see InitialGuess). Not copyable, so the maps stay on their buffer.
struct LegFitUnknowns {
  LegFitUnknowns() = default;
  LegFitUnknowns(const LegFitUnknowns&) = delete;
  LegFitUnknowns& operator=(const LegFitUnknowns&) = delete;
  Eigen::Vector3d lengths;
  std::vector<double> frame_blocks;
  std::vector<Eigen::Map<Eigen::Vector3d>> q;
  std::vector<Eigen::Map<Eigen::Vector2d>> hip;
};

// Which link lengths the problem fits, and why a held one is held.
struct LengthFreedom {
  std::array<bool, 3> fitted;
  std::array<std::string, 3> notes;
  std::vector<int> held;  // the held ones' indices
};

// Step 0: the options and observations checked, and the chain's planar form.
LegFitContext CheckedContext(const DhChain& chain, const LegObservations& obs,
                             const LegFitOptions& options) {
  options.Check();
  const PlanarLeg leg = PlanarLeg::FromChain(chain);
  const PlanarLegFrames frames = PlanarLegFrames::FromChain(chain);
  const int n = static_cast<int>(obs.time_s.size());
  Check(n >= 3, "fit: leg '" + obs.leg + "' has " + std::to_string(n) +
                    " frames; the fit needs at least 3");
  Check(!obs.markers.empty(),
        "fit: leg '" + obs.leg + "' has no visible marker in the whole trial; nothing to fit");
  const double dt = (obs.time_s.back() - obs.time_s.front()) / (n - 1);
  Check(dt > 0, "fit: the frame times of leg '" + obs.leg + "' do not increase");
  for (const MarkerObservation& m : obs.markers) {
    Check(m.frame >= 0 && m.frame < n, "fit: a marker observation refers to frame " +
                                           std::to_string(m.frame) + " outside the trial");
    Check(m.chain_frame >= 0 && m.chain_frame < chain.NumFrames(),
          "fit: a marker sits on chain frame " + std::to_string(m.chain_frame) +
              ", which the chain (" + std::to_string(chain.NumFrames()) + " frames) does not have");
    Check(m.chain_frame >= frames.hip || m.offset_m.isZero(),
          "fit: a marker fixed to the base or the fixed hip rows cannot have an offset");
    Check(m.position_m.allFinite(),
          "fit: a marker position is not finite (NaN) at frame " + std::to_string(m.frame));
  }
  return {chain,
          obs,
          options,
          leg,
          frames,
          n,
          dt,
          {frames.hip, frames.knee, frames.ankle},
          {frames.knee, frames.ankle, frames.foot}};
}

// A marker's distance from the chain's prediction, metres.
double MarkerError(const LegFitContext& c, const LegFitUnknowns& u, const MarkerObservation& m) {
  double x, y, angle;
  PlanarFrame(c.leg, c.frames, m.chain_frame, u.lengths.data(), u.q[m.frame].data(), &x, &y,
              &angle);
  const Eigen::Vector2d predicted =
      u.hip[m.frame] + Eigen::Vector2d(x, y) + Eigen::Rotation2Dd(angle) * m.offset_m;
  return (predicted - m.position_m).norm();
}

// Step 1, the initial guess: lengths from the joint-centre markers' distances, angles from
// the segments' directions (gaps interpolated), the hip from the markers given those.
void InitialGuess(const LegFitContext& c, LegFitUnknowns* u) {
  const DhChain& chain = c.chain;
  const LegObservations& obs = c.obs;
  const PlanarLeg& leg = c.leg;
  const PlanarLegFrames& frames = c.frames;
  const int n = c.n;
  const int* seg_frames = c.seg_frames;
  const int* next_frames = c.next_frames;
  Eigen::Vector3d& lengths = u->lengths;
  std::vector<Eigen::Map<Eigen::Vector3d>>& q = u->q;
  std::vector<Eigen::Map<Eigen::Vector2d>>& hip = u->hip;
  // Joint-centre markers (no offset) per frame and chain frame.
  std::vector<std::vector<std::optional<Eigen::Vector2d>>> centre(
      n, std::vector<std::optional<Eigen::Vector2d>>(chain.NumFrames()));
  for (const MarkerObservation& m : obs.markers) {
    if (m.offset_m.isZero()) centre[m.frame][m.chain_frame] = m.position_m;
  }
  lengths = Eigen::Vector3d(leg.femur_m, leg.tibia_m, leg.tarsus_m);
  std::vector<double> absolute[3] = {std::vector<double>(n, kNaN), std::vector<double>(n, kNaN),
                                     std::vector<double>(n, kNaN)};
  for (int s = 0; s < 3; ++s) {
    std::vector<double> distances;
    for (int k = 0; k < n; ++k) {
      // A hip marker may sit on the base or offset frames too: they share the hip's origin.
      std::optional<Eigen::Vector2d> a = centre[k][seg_frames[s]];
      if (s == 0) {
        for (int f = 0; f < frames.hip && !a; ++f) a = centre[k][f];
      }
      const std::optional<Eigen::Vector2d>& b = centre[k][next_frames[s]];
      if (a && b) {
        distances.push_back((*b - *a).norm());
        absolute[s][k] = std::atan2((*b - *a).y(), (*b - *a).x());
      }
    }
    if (distances.size() >= 3) lengths[s] = UpperMedian(distances);
  }
  for (const SegmentAngleObservation& a : obs.angles) {
    for (int s = 0; s < 3; ++s) {
      if (a.chain_frame == seg_frames[s] && std::isnan(absolute[s][a.frame])) {
        absolute[s][a.frame] = a.angle_rad;
      }
    }
  }
  std::vector<double> q_series[3];
  for (int s = 0; s < 3; ++s) {
    Unwrap(&absolute[s]);
    FillGaps(&absolute[s]);
    if (std::isnan(absolute[s][0])) {
      // Never seen: start from the middle of the joint's range.
      const DhRow& row = chain.Rows()[chain.JointRow(s)];
      const double mid = 0.5 * (std::max(row.min_rad, -3.0) + std::min(row.max_rad, 3.0));
      q_series[s].assign(n, mid);
    }
  }
  // The frames' parameter blocks (angles, then hips) live in one buffer in frame order.
  // Ceres orders part of its work by the blocks' addresses (the covariance's columns), so
  // separate heap allocations, placed wherever the heap's state (and so other threads'
  // timing) puts them, changed the standard deviations in their 16th digit from run to run.
  std::vector<double>& frame_blocks = u->frame_blocks;
  frame_blocks.assign(5 * static_cast<std::size_t>(n), 0.0);
  q.reserve(n), hip.reserve(n);
  for (int k = 0; k < n; ++k) q.emplace_back(frame_blocks.data() + 3 * k);
  for (int k = 0; k < n; ++k) hip.emplace_back(frame_blocks.data() + 3 * n + 2 * k);
  for (int k = 0; k < n; ++k) {
    const double a1 =
        std::isnan(absolute[0][k]) ? leg.hip_offset_rad + q_series[0][k] : absolute[0][k];
    const double a2 =
        std::isnan(absolute[1][k]) ? a1 + leg.knee_offset_rad + q_series[1][k] : absolute[1][k];
    const double a3 =
        std::isnan(absolute[2][k]) ? a2 + leg.ankle_offset_rad + q_series[2][k] : absolute[2][k];
    q[k] = Eigen::Vector3d(a1 - leg.hip_offset_rad, a2 - a1 - leg.knee_offset_rad,
                           a3 - a2 - leg.ankle_offset_rad);
    for (int j = 0; j < 3; ++j) {
      const DhRow& row = chain.Rows()[chain.JointRow(j)];
      // Bring the start inside the limits (a 2π turn, then a clamp), or Ceres refuses it.
      while (q[k][j] > row.max_rad && q[k][j] - 2 * std::numbers::pi >= row.min_rad)
        q[k][j] -= 2 * std::numbers::pi;
      while (q[k][j] < row.min_rad && q[k][j] + 2 * std::numbers::pi <= row.max_rad)
        q[k][j] += 2 * std::numbers::pi;
      q[k][j] = std::clamp(q[k][j], row.min_rad + 1e-6, row.max_rad - 1e-6);
    }
  }
  // The hip: where the markers put it, given the angles and lengths above.
  std::vector<double> hip_x(n, kNaN), hip_y(n, kNaN);
  {
    std::vector<Eigen::Vector2d> sum(n, Eigen::Vector2d::Zero());
    std::vector<int> count(n, 0);
    for (const MarkerObservation& m : obs.markers) {
      double x, y, angle;
      PlanarFrame(leg, frames, m.chain_frame, lengths.data(), q[m.frame].data(), &x, &y, &angle);
      const Eigen::Vector2d offset = Eigen::Rotation2Dd(angle) * m.offset_m;
      sum[m.frame] += m.position_m - Eigen::Vector2d(x, y) - offset;
      ++count[m.frame];
    }
    for (int k = 0; k < n; ++k) {
      if (count[k]) hip_x[k] = sum[k].x() / count[k], hip_y[k] = sum[k].y() / count[k];
    }
    FillGaps(&hip_x);
    FillGaps(&hip_y);
  }
  for (int k = 0; k < n; ++k) hip[k] = Eigen::Vector2d(hip_x[k], hip_y[k]);
}

// Step 2, the problem: marker and segment-angle residuals, the angles' jerk and the hip's
// acceleration priors, the joint limits, and the lengths no marker determines held.
LengthFreedom SetUpProblem(const LegFitContext& c, LegFitUnknowns* u, ceres::Problem* problem_out,
                           std::vector<ceres::ResidualBlockId>* marker_blocks_out) {
  const DhChain& chain = c.chain;
  const LegObservations& obs = c.obs;
  const LegFitOptions& options = c.options;
  const PlanarLeg& leg = c.leg;
  const PlanarLegFrames& frames = c.frames;
  const int n = c.n;
  const double dt = c.dt;
  const int* next_frames = c.next_frames;
  Eigen::Vector3d& lengths = u->lengths;
  std::vector<Eigen::Map<Eigen::Vector3d>>& q = u->q;
  std::vector<Eigen::Map<Eigen::Vector2d>>& hip = u->hip;
  ceres::Problem& problem = *problem_out;
  std::vector<ceres::ResidualBlockId>& marker_blocks = *marker_blocks_out;
  LengthFreedom freedom;
  std::array<bool, 3>& fitted = freedom.fitted;
  std::array<std::string, 3>& length_notes = freedom.notes;
  std::vector<int>& held = freedom.held;
  for (const MarkerObservation& m : obs.markers) {
    const double sigma = m.sigma_m > 0 ? m.sigma_m : options.marker_sigma_m;
    marker_blocks.push_back(problem.AddResidualBlock(
        MarkerResidual::Create(leg, frames, m.chain_frame, m.offset_m, m.position_m, sigma),
        new ceres::HuberLoss(options.huber_m / sigma), lengths.data(), q[m.frame].data(),
        hip[m.frame].data()));
  }
  for (const SegmentAngleObservation& a : obs.angles) {
    problem.AddResidualBlock(SegmentAngleResidual::Create(leg, frames, a.chain_frame, a.angle_rad,
                                                          options.segment_angle_sigma_rad),
                             nullptr, lengths.data(), q[a.frame].data());
  }
  for (int k = 2; k + 1 < n; ++k) {
    problem.AddResidualBlock(
        ThirdDifferenceResidual<3>::Create(dt, options.angle_jerk_sigma_rad_s3), nullptr,
        q[k - 2].data(), q[k - 1].data(), q[k].data(), q[k + 1].data());
  }
  for (int k = 1; k + 1 < n; ++k) {
    problem.AddResidualBlock(SecondDifferenceResidual<2>::Create(dt, options.hip_accel_sigma_m_s2),
                             nullptr, hip[k - 1].data(), hip[k].data(), hip[k + 1].data());
  }
  for (int k = 0; k < n; ++k) {
    if (!problem.HasParameterBlock(q[k].data())) problem.AddParameterBlock(q[k].data(), 3);
    if (!problem.HasParameterBlock(hip[k].data())) problem.AddParameterBlock(hip[k].data(), 2);
    for (int j = 0; j < 3; ++j) {
      const DhRow& row = chain.Rows()[chain.JointRow(j)];
      if (row.min_rad > -1e8) problem.SetParameterLowerBound(q[k].data(), j, row.min_rad);
      if (row.max_rad < 1e8) problem.SetParameterUpperBound(q[k].data(), j, row.max_rad);
    }
  }
  if (!problem.HasParameterBlock(lengths.data())) problem.AddParameterBlock(lengths.data(), 3);
  // A segment's length moves a marker only when the marker sits on that segment's distal joint
  // frame or beyond; with none there, no residual depends on it and it is held at the chain's
  // value rather than left for the solver to wander on.
  const char* segment_names[3] = {"femur", "tibiotarsus", "tarsometatarsus"};
  const char* distal_names[3] = {"knee", "ankle", "foot"};
  fitted = {options.fit_link_lengths, options.fit_link_lengths, options.fit_link_lengths};
  for (int s = 0; s < 3; ++s) {
    const bool depends =
        std::any_of(obs.markers.begin(), obs.markers.end(),
                    [&](const MarkerObservation& m) { return m.chain_frame >= next_frames[s]; });
    if (!options.fit_link_lengths) {
      length_notes[s] = "held at the subject file's value (link-length fit switched off)";
    } else if (!depends) {
      fitted[s] = false;
      length_notes[s] = std::string("unobservable: no marker on or beyond the ") + distal_names[s] +
                        " (the " + segment_names[s] +
                        "'s far end), so no residual depends on this length; held at the "
                        "subject file's value";
    }
  }
  for (int s = 0; s < 3; ++s) {
    if (fitted[s]) {
      problem.SetParameterLowerBound(lengths.data(), s, 0.2 * lengths[s]);
    } else {
      held.push_back(s);
    }
  }
  if (held.size() == 3) {
    problem.SetParameterBlockConstant(lengths.data());
  } else if (!held.empty()) {
    problem.SetManifold(lengths.data(), new ceres::SubsetManifold(3, held));
  }

  return freedom;
}

ceres::Solver::Options SolverOptions(const LegFitOptions& options) {
  ceres::Solver::Options solver;
  // Each frame couples only to its neighbours and to the shared lengths: a banded system with
  // one dense border, which sparse Cholesky factors in linear time.
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-10;
  solver.gradient_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-10;
  return solver;
}

// Step 3, outlier screening after the first solve; returns which markers were dropped and
// adds the second solve's iterations.
std::vector<bool> ScreenGrossErrors(const LegFitContext& c, const ceres::Solver::Options& solver,
                                    const std::vector<ceres::ResidualBlockId>& marker_blocks,
                                    LegFitUnknowns* u, ceres::Problem* problem_out,
                                    ceres::Solver::Summary* summary_out, int* iterations_out) {
  const DhChain& chain = c.chain;
  const LegObservations& obs = c.obs;
  const LegFitOptions& options = c.options;
  const int n = c.n;
  std::vector<Eigen::Map<Eigen::Vector3d>>& q = u->q;
  std::vector<Eigen::Map<Eigen::Vector2d>>& hip = u->hip;
  ceres::Problem& problem = *problem_out;
  auto marker_error = [&](const MarkerObservation& m) { return MarkerError(c, *u, m); };
  // Gross errors: the Huber loss caps an outlier's pull but does not remove it, and with four
  // markers a frame a capped pull still turns that frame's angles by degrees. After the first
  // solve, markers far beyond the residuals' own spread are dropped and the fit is repeated.
  std::vector<bool> rejected(obs.markers.size(), false);
  ceres::Solver::Summary& summary = *summary_out;
  int& iterations = *iterations_out;
  if (options.reject_gross_errors) {
    std::vector<double> errors;
    for (const MarkerObservation& m : obs.markers) errors.push_back(marker_error(m));
    // The median length of a 2-D Gaussian residual is 1.1774 σ (Rayleigh).
    const double sigma_hat = UpperMedian(errors) / 1.1774;
    const double cutoff =
        std::max(kGrossErrorSigmas * sigma_hat, kGrossErrorHubers * options.huber_m);
    bool any = false;
    for (std::size_t i = 0; i < obs.markers.size(); ++i) {
      if (errors[i] > cutoff) {
        rejected[i] = true, any = true;
        problem.RemoveResidualBlock(marker_blocks[i]);
      }
    }
    if (any) {
      // The frames that held a gross error may have been pulled into another branch of the
      // leg's inverse kinematics; they restart from their neighbours' solution.
      std::vector<bool> affected(n, false);
      for (std::size_t i = 0; i < obs.markers.size(); ++i) {
        if (rejected[i]) affected[obs.markers[i].frame] = true;
      }
      for (int j = 0; j < 5; ++j) {
        std::vector<double> series(n);
        for (int k = 0; k < n; ++k)
          series[k] = affected[k] ? kNaN : (j < 3 ? q[k][j] : hip[k][j - 3]);
        FillGaps(&series);
        for (int k = 0; k < n; ++k) {
          if (!affected[k] || std::isnan(series[k])) continue;
          if (j < 3) {
            const DhRow& row = chain.Rows()[chain.JointRow(j)];
            q[k][j] = std::clamp(series[k], row.min_rad + 1e-6, row.max_rad - 1e-6);
          } else {
            hip[k][j - 3] = series[k];
          }
        }
      }
      ceres::Solve(solver, &problem, &summary);
      iterations += static_cast<int>(summary.iterations.size());
    }
  }

  return rejected;
}

// Step 4, the result: lengths, angles, hip and foot paths, residuals per frame and overall,
// the frames bridged or standing out.
LegFitResult CollectResult(const LegFitContext& c, const LegFitUnknowns& u,
                           const LengthFreedom& freedom, const std::vector<bool>& rejected,
                           const ceres::Solver::Summary& summary, int iterations) {
  const LegObservations& obs = c.obs;
  const LegFitOptions& options = c.options;
  const PlanarLeg& leg = c.leg;
  const PlanarLegFrames& frames = c.frames;
  const int n = c.n;
  const Eigen::Vector3d& lengths = u.lengths;
  const std::vector<Eigen::Map<Eigen::Vector3d>>& q = u.q;
  const std::vector<Eigen::Map<Eigen::Vector2d>>& hip = u.hip;
  auto marker_error = [&](const MarkerObservation& m) { return MarkerError(c, u, m); };
  LegFitResult result;
  const std::array<bool, 3>& fitted = freedom.fitted;
  const std::array<std::string, 3>& length_notes = freedom.notes;
  result.leg = obs.leg;
  result.link_lengths_m = lengths;
  result.iterations = iterations;
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.solver_summary = summary.BriefReport();
  result.q.assign(q.begin(), q.end());
  result.hip_m.assign(hip.begin(), hip.end());
  result.bridged.assign(n, false);
  result.residual_m.assign(n, kNaN);

  // Residuals in metres, per frame and overall.
  std::vector<double> sum_sq(n, 0.0);
  std::vector<int> count(n, 0);
  double total = 0;
  int kept = 0;
  for (std::size_t i = 0; i < obs.markers.size(); ++i) {
    const MarkerObservation& m = obs.markers[i];
    if (rejected[i]) {
      result.rejected_markers.push_back(static_cast<int>(i));
      continue;
    }
    const double e = marker_error(m);
    sum_sq[m.frame] += e * e;
    total += e * e;
    ++count[m.frame];
    ++kept;
  }
  result.rms_m = std::sqrt(total / std::max(1, kept));
  result.num_markers = kept;
  result.length_fitted = fitted;
  result.length_notes = length_notes;
  std::vector<double> frame_residuals;
  for (int k = 0; k < n; ++k) {
    if (count[k]) {
      result.residual_m[k] = std::sqrt(sum_sq[k] / count[k]);
      frame_residuals.push_back(result.residual_m[k]);
    }
    double x, y, angle;
    PlanarFrame(leg, frames, frames.foot, lengths.data(), q[k].data(), &x, &y, &angle);
    result.foot_m.push_back(hip[k] + Eigen::Vector2d(x, y));
  }
  result.residual_median_m = UpperMedian(frame_residuals);

  // Which angles each frame's own observations fix (the kept markers and the tags).
  std::vector<std::vector<PoseObservation>> seen(n);
  for (std::size_t i = 0; i < obs.markers.size(); ++i) {
    if (rejected[i]) continue;
    const MarkerObservation& m = obs.markers[i];
    seen[m.frame].push_back(
        {m.chain_frame, m.offset_m, m.sigma_m > 0 ? m.sigma_m : options.marker_sigma_m, 0.0});
  }
  for (const SegmentAngleObservation& a : obs.angles) {
    if (a.frame >= 0 && a.frame < n)
      seen[a.frame].push_back(
          {a.chain_frame, Eigen::Vector2d::Zero(), 0.0, options.segment_angle_sigma_rad});
  }
  result.angle_bridged.assign(n, {true, true, true});
  result.hip_bridged.assign(n, true);
  for (int k = 0; k < n; ++k) {
    const PoseDetermination d = DeterminePose(leg, frames, lengths, q[k], seen[k]);
    for (int j = 0; j < 3; ++j) result.angle_bridged[k][j] = !d.angle_determined[j];
    result.bridged[k] = !d.Determined();
    result.hip_bridged[k] = !d.hip_determined;
  }
  const double stand_out =
      std::max(kHighResidualFactor * result.residual_median_m, options.marker_sigma_m);
  std::vector<bool> has_rejected(n, false);
  for (int i : result.rejected_markers) has_rejected[obs.markers[i].frame] = true;
  for (int k = 0; k < n; ++k) {
    if (has_rejected[k] || (count[k] && result.residual_m[k] > stand_out))
      result.high_residual_frames.push_back(k);
  }

  return result;
}

// Step 5, the uncertainty of the lengths and (when asked) of every frame's angles.
void ComputeUncertainty(const LegFitContext& ctx, LegFitUnknowns* u, const LengthFreedom& freedom,
                        ceres::Problem* problem_out, const ceres::Solver::Summary& summary,
                        LegFitResult* result_out) {
  const LegFitOptions& options = ctx.options;
  const int n = ctx.n;
  Eigen::Vector3d& lengths = u->lengths;
  std::vector<Eigen::Map<Eigen::Vector3d>>& q = u->q;
  std::vector<Eigen::Map<Eigen::Vector2d>>& hip = u->hip;
  ceres::Problem& problem = *problem_out;
  // Uncertainties from the Jacobian at the optimum (robust loss applied), scaled by the
  // residuals' own spread (the assumed marker sigma may be off). The per-frame angle blocks
  // are where a gap shows: there only the jerk prior holds the angles, so their sd grows.
  // Bounds are ignored (an angle at its limit gets the unbounded sd).
  LegFitResult& result = *result_out;
  const std::array<bool, 3>& fitted = freedom.fitted;
  const std::vector<int>& held = freedom.held;
  result.link_lengths_sd_m.setConstant(kNaN);
  result.q_sd.assign(n, Eigen::Vector3d::Constant(kNaN));
  std::vector<std::pair<const double*, const double*>> blocks;
  if (held.size() < 3) blocks.push_back({lengths.data(), lengths.data()});
  if (options.compute_angle_sd) {
    for (int k = 0; k < n; ++k) blocks.push_back({q[k].data(), q[k].data()});
  }
  // First the exact band form (fit/banded_covariance.h), linear in the frames; should JᵀJ be
  // singular to working precision there, ceres::Covariance's rank-revealing sparse QR decides.
  bool covariance_done = false;
  if (!blocks.empty()) {
    std::vector<double*> band, border;
    for (int k = 0; k < n; ++k) band.push_back(q[k].data()), band.push_back(hip[k].data());
    if (held.size() < 3) border.push_back(lengths.data());
    BandedCovariance banded;
    if (ComputeBandedCovariance(&problem, band, border, &banded)) {
      const int dof =
          std::max(1, summary.num_residuals_reduced - summary.num_effective_parameters_reduced);
      const double variance_factor = 2 * summary.final_cost / dof;
      // The lengths' tangent coordinates are the fitted lengths, in order.
      for (int s = 0, t = 0; s < 3 && held.size() < 3; ++s) {
        if (!fitted[s]) continue;
        result.link_lengths_sd_m[s] = std::sqrt(banded.border_variance[t++] * variance_factor);
      }
      if (options.compute_angle_sd) {
        for (int k = 0; k < n; ++k) {
          for (int j = 0; j < 3; ++j)
            result.q_sd[k][j] = std::sqrt(banded.band_variance[5 * k + j] * variance_factor);
        }
      }
      covariance_done = true;
    }
  }
  if (!blocks.empty() && !covariance_done) {
    ceres::Covariance::Options cov_options;
    cov_options.algorithm_type = ceres::SPARSE_QR;
    ceres::Covariance covariance(cov_options);
    if (covariance.Compute(blocks, &problem)) {
      const int dof =
          std::max(1, summary.num_residuals_reduced - summary.num_effective_parameters_reduced);
      const double variance_factor = 2 * summary.final_cost / dof;
      Eigen::Matrix3d c;
      if (held.size() < 3) {
        covariance.GetCovarianceBlock(lengths.data(), lengths.data(), c.data());
        for (int s = 0; s < 3; ++s) {
          if (fitted[s]) result.link_lengths_sd_m[s] = std::sqrt(c(s, s) * variance_factor);
        }
      }
      if (options.compute_angle_sd) {
        for (int k = 0; k < n; ++k) {
          covariance.GetCovarianceBlock(q[k].data(), q[k].data(), c.data());
          result.q_sd[k] = (c.diagonal() * variance_factor).cwiseSqrt();
        }
      }
    } else {
      result.covariance_note =
          "the covariance could not be computed: the Jacobian is rank-deficient (some angle or "
          "length is not determined by the markers and priors); uncertainties are NaN";
    }
  }
}

// The fit proper, on markers already screened for gross errors in time.
LegFitResult FitScreened(const DhChain& chain, const LegObservations& obs,
                         const LegFitOptions& options) {
  const LegFitContext c = CheckedContext(chain, obs, options);
  LegFitUnknowns u;
  InitialGuess(c, &u);
  ceres::Problem problem;
  std::vector<ceres::ResidualBlockId> marker_blocks;
  const LengthFreedom freedom = SetUpProblem(c, &u, &problem, &marker_blocks);
  const ceres::Solver::Options solver = SolverOptions(options);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  int iterations = static_cast<int>(summary.iterations.size());
  const std::vector<bool> rejected =
      ScreenGrossErrors(c, solver, marker_blocks, &u, &problem, &summary, &iterations);
  LegFitResult result = CollectResult(c, u, freedom, rejected, summary, iterations);
  ComputeUncertainty(c, &u, freedom, &problem, summary, &result);
  return result;
}

// Marks points that their own marker's neighbours in time contradict: the point at k against
// a cubic in time through the marker's other points within ±3 frames (at least four, on both
// sides; smooth motion follows it to O(h⁴)). A point is a gross error when its miss exceeds
// kGrossErrorSigmas times the misses' robust spread (and kTimeScreenHubers Huber scales) and is the
// largest miss of the five points (a wrong neighbour shifts the prediction, but by less than its
// own miss).
std::vector<bool> GrossErrorsInTime(const std::vector<MarkerObservation>& markers, int n,
                                    double huber_m) {
  std::map<std::tuple<int, double, double, double>, std::vector<int>> tracks;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const MarkerObservation& m = markers[i];
    tracks[{m.chain_frame, m.offset_m.x(), m.offset_m.y(), m.sigma_m}].push_back(
        static_cast<int>(i));
  }
  std::vector<double> miss(markers.size(), kNaN);
  std::vector<double> all;
  for (const auto& [key, indices] : tracks) {
    std::vector<int> at(n, -1);
    for (int i : indices) at[markers[i].frame] = i;
    for (int k = 0; k < n; ++k) {
      if (at[k] < 0) continue;
      // The marker's other points within ±3 frames.
      std::vector<int> near;
      for (int j = std::max(0, k - 3); j <= std::min(n - 1, k + 3); ++j) {
        if (j != k && at[j] >= 0) near.push_back(j);
      }
      // Two on each side: at a gap's edge a one-sided cubic extrapolates and misses real points.
      const auto before = std::count_if(near.begin(), near.end(), [&](int j) { return j < k; });
      if (near.size() < 4 || before < 2 || static_cast<int>(near.size()) - before < 2) continue;
      // A cubic in time through them (least squares), evaluated at k.
      Eigen::MatrixXd a(near.size(), 4);
      Eigen::MatrixXd b(near.size(), 2);
      for (std::size_t r = 0; r < near.size(); ++r) {
        const double t = near[r] - k;
        a.row(r) << 1, t, t * t, t * t * t;
        b.row(r) = markers[at[near[r]]].position_m.transpose();
      }
      const Eigen::MatrixXd c = a.colPivHouseholderQr().solve(b);
      miss[at[k]] = (markers[at[k]].position_m - c.row(0).transpose()).norm();
      all.push_back(miss[at[k]]);
    }
  }
  std::vector<bool> gross(markers.size(), false);
  if (all.empty()) return gross;
  // The median length of a 2-D Gaussian miss is 1.1774 σ (Rayleigh).
  const double cutoff =
      std::max(kGrossErrorSigmas * UpperMedian(all) / 1.1774, kTimeScreenHubers * huber_m);
  for (const auto& [key, indices] : tracks) {
    std::vector<int> at(n, -1);
    for (int i : indices) at[markers[i].frame] = i;
    for (int k = 0; k < n; ++k) {
      const int i = at[k];
      if (i < 0 || std::isnan(miss[i]) || miss[i] <= cutoff) continue;
      bool largest = true;
      for (int j = std::max(0, k - 2); j <= std::min(n - 1, k + 2); ++j) {
        if (j != k && at[j] >= 0 && !std::isnan(miss[at[j]]) && miss[at[j]] > miss[i])
          largest = false;
      }
      gross[i] = largest;
    }
  }
  return gross;
}

// Per marker of `obs`: a doubtful point that the fit on every other (not doubtful) point
// contradicts, i.e. puts the marker further than doubtful_admit_m from it. The check needs that
// other fit to rest on something: with no confident point on the leg, nothing is refused.
std::vector<bool> RefusedDoubtful(const DhChain& chain, const LegObservations& obs,
                                  const LegFitOptions& options) {
  std::vector<bool> refused(obs.markers.size(), false);
  LegObservations confident = obs;
  confident.markers.clear();
  bool any_doubtful = false;
  for (const MarkerObservation& m : obs.markers) {
    if (Doubtful(m, options)) {
      any_doubtful = true;
    } else {
      confident.markers.push_back(m);
    }
  }
  if (!any_doubtful || confident.markers.empty()) return refused;
  LegFitOptions quick = options;
  quick.compute_angle_sd = false;  // only the pose is read
  const LegFitResult a = FitScreened(chain, confident, quick);
  const PlanarLeg leg = PlanarLeg::FromChain(chain);
  const PlanarLegFrames frames = PlanarLegFrames::FromChain(chain);
  for (std::size_t i = 0; i < obs.markers.size(); ++i) {
    const MarkerObservation& m = obs.markers[i];
    if (!Doubtful(m, options)) continue;
    double x, y, angle;
    PlanarFrame(leg, frames, m.chain_frame, a.link_lengths_m.data(), a.q[m.frame].data(), &x, &y,
                &angle);
    const Eigen::Vector2d predicted =
        a.hip_m[m.frame] + Eigen::Vector2d(x, y) + Eigen::Rotation2Dd(angle) * m.offset_m;
    refused[i] = (predicted - m.position_m).norm() > options.doubtful_admit_m;
  }
  return refused;
}

}  // namespace

bool Doubtful(const MarkerObservation& m, const LegFitOptions& options) {
  return std::isfinite(m.confidence) && m.confidence < options.doubtful_confidence;
}

LegFitResult FitLeg(const DhChain& chain, const LegObservations& obs,
                    const LegFitOptions& options) {
  options.Check();
  const int n = static_cast<int>(obs.time_s.size());
  const bool frames_ok =
      std::all_of(obs.markers.begin(), obs.markers.end(),
                  [&](const MarkerObservation& m) { return m.frame >= 0 && m.frame < n; });
  // Bad input, too short a trial, or nothing to screen: FitScreened says what is wrong.
  if ((!options.reject_gross_errors && !options.check_doubtful_points) || n < 5 || !frames_ok)
    return FitScreened(chain, obs, options);
  std::vector<bool> gross = options.reject_gross_errors
                                ? GrossErrorsInTime(obs.markers, n, options.huber_m)
                                : std::vector<bool>(obs.markers.size(), false);
  // Doubtful points are vetted against the fit on the others (after the screen in time, so a
  // gross error among the confident points does not bend that fit).
  std::vector<bool> refused(obs.markers.size(), false);
  if (options.check_doubtful_points) {
    LegObservations timely = obs;
    timely.markers.clear();
    std::vector<int> timely_index;
    for (std::size_t i = 0; i < obs.markers.size(); ++i) {
      if (!gross[i])
        timely.markers.push_back(obs.markers[i]), timely_index.push_back(static_cast<int>(i));
    }
    if (!timely.markers.empty()) {
      const std::vector<bool> r = RefusedDoubtful(chain, timely, options);
      for (std::size_t k = 0; k < r.size(); ++k) {
        if (r[k]) refused[timely_index[k]] = true, gross[timely_index[k]] = true;
      }
    }
  }
  LegObservations screened = obs;
  screened.markers.clear();
  std::vector<int> index;  // screened marker → obs marker
  for (std::size_t i = 0; i < obs.markers.size(); ++i) {
    if (!gross[i]) screened.markers.push_back(obs.markers[i]), index.push_back(static_cast<int>(i));
  }
  if (screened.markers.empty()) return FitScreened(chain, obs, options);
  LegFitResult result = FitScreened(chain, screened, options);
  // Rejected markers and frames, in the caller's indices.
  std::vector<int> rejected;
  for (int i : result.rejected_markers) rejected.push_back(index[i]);
  std::vector<int> frames = result.high_residual_frames;
  for (std::size_t i = 0; i < obs.markers.size(); ++i) {
    if (!gross[i]) continue;
    rejected.push_back(static_cast<int>(i));
    frames.push_back(obs.markers[i].frame);
  }
  for (std::size_t i = 0; i < obs.markers.size(); ++i) {
    if (refused[i]) result.refused_doubtful_markers.push_back(static_cast<int>(i));
  }
  std::sort(rejected.begin(), rejected.end());
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  result.rejected_markers = rejected;
  result.high_residual_frames = frames;
  return result;
}

}  // namespace gaitkit
