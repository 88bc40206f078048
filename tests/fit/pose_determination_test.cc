// Which of a frame's joint angles its own observations determine (fit/pose_determination.h),
// case by case on the dove's chain, and FitLeg's `bridged` / `angle_bridged` built from it
// (issue 12: "bridged" means the prior set the pose, not "a marker was missing").

#include "gaitkit/fit/pose_determination.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "gaitkit/fit/leg_fit.h"
#include "gaitkit/synth/synthetic_gait.h"
#include "test_chains.h"

namespace gaitkit {
namespace {

constexpr double kSigmaM = 0.5e-3;  // LegFitOptions' default marker sigma

struct PoseCase {
  DhChain chain = testing::DoveChain();
  PlanarLeg leg = PlanarLeg::FromChain(chain);
  PlanarLegFrames frames = PlanarLegFrames::FromChain(chain);
  Eigen::Vector3d lengths{0.0438, 0.0617, 0.0329};
  // A walking pose: the knee bent by 69°, the ankle by 86° (far from a straight, singular leg).
  Eigen::Vector3d q{-1.9, 1.2, -1.5};

  PoseDetermination With(std::vector<PoseObservation> obs) const {
    return DeterminePose(leg, frames, lengths, q, obs);
  }
};

PoseObservation Marker(int chain_frame, Eigen::Vector2d offset = Eigen::Vector2d::Zero()) {
  return {chain_frame, offset, kSigmaM, 0.0};
}
PoseObservation Tag(int chain_frame) { return {chain_frame, Eigen::Vector2d::Zero(), 0.0, 0.02}; }

// Chain frames of DoveChain: 2 the hip (femur), 3 the knee (tibiotarsus), 4 the ankle
// (tarsometatarsus), 5 the foot.
TEST(PoseDeterminationTest, AllFourJointMarkersDetermineEverything) {
  const PoseCase c;
  const PoseDetermination d = c.With({Marker(2), Marker(3), Marker(4), Marker(5)});
  EXPECT_TRUE(d.Determined());
  // Each angle to about √2·σ/ℓ of its shortest segment: 0.5 mm on 32.9 mm is 1.2°; the
  // relative angles add two segments' errors, so below 3° and above 0.1°.
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(d.angle_sd_rad[j], 3 * M_PI / 180) << j;
    EXPECT_GT(d.angle_sd_rad[j], 0.1 * M_PI / 180) << j;
  }
  EXPECT_LT(d.hip_sd_m, 2 * kSigmaM);
}

TEST(PoseDeterminationTest, MissingFootLeavesOnlyTheAnkleBridged) {
  const PoseCase c;
  const PoseDetermination d = c.With({Marker(2), Marker(3), Marker(4)});
  EXPECT_TRUE(d.angle_determined[0]);
  EXPECT_TRUE(d.angle_determined[1]);
  EXPECT_FALSE(d.angle_determined[2]);  // nothing on the tarsometatarsus beyond the ankle
  EXPECT_TRUE(d.hip_determined);
  EXPECT_FALSE(d.Determined());
}

TEST(PoseDeterminationTest, MissingKneeIsFixedByTheOtherThreeOnABentLeg) {
  const PoseCase c;
  // The knee lies where the femur's circle about the hip meets the tibiotarsus' circle about
  // the ankle: one point locally (the other intersection is the knee bent backwards).
  EXPECT_TRUE(c.With({Marker(2), Marker(4), Marker(5)}).Determined());
  // ... but not once the leg is nearly straight: the two circles touch and the knee can slide
  // along their common tangent.
  PoseCase straight = c;
  straight.q[1] = 0.002;
  const PoseDetermination s = straight.With({Marker(2), Marker(4), Marker(5)});
  EXPECT_FALSE(s.angle_determined[0]);
  EXPECT_FALSE(s.angle_determined[1]);
}

TEST(PoseDeterminationTest, HipAndFootAloneLeaveTheChainFree) {
  const PoseCase c;
  const PoseDetermination d = c.With({Marker(2), Marker(5)});
  EXPECT_FALSE(d.angle_determined[0]);
  EXPECT_FALSE(d.angle_determined[1]);
  EXPECT_FALSE(d.angle_determined[2]);
  EXPECT_TRUE(d.hip_determined);
  // A tag on the tarsometatarsus fixes its direction, hence the ankle (foot minus the
  // segment), and the knee as above: everything.
  EXPECT_TRUE(c.With({Marker(2), Marker(5), Tag(4)}).Determined());
}

TEST(PoseDeterminationTest, WithoutTheHipTheFemurAndKneeAngleAreFree) {
  const PoseCase c;
  // The tibiotarsus and tarsometatarsus are fixed in direction, but the hip may turn about
  // the knee: θ2 and the relative knee angle θ3 are the prior's.
  const PoseDetermination d = c.With({Marker(3), Marker(4), Marker(5)});
  EXPECT_FALSE(d.angle_determined[0]);
  EXPECT_FALSE(d.angle_determined[1]);
  EXPECT_TRUE(d.angle_determined[2]);
  EXPECT_FALSE(d.hip_determined);
}

TEST(PoseDeterminationTest, MidSegmentMarkersStandInForJointMarkers) {
  const PoseCase c;
  const Eigen::Vector2d mid_tarsus(0.5 * c.lengths[2], 0.004);  // 4 mm off the segment's line
  // The ankle marker lost, the tarsometatarsus still carries two points (mid and foot).
  EXPECT_TRUE(c.With({Marker(2), Marker(3), Marker(4, mid_tarsus), Marker(5)}).Determined());
  // The foot lost, the mid-segment marker alone still turns the segment about the ankle.
  EXPECT_TRUE(c.With({Marker(2), Marker(3), Marker(4), Marker(4, mid_tarsus)}).Determined());
}

// FitLeg: one leg of the dove's slow walk at 60 fps, markers on the four joints and one in the
// middle of the tibiotarsus, 0.2 mm noise; frames 40-45 lose the foot marker, frames 80-85
// the mid-segment marker.
TEST(PoseDeterminationTest, FitLegBridgesOnlyWhatTheMissingMarkersFixed) {
  const DhChain chain = testing::DoveChain();
  PostureSpec posture;
  posture.hip_height_m = 0.72 * (0.0438 + 0.0617 + 0.0329);
  const SyntheticGait gait(chain, GaitParameters{0.182, 2.27, 0.65}, posture);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.2e-3);
  const Eigen::Vector2d mid_tibio(0.5 * 0.0617, 0.003);
  LegObservations obs;
  obs.leg = "left";
  const int frames = 120;
  for (int k = 0; k < frames; ++k) {
    const double t = k / 60.0;
    obs.time_s.push_back(t);
    const auto poses = ForwardKinematics(chain, Eigen::VectorXd(gait.JointAnglesAt(0, t)));
    auto add = [&](int f, const Eigen::Vector2d& offset) {
      MarkerObservation m;
      m.frame = k, m.chain_frame = f, m.offset_m = offset;
      const Eigen::Vector3d p = poses[f] * Eigen::Vector3d(offset.x(), offset.y(), 0);
      m.position_m = gait.HipAt(t) + p.head<2>() + Eigen::Vector2d(noise(rng), noise(rng));
      obs.markers.push_back(m);
    };
    for (int f : {2, 3, 4}) add(f, Eigen::Vector2d::Zero());
    if (k < 40 || k > 45) add(5, Eigen::Vector2d::Zero());
    if (k < 80 || k > 85) add(3, mid_tibio);
  }
  const LegFitResult r = FitLeg(chain, obs, LegFitOptions{});
  ASSERT_EQ(r.bridged.size(), static_cast<std::size_t>(frames));
  ASSERT_EQ(r.angle_bridged.size(), static_cast<std::size_t>(frames));
  int bridged = 0;
  for (int k = 0; k < frames; ++k) {
    const bool foot_gap = k >= 40 && k <= 45;
    EXPECT_EQ(r.bridged[k], foot_gap) << k;
    EXPECT_FALSE(r.angle_bridged[k][0]) << k;
    EXPECT_FALSE(r.angle_bridged[k][1]) << k;
    EXPECT_EQ(r.angle_bridged[k][2], foot_gap) << k;
    bridged += r.bridged[k];
  }
  // The old rule (any marker missing) gave 12 frames; the mid-segment gap is not a bridge.
  EXPECT_EQ(bridged, 6);
}

}  // namespace
}  // namespace gaitkit
