// Speed of the trial-level leg fit: one leg, 1000 frames at 60 fps of the dove's slow walk,
// four joint-centre markers with 0.3 mm noise, link lengths free (goal: <= 0.5 s), with and
// without the per-frame angle uncertainty.

#include <benchmark/benchmark.h>

#include <random>

#include "gaitkit/fit/leg_fit.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/synth/synthetic_gait.h"

namespace {

gaitkit::LegObservations Observations(const gaitkit::DhChain& chain, int frames) {
  const gaitkit::SyntheticGait gait(chain, gaitkit::GaitParameters{0.182, 2.27, 0.65},
                                    gaitkit::PostureSpec{});
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.3e-3);
  gaitkit::LegObservations obs;
  obs.leg = "left";
  for (int k = 0; k < frames; ++k) {
    const double t = k / 60.0;
    obs.time_s.push_back(t);
    const auto poses = gaitkit::ForwardKinematics(chain, gait.JointAnglesAt(0, t));
    for (int f = 2; f < chain.NumFrames(); ++f) {
      gaitkit::MarkerObservation m;
      m.frame = k;
      m.chain_frame = f;
      m.position_m = gait.HipAt(t) + poses[f].translation().head<2>() +
                     Eigen::Vector2d(noise(rng), noise(rng));
      obs.markers.push_back(m);
    }
  }
  return obs;
}

// state.range(1): 1 computes the per-frame angle sd (ceres::Covariance on every frame's
// angle block, as `gaitkit fit` does), 0 only the link lengths' sd.
void BM_FitOneLeg(benchmark::State& state) {
  const gaitkit::Subject dove = gaitkit::LoadSubject(gaitkit::DefaultDoveSubjectPath());
  const gaitkit::LegObservations obs = Observations(dove.chain, static_cast<int>(state.range(0)));
  gaitkit::LegFitOptions options;
  options.compute_angle_sd = state.range(1) != 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gaitkit::FitLeg(dove.chain, obs, options));
  }
  state.counters["frames"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_FitOneLeg)
    ->Args({1000, 0})
    ->Args({1000, 1})
    ->ArgNames({"frames", "angle_sd"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
