#include "gaitkit/report/source_paper.h"

#include <gtest/gtest.h>

#include <map>

#include "gaitkit/report/paper_report.h"

namespace gaitkit {
namespace {

std::map<std::string, PaperRow> RowsByQuantity() {
  std::map<std::string, PaperRow> rows;
  for (const PaperRow& row : RecomputeSourcePaper(LoadSubject(DefaultDoveSubjectPath()))) {
    EXPECT_TRUE(rows.emplace(row.quantity, row).second) << "duplicate " << row.quantity;
  }
  return rows;
}

// The keys the foundation issue names, each with the paper's value and, where the paper gives
// the inputs, a computed one.
TEST(SourcePaperTest, HasEveryRequiredRow) {
  const auto rows = RowsByQuantity();
  for (const char* key :
       {"table1.test1.step_velocity_mm_s", "table1.test2.step_velocity_mm_s",
        "table1.test3.step_velocity_mm_s", "table1.test4.step_velocity_mm_s",
        "table4.mean_density_kg_m3", "table5.fujita.step_velocity_mm_s", "table6.mass_difference_g",
        "slow.contact_time_s", "moderate.contact_time_s", "slow.mechanical_power_mw",
        "moderate.mechanical_power_mw", "slow.metabolic_power_w", "moderate.metabolic_power_w",
        "slow.efficiency", "moderate.efficiency"}) {
    ASSERT_TRUE(rows.count(key)) << key;
    EXPECT_TRUE(rows.at(key).paper.has_value()) << key;
    EXPECT_TRUE(rows.at(key).computed.has_value()) << key;
    EXPECT_FALSE(rows.at(key).note.empty()) << key;
  }
}

// Each computed value against a hand-worked one (the arithmetic is in the comments).
TEST(SourcePaperTest, ComputedValuesMatchHandWorkedOnes) {
  const auto rows = RowsByQuantity();
  auto computed = [&](const char* key) { return *rows.at(key).computed; };
  EXPECT_NEAR(computed("table1.test1.step_velocity_mm_s"), 215 * 2.77, 1e-9);  // 595.55
  EXPECT_NEAR(computed("table1.test4.step_velocity_mm_s"), 564.0, 1e-9);       // 235 × 2.4
  // (0.31/0.000332 + 0.31/0.000416 + 0.31/0.000522 + 0.31/0.000416) / 4 = 754.4967.
  EXPECT_NEAR(computed("table4.mean_density_kg_m3"), 754.4967, 1e-3);
  EXPECT_NEAR(computed("table5.fujita.step_velocity_mm_s"), 616.0968, 1e-4);  // 237.6 × 2.593
  EXPECT_NEAR(computed("table6.mass_difference_g"), 77.9, 1e-9);
  EXPECT_NEAR(computed("slow.contact_time_s"), 0.65 / 2.27, 1e-12);           // 0.286344
  EXPECT_NEAR(computed("moderate.contact_time_s"), 0.60 / 2.59, 1e-12);       // 0.231660
  EXPECT_NEAR(computed("slow.mechanical_power_mw"), 89 * 2.27, 1e-9);         // 202.03
  EXPECT_NEAR(computed("moderate.mechanical_power_mw"), 129.5 * 2.59, 1e-9);  // 335.405
  EXPECT_NEAR(computed("slow.metabolic_power_w"), 2.384138, 1e-6);  // 0.225·0.31·9.81/0.287
  EXPECT_NEAR(computed("moderate.metabolic_power_w"), 2.962110, 1e-6);
  EXPECT_NEAR(computed("slow.efficiency"), 100 * 0.232 / 2.34, 1e-9);      // 9.9145 %
  EXPECT_NEAR(computed("moderate.efficiency"), 100 * 0.295 / 2.92, 1e-9);  // 10.1027 %
  EXPECT_NEAR(computed("table9.total_mass_g"), 295.5 + 2 * (8.94 + 4.35 + 0.29), 1e-9);
  EXPECT_NEAR(computed("figure4.double_support_percent"), 20, 1e-9);
}

// The paper's numbers that do not follow from its inputs, and some that do.
TEST(SourcePaperTest, FlagsTheInconsistencies) {
  const auto rows = RowsByQuantity();
  for (const char* key :
       {"table1.test4.step_velocity_mm_s", "table5.fujita.step_velocity_mm_s",
        "table7.density_kg_m3", "moderate.step_velocity_mm_s", "slow.mechanical_power_mw",
        "moderate.mechanical_power_mw", "slow.metabolic_power_w", "moderate.metabolic_power_w",
        "table9.total_mass_g"}) {
    EXPECT_TRUE(rows.at(key).inconsistent) << key;
  }
  for (const char* key :
       {"table1.test1.step_velocity_mm_s", "table1.test2.step_velocity_mm_s",
        "table1.test3.step_velocity_mm_s", "table4.mean_density_kg_m3", "table6.mass_difference_g",
        "slow.contact_time_s", "moderate.contact_time_s", "slow.efficiency", "moderate.efficiency",
        "table8.theta1_deg"}) {
    EXPECT_FALSE(rows.at(key).inconsistent) << key;
  }
  // The values that need Cracraft's angle series come from the synthetic gait, and say so.
  EXPECT_NE(rows.at("slow.kinetic_energy_mj").note.find("synthetic"), std::string::npos);
  EXPECT_FALSE(rows.at("slow.kinetic_energy_mj").inconsistent);
}

// The synthetic stand-ins obey bounds worked by hand. Mean KE over a stride is at least the
// trunk's ½ m v̄² (mean of v² >= square of the mean): ½ · 0.2955 kg · (0.182 · 2.27 m/s)² =
// 25.22 mJ slow, ½ · 0.2955 · (0.2376 · 2.59)² = 55.95 mJ moderate; the legs (27 g in all)
// add a few mJ. The foot's reach along the movement line is at least the stance sweep
// (118.3 and 142.6 mm) and at most the leg's reach, 2 × 138.4 mm.
TEST(SourcePaperTest, SyntheticStandInsObeyHandWorkedBounds) {
  const auto rows = RowsByQuantity();
  const double slow_ke = *rows.at("slow.kinetic_energy_mj").computed;
  const double moderate_ke = *rows.at("moderate.kinetic_energy_mj").computed;
  EXPECT_GT(slow_ke, 25.22);
  EXPECT_LT(slow_ke, 25.22 + 10);
  EXPECT_GT(moderate_ke, 55.95);
  EXPECT_LT(moderate_ke, 55.95 + 15);
  EXPECT_GE(*rows.at("slow.workspace_x_extent_mm").computed, 118.3);
  EXPECT_GE(*rows.at("moderate.workspace_x_extent_mm").computed, 142.6);
  EXPECT_LT(*rows.at("moderate.workspace_x_extent_mm").computed, 2 * 138.4);
  EXPECT_NEAR(*rows.at("slow.workspace_x_min_mm").computed +
                  *rows.at("slow.workspace_x_extent_mm").computed,
              *rows.at("slow.workspace_x_max_mm").computed, 1e-9);
}

TEST(SourcePaperTest, JsonRowsHaveTheContractKeys) {
  const nlohmann::json json =
      PaperRowsToJson(RecomputeSourcePaper(LoadSubject(DefaultDoveSubjectPath())));
  ASSERT_TRUE(json.is_array());
  ASSERT_GT(json.size(), 20u);
  for (const auto& row : json) {
    for (const char* key : {"quantity", "paper", "computed", "unit", "source", "note"}) {
      EXPECT_TRUE(row.contains(key)) << row.dump();
    }
  }
}

}  // namespace
}  // namespace gaitkit
