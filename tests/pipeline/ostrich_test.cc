// A real-data check on motion someone else recorded: the averaged running stride of an ostrich
// (Rankin, Rubenson & Hutchinson 2016; ../shared/data/ostrich_rankin2016/). The OpenSim joint
// angles go through the model's joint frames (3D forward kinematics) to hip, knee, ankle and
// mtp centres, projected onto the sagittal plane, and then through gaitkit's fit, contact
// detection and energy model as if they were tracked markers. The force plate is the answer
// key for the contact timing.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numeric>

#include "gaitkit/dynamics/trial_energetics.h"
#include "gaitkit/pipeline/gait_tables.h"
#include "support/opensim_model.h"
#include "gaitkit/io/opensim_motion.h"
#include "support/ostrich_rankin2016.h"
#include "gaitkit/config/subject.h"
#include "gaitkit/pipeline/trial_energy.h"
#include "gaitkit/pipeline/trial_fit.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

std::string DataDir() { return std::string(GAITKIT_SHARED_DATA_DIR) + "/ostrich_rankin2016/"; }

// The files start with 7 rows before t = 0 that are not measurements: the angles there are a
// straight-line extrapolation (pelvis_tx steps by exactly 16.521 mm) and the left foot's force
// is held at one value (1705.4306 N). The recorded stride is t = 0 to 0.725 s.
OpenSimMotion FromTimeZero(const OpenSimMotion& m) {
  int first = 0;
  while (first < m.NumRows() && m.values(first, 0) < -1e-9) ++first;
  OpenSimMotion out = m;
  out.values = m.values.bottomRows(m.NumRows() - first);
  return out;
}

// Linear fit of y against t: the slope.
double Slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  const double mt = std::accumulate(t.begin(), t.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double num = 0, den = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    num += (t[i] - mt) * (y[i] - my);
    den += (t[i] - mt) * (t[i] - mt);
  }
  return num / den;
}

// Force-plate events: where the vertical force crosses the threshold, linearly interpolated
// between samples.
struct ForceEvents {
  std::vector<double> touchdown_s, liftoff_s;
};
ForceEvents ForcePlateEvents(const Eigen::VectorXd& time_s, const Eigen::VectorXd& force_n,
                             double threshold_n) {
  ForceEvents e;
  for (int k = 1; k < time_s.size(); ++k) {
    const bool was = force_n(k - 1) > threshold_n, is = force_n(k) > threshold_n;
    if (was == is) continue;
    const double w = (threshold_n - force_n(k - 1)) / (force_n(k) - force_n(k - 1));
    const double t = time_s(k - 1) + w * (time_s(k) - time_s(k - 1));
    (is ? e.touchdown_s : e.liftoff_s).push_back(t);
  }
  return e;
}

// Central differences (one-sided at the ends) of per-frame vectors.
template <typename V>
std::vector<V> Rate(const std::vector<V>& x, double dt) {
  const int n = static_cast<int>(x.size());
  std::vector<V> out(n);
  for (int k = 0; k < n; ++k) {
    const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
    out[k] = (x[b] - x[a]) / ((b - a) * dt);
  }
  return out;
}

class OstrichTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    subject_ =
        new Subject(LoadSubject(std::string(GAITKIT_SOURCE_DIR) + "/pipelines/ostrich.yaml"));
    motion_ = new OpenSimMotion(FromTimeZero(ReadOpenSimMotion(DataDir() + "Ostrich_Run.mot")));
    grf_ = new OpenSimMotion(FromTimeZero(ReadOpenSimMotion(DataDir() + "Ostrich_Run_GRF.mot")));
    const OpenSimModel model = Rankin2016OstrichModel();
    // Joint names in the .osim: the right knee is "knee", the left "knee_0".
    const std::vector<JointCentreMarker> markers = {
        {"hip_R", "right", "hip", "R_hip"},       {"knee_R", "right", "knee", "knee"},
        {"ankle_R", "right", "ankle", "R_ankle"}, {"foot_R", "right", "foot", "R_mtp"},
        {"hip_L", "left", "hip", "L_hip"},        {"knee_L", "left", "knee", "knee_0"},
        {"ankle_L", "left", "ankle", "L_ankle"},  {"foot_L", "left", "foot", "L_mtp"}};
    rows_ = new std::vector<MarkerRow>(SagittalJointMarkers(model, *motion_, markers));
    // One stride is enough for both the fit (146 frames) and the contacts (each foot has one
    // stance and one swing in it), so the cycle is not repeated.
    fit_ = new TrialFit(FitTrial(*subject_, *rows_, subject_->fit));
  }
  static void TearDownTestSuite() {
    delete fit_;
    delete rows_;
    delete grf_;
    delete motion_;
    delete subject_;
  }

  // Per leg (the subject's order: left, right), the projected length of each segment per frame.
  static std::vector<std::array<std::vector<double>, 3>> ProjectedLengths() {
    std::vector<std::array<std::vector<double>, 3>> out(2);
    const int frames = motion_->NumRows();
    for (int leg = 0; leg < 2; ++leg) {
      const std::string s = leg == 0 ? "_L" : "_R";
      const std::string names[4] = {"hip" + s, "knee" + s, "ankle" + s, "foot" + s};
      for (int f = 0; f < frames; ++f) {
        Eigen::Vector2d p[4] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
        for (const MarkerRow& r : *rows_) {
          if (r.frame != f) continue;
          for (int j = 0; j < 4; ++j) {
            if (r.marker == names[j]) p[j] = Eigen::Vector2d(r.x_mm, r.y_mm) * kMmToM;
          }
        }
        for (int k = 0; k < 3; ++k) out[leg][k].push_back((p[k + 1] - p[k]).norm());
      }
    }
    return out;
  }

  static Subject* subject_;
  static OpenSimMotion* motion_;
  static OpenSimMotion* grf_;
  static std::vector<MarkerRow>* rows_;
  static TrialFit* fit_;
};
Subject* OstrichTest::subject_ = nullptr;
OpenSimMotion* OstrichTest::motion_ = nullptr;
OpenSimMotion* OstrichTest::grf_ = nullptr;
std::vector<MarkerRow>* OstrichTest::rows_ = nullptr;
TrialFit* OstrichTest::fit_ = nullptr;

constexpr double kForceThresholdN = 20;
constexpr double kModelLengthsM[3] = {0.2400, 0.442, 0.426};  // osim:1763, 1928, 2093

TEST_F(OstrichTest, MtpRidesOnTheToesAboveTheGround) {
  // The brief's premise, checked on the data: the fitted chain end (the mtp joint) stays well
  // above the ground line y = 0 through stance, so a detector needing foot-floor contact would
  // never fire; the floor line learned from the stance minima sits there instead.
  ASSERT_EQ(fit_->legs.size(), 2u);
  for (std::size_t l = 0; l < 2; ++l) {
    // Contact detection on the fitted (unlevelled) mtp path, as the fit stage used to do it.
    const ContactEvents contacts =
        DetectContacts(fit_->time_s, fit_->legs[l].foot_m, subject_->contact);
    std::cout << fit_->legs[l].leg << ": floor line (mtp, lowest 10 %) " << contacts.floor_y_m
              << " m above the ground\n";
    EXPECT_GT(contacts.floor_y_m, 0.18);
    EXPECT_LT(contacts.floor_y_m, 0.26);
  }
}

TEST_F(OstrichTest, FittedLinkLengthsMatchTheModel) {
  const auto projected = ProjectedLengths();
  const char* names[3] = {"femur", "tibiotarsus", "tarsometatarsus"};
  for (int leg = 0; leg < 2; ++leg) {
    const LegFitResult& fit = fit_->legs[leg];
    ASSERT_TRUE(fit.converged) << fit.leg;
    for (int s = 0; s < 3; ++s) {
      const std::vector<double>& p = projected[leg][s];
      const double mean = std::accumulate(p.begin(), p.end(), 0.0) / p.size();
      const double lo = *std::min_element(p.begin(), p.end());
      const double hi = *std::max_element(p.begin(), p.end());
      const double fitted = fit.link_lengths_m[s];
      std::cout << fit.leg << " " << names[s] << ": fitted " << fitted * kMToMm
                << " mm; model (3D) " << kModelLengthsM[s] * kMToMm << " mm ("
                << 100 * (fitted / kModelLengthsM[s] - 1) << " %); sagittal projection "
                << lo * kMToMm << "-" << hi * kMToMm << " mm, mean " << mean * kMToMm << " mm ("
                << 100 * (mean / kModelLengthsM[s] - 1) << " % of 3D)\n";
      // The fit can only recover what the projection shows: a fixed link through a length that
      // varies over the stride lands near its mean. 2 % of the mean covers the spread's
      // asymmetry (the femur's projection spans 0.19-0.23 m).
      EXPECT_NEAR(fitted, mean, 0.02 * mean) << fit.leg << " " << names[s];
      EXPECT_GE(fitted, lo) << fit.leg << " " << names[s];
      EXPECT_LE(fitted, hi) << fit.leg << " " << names[s];
      // Against the model's 3D lengths: the projection can only shorten a segment. The
      // tibiotarsus and tarsometatarsus stay within 4 % of the sagittal plane (projections
      // 0.7-2.3 % short on average); the femur's knee offset has a 0.0543 m lateral part (13°
      // out of the plane) and hip abduction and rotation tilt it further, so its projection
      // averages 8.8 % (right) and 12.3 % (left) short. The bounds say that and no more.
      const double shortfall = s == 0 ? 0.15 : 0.04;
      EXPECT_LE(fitted, kModelLengthsM[s] * 1.01) << fit.leg << " " << names[s];
      EXPECT_GE(fitted, kModelLengthsM[s] * (1 - shortfall)) << fit.leg << " " << names[s];
    }
    // The joint centres themselves are reproduced to within the projection's length swing.
    std::cout << fit.leg << ": fit RMS " << fit.rms_m * kMToMm << " mm\n";
    EXPECT_LT(fit.rms_m, 0.015) << fit.leg;
  }
}

TEST_F(OstrichTest, ContactsMatchTheForcePlate) {
  const Eigen::VectorXd t = grf_->TimeS();
  // Which force column is which foot comes from the kinematics: at the first force's peak the
  // right mtp is the low one (0.22 m against the left's 0.52 m), so ground_force_* is the right
  // foot and 1_ground_force_* the left.
  const ForceEvents right = ForcePlateEvents(t, grf_->Column("ground_force_vy"), kForceThresholdN);
  const ForceEvents left = ForcePlateEvents(t, grf_->Column("1_ground_force_vy"), kForceThresholdN);
  {
    Eigen::Index peak;
    grf_->Column("ground_force_vy").maxCoeff(&peak);
    double right_y = 0, left_y = 0;
    for (const MarkerRow& r : *rows_) {
      if (r.frame != peak) continue;
      if (r.marker == "foot_R") right_y = r.y_mm;
      if (r.marker == "foot_L") left_y = r.y_mm;
    }
    ASSERT_LT(right_y + 200, left_y);
  }
  // The data's stride: the two feet carry one force curve half a stride apart.
  ASSERT_EQ(right.touchdown_s.size(), 1u);
  ASSERT_EQ(right.liftoff_s.size(), 1u);
  ASSERT_EQ(left.touchdown_s.size(), 1u);
  ASSERT_EQ(left.liftoff_s.size(), 1u);
  const double step_s = left.touchdown_s[0] - right.touchdown_s[0];
  EXPECT_NEAR(right.liftoff_s[0] - left.liftoff_s[0], step_s, 1e-6);
  const double stride_s = 2 * step_s;
  const double stance_s = right.liftoff_s[0] - right.touchdown_s[0];

  // The events every output of a run shows: the gait stage's, on the levelled foot paths.
  const GaitAnalysis staged = AnalyseTrialGait(*subject_, *rows_, *fit_);
  const ContactEvents& kin_left = staged.legs[0].contacts;
  const ContactEvents& kin_right = staged.legs[1].contacts;
  ASSERT_EQ(fit_->legs[0].leg, "left");
  std::cout << "force plate (> 20 N): right TD " << right.touchdown_s[0] << " LO "
            << right.liftoff_s[0] << ", left LO " << left.liftoff_s[0] << " TD "
            << left.touchdown_s[0] << " s\n";
  for (const auto* k : {&kin_right, &kin_left}) {
    std::cout << (k == &kin_right ? "right" : "left") << " kinematics:";
    for (double v : k->touchdown_s) std::cout << " TD " << v;
    for (double v : k->liftoff_s) std::cout << " LO " << v;
    std::cout << "\n";
  }
  // Each foot: one touchdown and one lift-off in this stride, each within 5 % of the stride
  // (36.5 ms, about 7 frames at 200 Hz) of the force plate's.
  const double tol_s = 0.05 * stride_s;
  ASSERT_EQ(kin_right.touchdown_s.size(), 1u);
  ASSERT_EQ(kin_right.liftoff_s.size(), 1u);
  ASSERT_EQ(kin_left.touchdown_s.size(), 1u);
  ASSERT_EQ(kin_left.liftoff_s.size(), 1u);
  EXPECT_NEAR(kin_right.touchdown_s[0], right.touchdown_s[0], tol_s);
  EXPECT_NEAR(kin_right.liftoff_s[0], right.liftoff_s[0], tol_s);
  EXPECT_NEAR(kin_left.touchdown_s[0], left.touchdown_s[0], tol_s);
  EXPECT_NEAR(kin_left.liftoff_s[0], left.liftoff_s[0], tol_s);

  // Stride time, duty factor and speed, measured against the data's. A stride runs from a
  // foot's touchdown to its next; this file holds one touchdown per foot, so the stride is two
  // steps (right TD to left TD, and right LO after left LO), which is exact for this averaged,
  // symmetric stride.
  const double kin_step_s = 0.5 * ((kin_left.touchdown_s[0] - kin_right.touchdown_s[0]) +
                                   (kin_right.liftoff_s[0] - kin_left.liftoff_s[0]));
  const double kin_stride_s = 2 * kin_step_s;
  const double kin_stance_right = kin_right.liftoff_s[0] - kin_right.touchdown_s[0];
  const double kin_stance_left = kin_left.liftoff_s[0] + kin_stride_s - kin_left.touchdown_s[0];
  const double kin_duty = 0.5 * (kin_stance_right + kin_stance_left) / kin_stride_s;
  const double duty = stance_s / stride_s;

  std::vector<double> time(fit_->time_s), hip_x, pelvis_x;
  for (std::size_t f = 0; f < time.size(); ++f) {
    hip_x.push_back(0.5 * (fit_->legs[0].hip_m[f].x() + fit_->legs[1].hip_m[f].x()));
  }
  const Eigen::VectorXd tx = motion_->Column("pelvis_tx");
  for (int r = 0; r < tx.size(); ++r) pelvis_x.push_back(tx(r));
  const double speed = Slope(time, hip_x), data_speed = Slope(time, pelvis_x);

  std::cout << "stride time: measured " << kin_stride_s << " s, data " << stride_s << " s\n"
            << "duty factor: measured " << kin_duty << " (right " << kin_stance_right / kin_stride_s
            << ", left " << kin_stance_left / kin_stride_s << "), data " << duty << "\n"
            << "speed: measured (fitted hips) " << speed << " m/s, data (pelvis_tx) " << data_speed
            << " m/s\n"
            << "stride length: measured " << speed * kin_stride_s << " m, data "
            << data_speed * stride_s << " m\n";
  // The stride is two steps, each the difference of two events known to 5 % of the stride, so
  // the event tolerance alone would allow 10 %; it is held to 5 %, the bound of one event.
  // The duty factor, a difference of two events over the stride, gets 0.05 (an eighth of its
  // value; the events alone would allow 0.1).
  EXPECT_NEAR(kin_stride_s, stride_s, 0.05 * stride_s);
  EXPECT_NEAR(kin_duty, duty, 0.05);
  // The hips and the pelvis origin move together; 1 % allows for pelvic yaw and roll, which
  // shift the hips' sagittal projections by a few mm over the stride.
  EXPECT_NEAR(speed, data_speed, 0.01 * data_speed);

  // The subject file's reference gait is the data's.
  const GaitParameters& g = subject_->Gait("run").parameters;
  EXPECT_NEAR(g.StrideDurationS(), stride_s, 1e-3);
  EXPECT_NEAR(g.duty_factor, duty, 1e-3);
  EXPECT_NEAR(*subject_->Gait("run").stated_velocity_m_s, data_speed, 1e-3);
  EXPECT_NEAR(g.stride_length_m, data_speed * stride_s, 1e-3);
}

TEST_F(OstrichTest, ContactTimingIsNotKnifeEdge) {
  // The thresholds were read off the kinematics (mtp height and speed), not tuned against the
  // force plate; the events must not hinge on their exact values. Heights ±20 % and speeds
  // ±10 % keep every event within 5 % of the stride. (Speeds -20 % do not: the left lift-off
  // is then found 41 ms early, 5.6 %, because that mtp speeds up gradually through 2.8-4 m/s.)
  const Eigen::VectorXd t = grf_->TimeS();
  const ForceEvents right = ForcePlateEvents(t, grf_->Column("ground_force_vy"), kForceThresholdN);
  const ForceEvents left = ForcePlateEvents(t, grf_->Column("1_ground_force_vy"), kForceThresholdN);
  const double tol_s = 0.05 * 2 * (left.touchdown_s[0] - right.touchdown_s[0]);
  std::vector<ContactOptions> variants;
  for (double f : {0.8, 1.2}) {
    ContactOptions o = subject_->contact;
    o.height_on_m *= f;
    o.height_off_m *= f;
    variants.push_back(o);
  }
  for (double f : {0.9, 1.1}) {
    ContactOptions o = subject_->contact;
    o.speed_on_m_s *= f;
    o.speed_off_m_s *= f;
    variants.push_back(o);
  }
  for (std::size_t v = 0; v < variants.size(); ++v) {
    for (int l = 0; l < 2; ++l) {
      const ContactEvents e = DetectContacts(fit_->time_s, fit_->legs[l].foot_m, variants[v]);
      const ForceEvents& force = l == 0 ? left : right;
      ASSERT_EQ(e.touchdown_s.size(), 1u) << "variant " << v << " " << fit_->legs[l].leg;
      ASSERT_EQ(e.liftoff_s.size(), 1u) << "variant " << v << " " << fit_->legs[l].leg;
      EXPECT_NEAR(e.touchdown_s[0], force.touchdown_s[0], tol_s) << "variant " << v;
      EXPECT_NEAR(e.liftoff_s[0], force.liftoff_s[0], tol_s) << "variant " << v;
    }
  }
}

TEST_F(OstrichTest, EnergyOfTheStride) {
  // The energy model over the fitted kinematics: one leg model with the two legs' mean fitted
  // lengths, joint rates and accelerations by central differences of the fitted angles (the
  // fit's jerk prior already keeps them smooth), and the hip's motion from the fitted hips.
  Subject s = *subject_;
  const char* names[3] = {"femur", "tibiotarsus", "tarsometatarsus"};
  for (int k = 0; k < 3; ++k) {
    s = WithLinkLength(s, names[k],
                       0.5 * (fit_->legs[0].link_lengths_m[k] + fit_->legs[1].link_lengths_m[k]));
  }
  const LegModel model = BuildLegModel(s, s.chain);
  const int n = static_cast<int>(fit_->time_s.size());
  const double dt = (fit_->time_s.back() - fit_->time_s.front()) / (n - 1);
  TrialMotion motion;
  motion.time_s = fit_->time_s;
  std::vector<Eigen::Vector2d> hip(n);
  for (int f = 0; f < n; ++f) hip[f] = 0.5 * (fit_->legs[0].hip_m[f] + fit_->legs[1].hip_m[f]);
  const auto hip_v = Rate(hip, dt), hip_a = Rate(hip_v, dt);
  for (int f = 0; f < n; ++f) {
    motion.base.push_back(BaseMotion::Planar(hip[f], 0, hip_v[f], 0, hip_a[f], 0));
  }
  for (const LegFitResult& leg : fit_->legs) {
    std::vector<Eigen::VectorXd> q;
    for (const Eigen::Vector3d& v : leg.q) q.push_back(v);
    motion.q.push_back(q);
    motion.qd.push_back(Rate(q, dt));
    motion.qdd.push_back(Rate(motion.qd.back(), dt));
  }
  const TrialEnergetics e = ComputeTrialEnergetics(model, motion);
  // A hand estimate to compare with: the whole 77.5 kg (the model less the toes) moving at
  // the running speed carries ½·m·v² ≈ ½ · 77.5 · 3.46² ≈ 464 J, and the swinging leg adds
  // some tens of J (its mass moves up to twice as fast). The mean kinetic energy must sit in
  // that band: above the translation alone, below it plus one leg at twice the speed
  // (½ · 14.2 · (2 · 3.46)² ≈ 340 J).
  const double v = subject_->Gait("run").stated_velocity_m_s.value();
  double mass = 0;
  for (const SegmentSpec& seg : s.segments) mass += seg.frame == 0 ? seg.mass_kg : 2 * seg.mass_kg;
  const double translation_j = 0.5 * mass * v * v;
  std::cout << "mean kinetic energy " << e.mean_kinetic_j << " J (translation alone "
            << translation_j << " J); positive work " << e.positive_work_j << " J over "
            << e.duration_s << " s, " << e.MechanicalPowerW() << " W\n";
  EXPECT_GT(e.mean_kinetic_j, translation_j);
  EXPECT_LT(e.mean_kinetic_j, translation_j + 340);

  // The pipeline's own energy stage (what `gaitkit run --markers` does): each leg's fitted
  // lengths, the subject's Savitzky-Golay smoother (12 Hz at 200 fps), eq. 9 with the
  // measured stance time. Its mean kinetic energy agrees with the central differences above
  // within 1 % (the smoother only trims what the fit's jerk prior left), and the clip holds no
  // whole stride, so the mechanical power is over the clip, as the warning says.
  // The first estimate on the fitted (unlevelled) foot path, as the fit stage used to keep it.
  const ContactEvents right =
      DetectContacts(fit_->time_s, fit_->legs[1].foot_m, subject_->contact);
  ASSERT_EQ(right.touchdown_s.size(), 1u);
  ASSERT_EQ(right.liftoff_s.size(), 1u);
  const double stance_s = right.liftoff_s[0] - right.touchdown_s[0];
  const TrialFit& fit = *fit_;
  const GaitAnalysis gait = AnalyseTrialGait(*subject_, *rows_, fit);
  const TrialEnergy pipeline = ComputeTrialEnergy(*subject_, fit, gait.hip_m, {}, stance_s);
  std::cout << "pipeline energy: mean kinetic " << pipeline.mean_kinetic_j << " J, "
            << pipeline.mechanical_power_w << " W, contact " << stance_s << " s, metabolic "
            << pipeline.metabolic_power_w << " W, efficiency " << pipeline.efficiency_percent
            << " %, smoother " << pipeline.smoother_window << " frames ("
            << pipeline.smoother_cutoff_hz << " Hz)\n";
  EXPECT_NEAR(pipeline.mean_kinetic_j, e.mean_kinetic_j, 0.01 * e.mean_kinetic_j);
  EXPECT_NEAR(pipeline.metabolic_power_w,
              subject_->cost_coefficient_j_per_n * subject_->WeightN() / stance_s, 1e-9);
  EXPECT_THAT(::testing::PrintToString(pipeline.warnings), ::testing::HasSubstr("no whole stride"));
}

}  // namespace
}  // namespace gaitkit
