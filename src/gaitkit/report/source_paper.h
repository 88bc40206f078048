#pragma once

// The source paper's numbers recomputed from the paper's own inputs (`gaitkit paper`).
// The inputs of Tables 1-6 are transcribed in source_paper.cc; Tables 7-9 come from the dove's
// subject file. The values that need Cracraft's joint-angle series (§4.1 workspace, §4.3
// kinetic energy), which the paper does not give, are computed on gaitkit's synthetic gait
// with the Table 7 parameters and labelled so. Each row sets the value the paper prints beside the
// value gaitkit computes and says where a difference comes from. Nothing computed is copied from
// the paper.

#include <optional>
#include <string>
#include <vector>

#include "gaitkit/config/subject.h"

namespace gaitkit {

struct PaperRow {
  std::string quantity;            // e.g. "slow.metabolic_power_w"
  std::optional<double> paper;     // as printed in the paper
  std::optional<double> computed;  // nullopt when an input is missing
  std::string unit;
  std::string source;  // where in the paper
  std::string note;    // one line: why the two differ, or why nothing is computed
  // (computed − paper) ÷ paper, when both exist.
  std::optional<double> RelativeDifference() const;
  // True when the paper's number does not follow from its inputs (beyond rounding).
  bool inconsistent = false;
};

// `dove` supplies Tables 7-9 (pipelines/dove.yaml); it must hold the gaits "slow" and
// "moderate" and the segments femur, tibiotarsus and tarsometatarsus.
std::vector<PaperRow> RecomputeSourcePaper(const Subject& dove);

// The paper's printed gait rows for comparison with a trial (the report): Table 1's four
// tests and Fujita's doves (Table 5, mass from Table 6), as printed.
struct PaperGaitRow {
  std::string name;  // "Test 1" … "Test 4", "Fujita (Table 5)"
  double step_length_mm, step_frequency_hz, step_velocity_mm_s, mass_g;
};
std::vector<PaperGaitRow> PaperGaitRows();

// The paper's printed energy results of §4.3-4.4 for its slow and moderate walks.
struct PaperEnergyRow {
  std::string gait;  // "slow", "moderate"
  double kinetic_energy_mj, mechanical_power_mw, contact_time_s, metabolic_power_w,
      efficiency_percent;
};
std::vector<PaperEnergyRow> PaperEnergyRows();

}  // namespace gaitkit
