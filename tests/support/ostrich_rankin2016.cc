#include "support/ostrich_rankin2016.h"

namespace gaitkit {
namespace {

using V = Eigen::Vector3d;

OpenSimTransformAxis Linear(const V& axis, const std::string& coordinate) {
  OpenSimTransformAxis a;
  a.axis = axis;
  a.coordinate = coordinate;
  return a;  // every LinearFunction in the file has coefficients "1 0"
}
OpenSimTransformAxis Constant(const V& axis, double value) {
  OpenSimTransformAxis a;
  a.axis = axis;
  a.constant = value;
  return a;
}

// The usual joint of this model: a proximal offset frame on the parent body, the child body's
// origin at the joint (every child offset frame in the file is the identity), three rotation
// axes and zero translation along X, Y, Z.
OpenSimJoint LegJoint(const std::string& name, const std::string& parent, const V& location_m,
                      const std::string& child, const std::array<OpenSimTransformAxis, 3>& r) {
  OpenSimJoint j;
  j.name = name;
  j.parent.body = parent;
  j.parent.translation_m = location_m;
  j.child.body = child;
  j.axes = {
      r[0], r[1], r[2], Constant(V::UnitX(), 0), Constant(V::UnitY(), 0), Constant(V::UnitZ(), 0)};
  for (const OpenSimTransformAxis& a : r) {
    if (!a.coordinate.empty()) j.default_values[a.coordinate] = 0;
  }
  return j;
}

}  // namespace

OpenSimModel Rankin2016OstrichModel() {
  OpenSimModel m;
  m.source = "Rankin2016_Ostrich_noMuscles.osim (transcribed in ostrich_rankin2016.cc)";
  const V x = V::UnitX(), y = V::UnitY(), z = V::UnitZ();

  // CustomJoint "pelvis", lines 1336-1538: ground_offset and pelvis_offset are identities
  // (1453-1470); rotations tilt (Z), list (X), rotation (Y) at 1476-1503, translations tx, ty,
  // tz along X, Y, Z at 1507-1534; all defaults 0 (1345-1425).
  OpenSimJoint pelvis;
  pelvis.name = "pelvis";
  pelvis.parent.body = "ground";
  pelvis.child.body = "pelvis";
  pelvis.axes = {Linear(z, "pelvis_tilt"), Linear(x, "pelvis_list"), Linear(y, "pelvis_rotation"),
                 Linear(x, "pelvis_tx"),   Linear(y, "pelvis_ty"),   Linear(z, "pelvis_tz")};
  for (const char* c :
       {"pelvis_tilt", "pelvis_list", "pelvis_rotation", "pelvis_tx", "pelvis_ty", "pelvis_tz"}) {
    pelvis.default_values[c] = 0;
  }
  m.joints.push_back(pelvis);

  // Right leg. R_hip (1539): pelvis_offset at (0, 0, 0.0355) (1608); extension Z, abduction X,
  // rotation Y (1631-1657).
  m.joints.push_back(LegJoint(
      "R_hip", "pelvis", V(0, 0, 0.0355), "R_femur",
      {Linear(z, "R_hip_extension"), Linear(x, "R_hip_abduction"), Linear(y, "R_hip_rotation")}));
  // knee (1694): R_femur_offset at (0, -0.2338, 0.0543) (1763); angle Z, varus X, rotation Y
  // (1786-1812).
  m.joints.push_back(LegJoint(
      "knee", "R_femur", V(0, -0.2338, 0.0543), "R_tibiotarsus",
      {Linear(z, "R_knee_angle"), Linear(x, "R_knee_varus"), Linear(y, "R_knee_rotation")}));
  // R_ankle (1849): R_tibiotarsus_offset at (0, -0.442, 0) (1928); angle Z, abduction X,
  // rotation Y (1951-1977); abduction and rotation default to 0.0872 and -0.28 rad (1874, 1895).
  OpenSimJoint r_ankle = LegJoint(
      "R_ankle", "R_tibiotarsus", V(0, -0.442, 0), "R_tarsometatarsus",
      {Linear(z, "R_ankle_angle"), Linear(x, "R_ankle_abduction"), Linear(y, "R_ankle_rotation")});
  r_ankle.default_values["R_ankle_abduction"] = 0.0872;
  r_ankle.default_values["R_ankle_rotation"] = -0.28;
  m.joints.push_back(r_ankle);
  // R_mtp (2014): R_tarsometatarsus_offset at (0, -0.426, 0) (2093); angle Z, abduction Y,
  // rotation X (2116-2142); defaults 0.4361 and 0.0523 rad (2039, 2060).
  OpenSimJoint r_mtp = LegJoint(
      "R_mtp", "R_tarsometatarsus", V(0, -0.426, 0), "R_pes",
      {Linear(z, "R_mtp_angle"), Linear(y, "R_mtp_abduction"), Linear(x, "R_mtp_rotation")});
  r_mtp.default_values["R_mtp_abduction"] = 0.4361;
  r_mtp.default_values["R_mtp_rotation"] = 0.0523;
  m.joints.push_back(r_mtp);

  // Left leg, mirrored: the lateral offsets change sign and the abduction and rotation axes
  // point the other way. L_hip (2179): (0, 0, -0.0355) (2248); Z, -X, -Y (2271-2295).
  m.joints.push_back(LegJoint(
      "L_hip", "pelvis", V(0, 0, -0.0355), "L_femur",
      {Linear(z, "L_hip_extension"), Linear(-x, "L_hip_abduction"), Linear(-y, "L_hip_rotation")}));
  // knee_0 (2334): (0, -0.2338, -0.0543) (2403); Z, -X, -Y (2426-2450).
  m.joints.push_back(LegJoint(
      "knee_0", "L_femur", V(0, -0.2338, -0.0543), "L_tibiotarsus",
      {Linear(z, "L_knee_angle"), Linear(-x, "L_knee_varus"), Linear(-y, "L_knee_rotation")}));
  // L_ankle (2489): (0, -0.442, 0) (2542); angle Z, abduction -X (2565-2579); the third
  // rotation is a Constant -0.1033 rad about -Y (2585-2592), not a coordinate.
  m.joints.push_back(LegJoint(
      "L_ankle", "L_tibiotarsus", V(0, -0.442, 0), "L_tarsometatarsus",
      {Linear(z, "L_ankle_angle"), Linear(-x, "L_ankle_abduction"), Constant(-y, -0.1033)}));
  // L_mtp (2628): (0, -0.426, 0) (2665); angle Z (2692), then Constants 0.0523 rad about -X
  // (2702-2705) and 0.4361 rad about -Y (2712-2715).
  m.joints.push_back(
      LegJoint("L_mtp", "L_tarsometatarsus", V(0, -0.426, 0), "L_pes",
               {Linear(z, "L_mtp_angle"), Constant(-x, 0.0523), Constant(-y, 0.4361)}));
  m.Check();
  return m;
}

}  // namespace gaitkit
