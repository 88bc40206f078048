#pragma once

// The exact diagonal of a least-squares problem's covariance (JᵀJ)⁻¹ for the leg fit's block
// structure, in time linear in the number of frames. The trial fit's unknowns are per-frame
// blocks (angles, hip) that the priors couple only to a few neighbouring frames, plus a small
// border shared by all frames (the link lengths). With the per-frame blocks in time order,
// JᵀJ is a band matrix with a dense border: a band Cholesky factor has no fill outside the
// band, the border is eliminated through its 3×3 Schur complement, and the band entries of
// the inverse come from the factor by Takahashi's recurrence. This replaces
// ceres::Covariance's sparse QR with all the per-frame blocks requested, which costs about a
// second per 1000 frames; the answer is the same (to rounding: JᵀJ squares the Jacobian's
// condition number, which for this problem stays far from double precision's limit).

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <vector>

namespace gaitkit {

struct BandedCovariance {
  // Variances of every coordinate of every band block, in the order given (tangent
  // coordinates), then of the border blocks' tangent coordinates.
  std::vector<double> band_variance, border_variance;
  int bandwidth = 0;  // of JᵀJ, in coordinates
};

// `band_blocks`: the per-frame parameter blocks in time order (no constant blocks); `border`:
// blocks coupled to all frames (may be empty). Every other block of `problem` is held
// constant. Returns false when JᵀJ is not positive definite to working precision (a
// direction no residual determines): the caller then has no covariance from this route.
bool ComputeBandedCovariance(ceres::Problem* problem, const std::vector<double*>& band_blocks,
                             const std::vector<double*>& border, BandedCovariance* out);

}  // namespace gaitkit
