#include "gaitkit/report/source_paper.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <utility>

#include "gaitkit/dynamics/body_inertia.h"
#include "gaitkit/dynamics/metabolic.h"
#include "gaitkit/dynamics/trial_energetics.h"
#include "gaitkit/geometry/workspace.h"
#include "gaitkit/synth/synthetic_gait.h"
#include "gaitkit/synth/synthetic_motion.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/number_format.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

// ---- The paper's inputs, transcribed (Tables 1-6, §2.1, §4.3, §4.4). ----------------------

struct Table1Test {
  double step_length_mm, step_frequency_hz, step_velocity_mm_s, mass_g;
};
constexpr std::array<Table1Test, 4> kTable1 = {
    {{215, 2.77, 596, 233}, {182, 2.27, 414, 233}, {274, 2.5, 685, 245}, {235, 2.4, 655, 250}}};

struct Table4Test {
  double mass_kg, area_m2, volume_m3, density_kg_m3;
};
constexpr std::array<Table4Test, 4> kTable4 = {{{0.31, 0.041616, 0.000332, 931.1322},
                                                {0.31, 0.041616, 0.000416, 744.9058},
                                                {0.31, 0.041616, 0.000522, 595.9246},
                                                {0.31, 0.041616, 0.000416, 744.9058}}};
constexpr double kTable4MeanDensity = 754.22;  // §3.1 text

// Table 5 (Fujita, 40 doves, 113 steps).
constexpr double kFujitaStepLengthMm = 237.6, kFujitaStepFrequencyHz = 2.593,
                 kFujitaStepVelocityMmS = 628.5;
// Table 6 masses and the difference stated in §3.2.
constexpr double kFujitaMassG = 347.9, kOurTable6MassG = 270, kTable6DifferenceG = 77.9;
// Table 3, the four doves weighed.
constexpr std::array<double, 4> kTable3MassG = {250, 270, 310, 368};

// §2.1 / Figure 4: support 60 % of the cycle, 40 % single and 20 % double.
constexpr double kFigure4SupportFraction = 0.60, kFigure4SinglePercent = 40,
                 kFigure4DoublePercent = 20;
// §4.2: "oriented 43 degrees".
constexpr double kTheta1TextDeg = 43;

// §4.1 workspace: end point along the movement line and height above the floor, mm.
struct PaperWorkspace {
  double x_min_mm, x_max_mm, height_mm;
};
constexpr PaperWorkspace kSlowWorkspace = {-55.6, 102, 75};
constexpr PaperWorkspace kModerateWorkspace = {-57, 90, 76.7};

// §4.3-4.4 results, each also the input of the next step.
struct PaperWalkResults {
  double kinetic_energy_mj, power_mw, contact_time_s, metabolic_w, efficiency_percent;
};
constexpr PaperWalkResults kSlowResults = {89, 232, 0.287, 2.34, 9.9};
constexpr PaperWalkResults kModerateResults = {129.5, 295, 0.231, 2.92, 10.10};

// A relative difference above this is more than the rounding of the printed inputs explains
// (the paper prints 3-4 significant digits, so rounding moves a product by at most ~0.3 %).
constexpr double kRoundingTolerance = 0.005;

class Rows {
 public:
  PaperRow& Add(std::string quantity, std::optional<double> paper, std::optional<double> computed,
                std::string unit, std::string source, std::string note) {
    PaperRow row{std::move(quantity), paper,          computed, std::move(unit),
                 std::move(source),   std::move(note)};
    const std::optional<double> rel = row.RelativeDifference();
    row.inconsistent = rel && std::abs(*rel) > kRoundingTolerance;
    rows_.push_back(std::move(row));
    return rows_.back();
  }
  std::vector<PaperRow> Take() { return std::move(rows_); }

 private:
  std::vector<PaperRow> rows_;
};

void AddTable1(Rows* rows) {
  for (std::size_t i = 0; i < kTable1.size(); ++i) {
    const Table1Test& t = kTable1[i];
    const double v = t.step_length_mm * t.step_frequency_hz;
    const std::string test = "test" + std::to_string(i + 1);
    std::string note = FormatFixed(t.step_length_mm, 0) + " mm × " + FormatFixed(t.step_frequency_hz, 2) + " Hz";
    if (std::abs(v - t.step_velocity_mm_s) / t.step_velocity_mm_s > kRoundingTolerance) {
      note += " = " + FormatFixed(v, 1) + " mm/s; the printed " + FormatFixed(t.step_velocity_mm_s, 0) +
              " would need " + FormatFixed(t.step_velocity_mm_s / t.step_frequency_hz, 1) + " mm or " +
              FormatFixed(t.step_velocity_mm_s / t.step_length_mm, 3) + " Hz";
    } else {
      note += ": follows within rounding";
    }
    rows->Add("table1." + test + ".step_velocity_mm_s", t.step_velocity_mm_s, v, "mm/s",
              "Table 1, " + test, note);
  }
}

void AddTable4(Rows* rows, const Subject& dove) {
  std::array<double, 4> density{};
  for (std::size_t i = 0; i < kTable4.size(); ++i) {
    const Table4Test& t = kTable4[i];
    density[i] = t.mass_kg / t.volume_m3;
    // The printed densities follow from volume = area × water rise; recover that rise.
    const double rise_mm = t.mass_kg / (t.density_kg_m3 * t.area_m2) * kMToMm;
    const double exact_volume = t.area_m2 * rise_mm * kMmToM;
    rows->Add("table4.test" + std::to_string(i + 1) + ".density_kg_m3", t.density_kg_m3, density[i],
              "kg/m³", "Table 4, test " + std::to_string(i + 1),
              "mass ÷ printed volume; the printed density is mass ÷ (area × " + FormatFixed(rise_mm, 3) +
                  " mm water rise) = mass ÷ " + FormatFixed(exact_volume, 8) + " m³, so the volume " +
                  (std::abs(exact_volume - t.volume_m3) > 5e-7 ? "column is misprinted here"
                                                               : "column is rounded"));
  }
  const double mean = std::accumulate(density.begin(), density.end(), 0.0) / density.size();
  rows->Add("table4.mean_density_kg_m3", kTable4MeanDensity, mean, "kg/m³", "Table 4, §3.1",
            "mean of the four mass ÷ volume densities");

  // Table 7 says its density comes from Table 4. Try the statistics one could have taken.
  double total_volume = 0;
  for (const Table4Test& t : kTable4) total_volume += t.volume_m3;
  const double pooled = kTable4.size() * kTable4[0].mass_kg / total_volume;
  const double table7_density = dove.density_kg_m3.value_or(0);
  bool some_subset_matches = false;
  for (unsigned mask = 1; mask < 16; ++mask) {
    double sum = 0;
    int n = 0;
    for (int i = 0; i < 4; ++i) {
      if (mask & (1u << i)) sum += kTable4[i].density_kg_m3, ++n;
    }
    some_subset_matches |= std::abs(sum / n - table7_density) < 0.001 * table7_density;
  }
  rows->Add(
      "table7.density_kg_m3", table7_density, mean, "kg/m³", "Table 7 (cites Table 4)",
      "Table 4 gives a mean of " + FormatFixed(mean, 2) + " and a pooled mass ÷ volume of " +
          FormatFixed(pooled, 1) +
          (some_subset_matches ? "; a subset of tests gives the value"
                               : "; no subset of its tests averages to " + FormatFixed(table7_density, 2)));
}

void AddTables5And6(Rows* rows, const Subject& dove) {
  const double fujita_v = kFujitaStepLengthMm * kFujitaStepFrequencyHz;
  rows->Add("table5.fujita.step_velocity_mm_s", kFujitaStepVelocityMmS, fujita_v, "mm/s",
            "Table 5, Fujita",
            "237.6 mm × 2.593 Hz; the printed 628.5 would need " +
                FormatFixed(kFujitaStepVelocityMmS / kFujitaStepFrequencyHz, 1) + " mm or " +
                FormatFixed(kFujitaStepVelocityMmS / kFujitaStepLengthMm, 3) + " Hz");
  const Table1Test& t3 = kTable1[2];
  rows->Add("table5.test3.step_velocity_mm_s", t3.step_velocity_mm_s,
            t3.step_length_mm * t3.step_frequency_hz, "mm/s", "Table 5, Test 3 of Table 1",
            "274 mm × 2.5 Hz");
  const double difference = kFujitaMassG - kOurTable6MassG;
  rows->Add("table6.mass_difference_g", kTable6DifferenceG, difference, "g", "Table 6, §3.2",
            "347.9 g − 270 g; 270 g is Bird 2 of Table 3, while the model uses " +
                FormatFixed(dove.mass_kg * kKgToG, 0) + " g (a difference of " +
                FormatFixed(kFujitaMassG - dove.mass_kg * kKgToG, 1) + " g); Table 3's mean is " +
                FormatFixed(std::accumulate(kTable3MassG.begin(), kTable3MassG.end(), 0.0) / 4, 1) + " g");
}

void AddWalk(Rows* rows, const Subject& dove, const std::string& walk,
             const PaperWalkResults& paper, const PaperWorkspace& workspace) {
  const GaitSpec& gait = dove.Gait(walk);
  const GaitParameters& p = gait.parameters;
  const std::string other = walk == "slow" ? "moderate" : "slow";
  const GaitParameters& q = dove.Gait(other).parameters;

  // Table 7: velocity and contact time.
  const double v_mm_s = p.VelocityMS() * kMToMm;
  rows->Add(
      walk + ".step_velocity_mm_s",
      gait.stated_velocity_m_s ? std::optional(*gait.stated_velocity_m_s * kMToMm) : std::nullopt,
      v_mm_s, "mm/s", "Table 7, " + gait.source,
      FormatFixed(p.stride_length_m * kMToMm, 1) + " mm × " + FormatFixed(p.stride_frequency_hz, 2) + " Hz");
  rows->Add(walk + ".contact_time_s", paper.contact_time_s, p.ContactTimeS(), "s", "§4.4",
            FormatFixed(p.duty_factor * 100, 0) + " % of a " + FormatFixed(p.StrideDurationS(), 4) +
                " s stride; rounds to " + FormatFixed(p.ContactTimeS(), 3) + " s");

  // §4.1 workspace and §4.3 kinetic energy need Cracraft's joint-angle series, which the paper
  // does not give; gaitkit's synthetic gait with the Table 7 parameters stands in for it.
  const SyntheticGait synthetic(dove.chain, p, PostureSpec{});
  std::vector<double> times;
  const int samples = 600;  // one stride
  for (int i = 0; i < samples; ++i) times.push_back(p.StrideDurationS() * i / samples);
  std::vector<Eigen::VectorXd> q_series;
  for (double t : times) q_series.push_back(synthetic.JointAnglesAt(0, t));
  const Workspace ws = TrajectoryWorkspace(dove.chain, q_series);
  const std::string stand_in = "on gaitkit's synthetic Table 7 gait (hip " +
                               FormatFixed(synthetic.HipHeightM() * kMToMm, 1) +
                               " mm high, default posture), standing in for Cracraft's angle "
                               "series, which the paper does not give";
  rows->Add(walk + ".workspace_x_min_mm", workspace.x_min_mm, ws.x_min_m * kMToMm, "mm", "§4.1",
            "foot relative to the hip along the movement line, " + stand_in)
      .inconsistent = false;
  rows->Add(walk + ".workspace_x_max_mm", workspace.x_max_mm, ws.x_max_m * kMToMm, "mm", "§4.1",
            "the synthetic foot sweeps symmetrically about the hip; the paper's range is offset "
            "forward, so its origin is not under the hip")
      .inconsistent = false;
  rows->Add(walk + ".workspace_height_mm", workspace.height_mm, ws.Height() * kMToMm, "mm", "§4.1",
            "rise of the foot above its lowest point, " + stand_in + " (swing clearance " +
                FormatFixed(PostureSpec{}.clearance_m * kMToMm, 0) + " mm)")
      .inconsistent = false;
  const double extent = workspace.x_max_mm - workspace.x_min_mm;
  const double sweep_mm = p.StanceSweepM() * kMToMm;
  rows->Add(walk + ".workspace_x_extent_mm", extent, ws.XExtent() * kMToMm, "mm", "§4.1",
            "a planted foot sweeps duty × stride = " + FormatFixed(sweep_mm, 1) +
                " mm back relative to the hip, the least extent possible; the paper's " +
                FormatFixed(extent, 1) + " mm needs the swing foot to overshoot that by " +
                FormatFixed(extent - sweep_mm, 1) + " mm")
      .inconsistent = false;
  const LegModel model = BuildLegModel(dove, dove.chain);
  const TrialEnergetics energetics =
      ComputeTrialEnergetics(model, SampleSyntheticMotion(synthetic, times));
  double legs_kinetic = 0;
  for (const FrameEnergetics& f : energetics.frames) {
    legs_kinetic += (f.total_kinetic_j - f.trunk.Kinetic()) / energetics.frames.size();
  }
  rows->Add(walk + ".kinetic_energy_mj", paper.kinetic_energy_mj,
            energetics.mean_kinetic_j * kJToMj, "mJ", "§4.3",
            "mean over a stride of trunk + both legs " + stand_in + "; the legs alone carry " +
                FormatFixed(legs_kinetic * kJToMj, 2) + " mJ and the trunk ½mv² at " +
                FormatFixed(p.VelocityMS() * kMToMm, 0) + " mm/s is " +
                FormatFixed(0.5 * model.bodies[0].mass_kg * p.VelocityMS() * p.VelocityMS() * kJToMj, 1) +
                " mJ: the paper's " + FormatFixed(paper.kinetic_energy_mj, 1) +
                " mJ is not a mean kinetic energy of this model (perhaps a sum over its samples)")
      .inconsistent = false;

  // §4.3: kinetic energy (missing input) and power = energy over the stride duration.
  const double power_mw = paper.kinetic_energy_mj * p.stride_frequency_hz;
  const double swapped_mw = paper.kinetic_energy_mj * q.stride_frequency_hz;
  rows->Add(walk + ".mechanical_power_mw", paper.power_mw, power_mw, "mW", "§4.3",
            "the paper's " + FormatFixed(paper.kinetic_energy_mj, 1) + " mJ ÷ its " +
                FormatFixed(p.StrideDurationS(), 4) + " s stride; the printed value is " +
                FormatFixed(paper.kinetic_energy_mj, 1) + " mJ ÷ " +
                FormatFixed(paper.kinetic_energy_mj / paper.power_mw, 4) + " s, near the " + other +
                " stride (" + FormatFixed(q.StrideDurationS(), 4) + " s gives " + FormatFixed(swapped_mw, 1) +
                " mW): the two walks' durations look swapped");

  // §4.4: metabolic power by eq. 9 with the paper's contact time, then the efficiency.
  const double weight_n = dove.WeightN();
  const double metabolic_w =
      MetabolicPowerW(dove.cost_coefficient_j_per_n, weight_n, paper.contact_time_s);
  const double implied_cw = paper.metabolic_w * paper.contact_time_s;
  rows->Add(walk + ".metabolic_power_w", paper.metabolic_w, metabolic_w, "W", "§4.4, eq. 9",
            "c·W_b/t_c = " + FormatFixed(dove.cost_coefficient_j_per_n, 3) + " J/N × " + FormatFixed(weight_n, 4) +
                " N ÷ " + FormatFixed(paper.contact_time_s, 3) +
                " s; the printed value implies c·W_b = " + FormatFixed(implied_cw, 4) + " J, i.e. " +
                FormatFixed(implied_cw / dove.cost_coefficient_j_per_n / dove.gravity_m_s2 * kKgToG, 1) +
                " g rather than " + FormatFixed(dove.mass_kg * kKgToG, 0) + " g");
  rows->Add(walk + ".efficiency", paper.efficiency_percent,
            100 * Efficiency(paper.power_mw / kWToMw, paper.metabolic_w), "%", "§4.4",
            "the paper's " + FormatFixed(paper.power_mw, 0) + " mW ÷ " + FormatFixed(paper.metabolic_w, 2) + " W");
  const double chain_efficiency =
      100 * Efficiency(power_mw / kWToMw,
                       MetabolicPowerW(dove.cost_coefficient_j_per_n, weight_n, p.ContactTimeS()));
  rows->Add(walk + ".efficiency_from_recomputed_inputs", paper.efficiency_percent, chain_efficiency,
            "%", "§4.3-4.4",
            "recomputed power ÷ recomputed metabolic power (contact time from the duty factor)");
}

void AddModel(Rows* rows, const Subject& dove) {
  rows->Add("figure4.double_support_percent", kFigure4DoublePercent,
            100 * GaitParameters{1, 1, kFigure4SupportFraction}.DoubleSupportFraction(), "%",
            "§2.1, Figure 4", "two feet half a cycle apart, each down 60 %: 2 × 60 % − 100 %");
  rows->Add("figure4.single_support_percent", kFigure4SinglePercent,
            100 * (kFigure4SupportFraction -
                   GaitParameters{1, 1, kFigure4SupportFraction}.DoubleSupportFraction()),
            "%", "§2.1, Figure 4", "support minus double support");

  const DhRow& first = dove.chain.Rows().front();
  rows->Add("table8.theta1_deg", kTheta1TextDeg, first.theta_offset_rad * kRadToDeg, "deg",
            "Table 8, §4.2", "0.7505 rad in degrees");

  double leg_mass = 0, trunk_mass = 0;
  for (const SegmentSpec& s : dove.segments) (s.frame == 0 ? trunk_mass : leg_mass) += s.mass_kg;
  const double total_g = (trunk_mass + 2 * leg_mass) * kKgToG;
  rows->Add("table9.total_mass_g", dove.mass_kg * kKgToG, total_g, "g", "Table 9 vs Table 7",
            "trunk + two legs; trunk + one leg is " + FormatFixed((trunk_mass + leg_mass) * kKgToG, 2) +
                " g, so Table 9 seems to count one leg in the 310 g");

  // The density model: a frustum of Table 7's density with Table 9's mass and centre of mass.
  // How well does it predict the measured inertia?
  const double density = dove.density_kg_m3.value_or(0);
  Check(density > 0, dove.file + ": inertia.density_kg_m3 is needed for the density model");
  for (const char* name : {"femur", "tibiotarsus", "tarsometatarsus"}) {
    const SegmentSpec& s = dove.Segment(name);
    const FrustumRadii r = FrustumMatchingMassAndCom(s.length_m, s.mass_kg, s.com_m, density);
    const BodyInertia body = FrustumBody(name, s.length_m, r.proximal_m, r.distal_m, density);
    const std::string shape = "frustum of " + FormatFixed(density, 2) + " kg/m³, radii " +
                              FormatFixed(r.proximal_m * kMToMm, 2) + " → " + FormatFixed(r.distal_m * kMToMm, 2) +
                              " mm, matching Table 9's mass and "
                              "centre of mass";
    rows->Add(std::string("table9.") + name + ".transverse_inertia_g_cm2",
              s.inertia_kg_m2.y() * kKgM2ToGCm2, body.inertia_com_kg_m2(1, 1) * kKgM2ToGCm2,
              "g·cm²", "Table 9 vs density model", shape)
        .inconsistent = false;  // a model comparison, not a paper inconsistency
    rows->Add(std::string("table9.") + name + ".axial_inertia_g_cm2",
              s.inertia_kg_m2.x() * kKgM2ToGCm2, body.inertia_com_kg_m2(0, 0) * kKgM2ToGCm2,
              "g·cm²", "Table 9 vs density model", shape)
        .inconsistent = false;
  }
}

}  // namespace

std::optional<double> PaperRow::RelativeDifference() const {
  if (!paper || !computed || *paper == 0.0) return std::nullopt;
  return (*computed - *paper) / *paper;
}

std::vector<PaperRow> RecomputeSourcePaper(const Subject& dove) {
  Rows rows;
  AddTable1(&rows);
  AddTable4(&rows, dove);
  AddTables5And6(&rows, dove);
  AddWalk(&rows, dove, "slow", kSlowResults, kSlowWorkspace);
  AddWalk(&rows, dove, "moderate", kModerateResults, kModerateWorkspace);
  AddModel(&rows, dove);
  return rows.Take();
}

std::vector<PaperGaitRow> PaperGaitRows() {
  std::vector<PaperGaitRow> rows;
  for (std::size_t i = 0; i < kTable1.size(); ++i) {
    const Table1Test& t = kTable1[i];
    rows.push_back({"Test " + std::to_string(i + 1), t.step_length_mm, t.step_frequency_hz,
                    t.step_velocity_mm_s, t.mass_g});
  }
  rows.push_back({"Fujita (Table 5)", kFujitaStepLengthMm, kFujitaStepFrequencyHz,
                  kFujitaStepVelocityMmS, kFujitaMassG});
  return rows;
}

std::vector<PaperEnergyRow> PaperEnergyRows() {
  std::vector<PaperEnergyRow> rows;
  const std::pair<const char*, PaperWalkResults> walks[] = {{"slow", kSlowResults},
                                                            {"moderate", kModerateResults}};
  for (const auto& [gait, r] : walks) {
    rows.push_back({gait, r.kinetic_energy_mj, r.power_mw, r.contact_time_s, r.metabolic_w,
                    r.efficiency_percent});
  }
  return rows;
}

}  // namespace gaitkit
