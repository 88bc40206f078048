#pragma once

// The joint tree of the ostrich model of Rankin, Rubenson & Hutchinson 2016 (J R Soc Interface
// 13:20160035, Dryad doi:10.5061/dryad.fh3h6), transcribed from
// ../shared/data/ostrich_rankin2016/Rankin2016_Ostrich_noMuscles.osim (the .cc cites each
// number's line). gaitkit links no XML parser, and the few joint frames are all it needs.
//
// Ground: X forward, Y up, Z to the bird's right. Joints (OpenSim names): pelvis (6 DOF, from
// ground), R_hip, knee, R_ankle, R_mtp (right leg) and L_hip, knee_0, L_ankle, L_mtp (left).
// Bodies: pelvis, {R,L}_femur, {R,L}_tibiotarsus, {R,L}_tarsometatarsus, {R,L}_pes.

#include "support/opensim_model.h"

namespace gaitkit {

OpenSimModel Rankin2016OstrichModel();

}  // namespace gaitkit
