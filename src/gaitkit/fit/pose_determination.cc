#include "gaitkit/fit/pose_determination.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace gaitkit {

namespace {

// The five unknowns of a frame, the hip in units of the leg's length so all five are
// comparable (radians, or leg lengths).
using Pose = Eigen::Matrix<double, 5, 1>;

// The observation's predicted value(s) at a pose: a marker's position (2) or a segment's
// angle (1).
Eigen::Vector2d Predict(const PlanarLeg& leg, const PlanarLegFrames& frames,
                        const Eigen::Vector3d& lengths_m, double leg_length_m, const Pose& x,
                        const PoseObservation& o) {
  const Eigen::Vector3d q = x.tail<3>();
  double px, py, angle;
  PlanarFrame(leg, frames, o.chain_frame, lengths_m.data(), q.data(), &px, &py, &angle);
  if (o.sigma_rad > 0) return Eigen::Vector2d(angle, 0);
  return leg_length_m * x.head<2>() + Eigen::Vector2d(px, py) +
         Eigen::Rotation2Dd(angle) * o.offset_m;
}

}  // namespace

PoseDetermination DeterminePose(const PlanarLeg& leg, const PlanarLegFrames& frames,
                                const Eigen::Vector3d& lengths_m, const Eigen::Vector3d& q_rad,
                                const std::vector<PoseObservation>& observations) {
  const double leg_length_m = std::max(lengths_m.sum(), 1e-6);
  Pose x;
  x << 0, 0, q_rad;
  // Information from the frame's observations (central differences of the predictions:
  // smooth trigonometric functions, so a 1e-6 step is exact to ~1e-10 relative), plus a
  // 10-unit regularisation so an unseen direction gets a finite, large SD.
  constexpr double kRegularisationSd = 10.0;
  Eigen::Matrix<double, 5, 5> info =
      Eigen::Matrix<double, 5, 5>::Identity() / (kRegularisationSd * kRegularisationSd);
  constexpr double h = 1e-6;
  for (const PoseObservation& o : observations) {
    const bool is_angle = o.sigma_rad > 0;
    const double sigma = is_angle ? o.sigma_rad : o.sigma_m;
    if (!(sigma > 0)) continue;
    Eigen::Matrix<double, 2, 5> j;
    for (int c = 0; c < 5; ++c) {
      Pose plus = x, minus = x;
      plus[c] += h, minus[c] -= h;
      j.col(c) = (Predict(leg, frames, lengths_m, leg_length_m, plus, o) -
                  Predict(leg, frames, lengths_m, leg_length_m, minus, o)) /
                 (2 * h * sigma);
    }
    if (is_angle) j.row(1).setZero();
    info += j.transpose() * j;
  }
  const Eigen::Matrix<double, 5, 5> cov = info.ldlt().solve(Eigen::Matrix<double, 5, 5>::Identity());
  PoseDetermination out;
  for (int a = 0; a < 3; ++a) {
    out.angle_sd_rad[a] = std::sqrt(std::max(0.0, cov(2 + a, 2 + a)));
    out.angle_determined[a] = out.angle_sd_rad[a] < kMaxDeterminedAngleSdRad;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> hip(cov.topLeftCorner<2, 2>());
  const double hip_sd_units = std::sqrt(std::max(0.0, hip.eigenvalues().maxCoeff()));
  out.hip_sd_m = hip_sd_units * leg_length_m;
  out.hip_determined = hip_sd_units < kMaxDeterminedAngleSdRad;
  return out;
}

}  // namespace gaitkit
