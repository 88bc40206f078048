// Speed of the per-frame mathematics: forward kinematics and the Newton-Euler recursion of one
// dove leg (goal: FK + inverse dynamics <= 1 µs per frame), and the energy bookkeeping.

#include <benchmark/benchmark.h>

#include "gaitkit/dynamics/energy.h"
#include "gaitkit/dynamics/newton_euler.h"
#include "gaitkit/config/subject.h"

namespace {

const gaitkit::LegModel& DoveModel() {
  static const gaitkit::Subject dove = gaitkit::LoadSubject(gaitkit::DefaultDoveSubjectPath());
  static const gaitkit::LegModel model = gaitkit::BuildLegModel(dove, dove.chain);
  return model;
}

// A frame's worth of inputs that changes from call to call, so nothing is hoisted.
struct Frame {
  Eigen::VectorXd q = Eigen::Vector3d(-1.9, -1.2, 1.1);
  Eigen::VectorXd qd = Eigen::Vector3d(3.0, -4.0, 5.0);
  Eigen::VectorXd qdd = Eigen::Vector3d(50.0, -60.0, 70.0);
  gaitkit::BaseMotion base =
      gaitkit::BaseMotion::Planar({0.0, 0.1}, 0.05, {0.414, 0.01}, 0.2, {0.1, -0.3}, 1.0);
  void Advance() {
    q.array() += 1e-3;
    base.world_from_base.translation().x() += 0.414 / 60;
  }
};

void BM_ForwardKinematics(benchmark::State& state) {
  const gaitkit::LegModel& model = DoveModel();
  Frame frame;
  std::vector<Eigen::Isometry3d> frames;
  for (auto _ : state) {
    gaitkit::ForwardKinematics(model.chain, frame.q.data(), &frames);
    benchmark::DoNotOptimize(frames.back());
    frame.Advance();
  }
}
BENCHMARK(BM_ForwardKinematics);

// InverseDynamics computes the frames (FK) in its outward pass, so this is FK + NE.
void BM_FkPlusNewtonEuler(benchmark::State& state) {
  const gaitkit::LegModel& model = DoveModel();
  gaitkit::LegData data(model);
  Frame frame;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        gaitkit::InverseDynamics(model, frame.base, frame.q, frame.qd, frame.qdd, &data));
    frame.Advance();
  }
}
BENCHMARK(BM_FkPlusNewtonEuler);

void BM_FkNewtonEulerAndEnergy(benchmark::State& state) {
  const gaitkit::LegModel& model = DoveModel();
  gaitkit::LegData data(model);
  Frame frame;
  for (auto _ : state) {
    gaitkit::InverseDynamics(model, frame.base, frame.q, frame.qd, frame.qdd, &data);
    benchmark::DoNotOptimize(gaitkit::LegEnergies(model, frame.base, data));
    frame.Advance();
  }
}
BENCHMARK(BM_FkNewtonEulerAndEnergy);

}  // namespace

BENCHMARK_MAIN();
