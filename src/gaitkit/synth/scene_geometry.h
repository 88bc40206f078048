#pragma once

// Where everything in a synthetic scene is at a given time, in the plane frame (metres): the
// leg frames, the marker points, and the mapping from the sagittal frame of the gait to the
// plane (mirrored when the subject walks right to left, DESIGN.md §2).

#include <Eigen/Geometry>
#include <vector>

#include "gaitkit/synth/synth_scene.h"
#include "gaitkit/synth/synthetic_gait.h"

namespace gaitkit {

struct MarkerTruth {
  int marker = 0;  // index into the scene's marker set
  Eigen::Vector3d position_in_plane_m = Eigen::Vector3d::Zero();
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // distortion included
  bool in_image = false;
  double visible_fraction = 0;  // of its area, after occlusion; filled by the renderer
};

struct LegTruth {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();  // θ2, θ3, θ4
  Eigen::Vector2d hip_sagittal_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d foot_sagittal_m = Eigen::Vector2d::Zero();
  bool contact = false;
};

class SceneGeometry {
 public:
  SceneGeometry(const SynthScene& scene, const SyntheticGait& gait);

  const SynthScene& Scene() const { return scene_; }
  const SyntheticGait& Gait() const { return gait_; }
  // Sagittal (X along travel, Y up) → plane (X right, Y up), at the leg's lateral depth z.
  // A ramp turns the gait's frame by the incline first.
  Eigen::Vector3d SagittalToPlane(const Eigen::Vector2d& p, double z_m) const;
  // A point of the gait's frame at time t carried back by the treadmill's belt.
  Eigen::Vector2d OnBelt(const Eigen::Vector2d& p_gait, double t) const;
  // The chain's frames of leg k at time t (base_from_frame, from the gait's joint angles).
  std::vector<Eigen::Isometry3d> LegFrames(int leg, double t) const;
  // A point given in frame f of leg k's chain (x along the segment, y across it) at time t,
  // from that leg's frames at t.
  Eigen::Vector3d PointInPlane(int leg, const std::vector<Eigen::Isometry3d>& frames, int frame,
                               const Eigen::Vector2d& in_frame, double t) const;
  // Base (hip) frame of the body at time t: the point (x forward, y up) in the trunk's frame.
  Eigen::Vector3d BodyPointInPlane(const Eigen::Vector2d& in_trunk, double z_m, double t) const;
  // The direction of frame f's X axis in the plane frame.
  Eigen::Vector3d FrameAxisInPlane(const std::vector<Eigen::Isometry3d>& frames, int frame) const;
  double LegZ(int leg) const { return scene_.subject.legs[leg].lateral_offset_m; }
  int LegIndex(const std::string& name) const;

  LegTruth Leg(int leg, double t) const;
  // Every marker's truth at time t (visibility is left to the renderer).
  std::vector<MarkerTruth> Markers(double t) const;
  Eigen::Vector2d Project(const Eigen::Vector3d& point_in_plane) const;

 private:
  const SynthScene& scene_;
  const SyntheticGait& gait_;
};

}  // namespace gaitkit
