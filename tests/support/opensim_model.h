#pragma once

// The part of an OpenSim model (.osim) that places the bodies: a tree of CustomJoints, each with
// a parent and a child offset frame and a SpatialTransform of six TransformAxes, and the
// coordinates they read. Forward kinematics follows Simbody's FunctionBased mobilizer, which
// OpenSim's CustomJoint builds (simbody MobilizedBodyImpl.h, FunctionBasedImpl::
// calcMobilizerTransformFromQ): the joint rotation is R(f1, a1)·R(f2, a2)·R(f3, a3), each
// rotation about its axis in the frame the previous ones left (body-fixed), and the
// translation is f4·a4 + f5·a5 + f6·a6 in the parent offset frame. An offset frame's
// orientation is a body-fixed X-Y-Z sequence (OpenSim's PhysicalOffsetFrame).
//
// No XML parser is linked into gaitkit, so a model is filled in by code (see
// ostrich_rankin2016.h for one transcribed from its .osim file with line citations).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "gaitkit/io/opensim_motion.h"
#include "gaitkit/io/trial_tables.h"

namespace gaitkit {

struct OpenSimOffsetFrame {
  std::string body;  // "ground" or a body name
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d orientation_rad = Eigen::Vector3d::Zero();  // body-fixed X-Y-Z
  Eigen::Isometry3d BodyFromFrame() const;
};

// One TransformAxis: a LinearFunction of one coordinate (value = slope·q + intercept), or a
// Constant when `coordinate` is empty.
struct OpenSimTransformAxis {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  std::string coordinate;
  double slope = 1, intercept = 0;  // LinearFunction coefficients
  double constant = 0;              // Constant function value (coordinate empty)
};

struct OpenSimJoint {
  std::string name;
  OpenSimOffsetFrame parent, child;
  std::array<OpenSimTransformAxis, 6> axes;  // rotation1-3, translation1-3
  // The default value of each coordinate the joint declares (rad or m).
  std::map<std::string, double> default_values;
};

struct OpenSimModel {
  std::string source;  // where the numbers come from
  // Parents before children: a joint's parent body is ground or the child of an earlier joint.
  std::vector<OpenSimJoint> joints;

  // Throws Error when a joint's parent is not yet placed, a body is the child of two joints,
  // an axis is zero or a rotation/translation triple is not independent, or an axis names a
  // coordinate that no joint declares.
  void Check() const;
  const OpenSimJoint& Joint(const std::string& name) const;
  // True for a coordinate that drives a rotation axis (so a motion gives it in degrees when
  // inDegrees=yes).
  bool IsRotational(const std::string& coordinate) const;
};

using CoordinateValues = std::map<std::string, double>;  // rad or m

struct OpenSimPose {
  std::map<std::string, Eigen::Isometry3d> ground_from_body;  // includes "ground"
  // Origin of each joint's parent offset frame in ground: the joint centre.
  std::map<std::string, Eigen::Vector3d> joint_centre_m;
};

// Coordinates missing from `values` take their default value.
OpenSimPose ComputePose(const OpenSimModel& model, const CoordinateValues& values);

// The model's coordinates at every row of a motion: the columns named like a coordinate (or
// by its OpenSim 4 path, "/jointset/<joint>/<coordinate>/value"), in
// rad and m (degrees converted when the motion says inDegrees=yes). Columns the model does not
// know are ignored; coordinates the motion lacks keep their default values.
std::vector<CoordinateValues> MotionCoordinates(const OpenSimModel& model,
                                                const OpenSimMotion& motion);

// A marker placed on a joint centre of the model.
struct JointCentreMarker {
  std::string marker, leg, joint;  // gaitkit's names (subject file)
  std::string opensim_joint;       // whose joint centre it is
};

// One visible MarkerRow per sample and marker with the joint centre projected onto the
// sagittal plane: ground X (forward) and Y (up) in mm become the plane's x and y; ground Z
// (lateral) is dropped. There is no image, so u_px and v_px are 0. Frames are numbered from 0
// and time is the motion's.
std::vector<MarkerRow> SagittalJointMarkers(const OpenSimModel& model, const OpenSimMotion& motion,
                                            const std::vector<JointCentreMarker>& markers);

}  // namespace gaitkit
