#include "gaitkit/synth/scene_geometry.h"

#include "gaitkit/util/error.h"

namespace gaitkit {

SceneGeometry::SceneGeometry(const SynthScene& scene, const SyntheticGait& gait)
    : scene_(scene), gait_(gait) {
  Check(scene.subject.legs.size() == SyntheticGait::kNumLegs,
        "scene '" + scene.name + "': the subject must have exactly two legs");
}

int SceneGeometry::LegIndex(const std::string& name) const {
  for (int k = 0; k < static_cast<int>(scene_.subject.legs.size()); ++k) {
    if (scene_.subject.legs[k].name == name) return k;
  }
  throw Error("scene '" + scene_.name + "': no leg is called '" + name + "'");
}

Eigen::Vector3d SceneGeometry::SagittalToPlane(const Eigen::Vector2d& p, double z_m) const {
  const Eigen::Vector2d r = Eigen::Rotation2Dd(scene_.motion.incline_rad) * p;
  const double x = scene_.motion.right_to_left ? -r.x() : r.x();
  return {scene_.motion.start_x_m + x, r.y(), z_m};
}

Eigen::Vector2d SceneGeometry::OnBelt(const Eigen::Vector2d& p_gait, double t) const {
  return p_gait - Eigen::Vector2d(scene_.motion.BeltDisplacementM(t), 0);
}

std::vector<Eigen::Isometry3d> SceneGeometry::LegFrames(int leg, double t) const {
  return ForwardKinematics(scene_.subject.chain, gait_.JointAnglesAt(leg, t));
}

Eigen::Vector3d SceneGeometry::PointInPlane(int leg, const std::vector<Eigen::Isometry3d>& frames,
                                            int frame, const Eigen::Vector2d& in_frame,
                                            double t) const {
  const Eigen::Vector3d in_base = frames[frame] * Eigen::Vector3d(in_frame.x(), in_frame.y(), 0);
  return SagittalToPlane(OnBelt(gait_.HipAt(t) + in_base.head<2>(), t), LegZ(leg));
}

Eigen::Vector3d SceneGeometry::BodyPointInPlane(const Eigen::Vector2d& in_trunk, double z_m,
                                                double t) const {
  return SagittalToPlane(OnBelt(gait_.HipAt(t) + in_trunk, t), z_m);
}

Eigen::Vector3d SceneGeometry::FrameAxisInPlane(const std::vector<Eigen::Isometry3d>& frames,
                                                int frame) const {
  const Eigen::Vector2d axis =
      Eigen::Rotation2Dd(scene_.motion.incline_rad) * frames[frame].linear().col(0).head<2>();
  return {scene_.motion.right_to_left ? -axis.x() : axis.x(), axis.y(), 0};
}

LegTruth SceneGeometry::Leg(int leg, double t) const {
  return {gait_.JointAnglesAt(leg, t), gait_.HipAt(t), gait_.FootAt(leg, t),
          gait_.InStance(leg, t)};
}

Eigen::Vector2d SceneGeometry::Project(const Eigen::Vector3d& point_in_plane) const {
  return scene_.camera.model.Project(scene_.camera.camera_from_plane * point_in_plane);
}

std::vector<MarkerTruth> SceneGeometry::Markers(double t) const {
  std::vector<MarkerTruth> truth;
  std::vector<std::vector<Eigen::Isometry3d>> frames;
  for (int leg = 0; leg < SyntheticGait::kNumLegs; ++leg) frames.push_back(LegFrames(leg, t));
  const auto& markers = scene_.subject.markers;
  for (int m = 0; m < static_cast<int>(markers.size()); ++m) {
    const MarkerSpec& spec = markers[m];
    MarkerTruth mt;
    mt.marker = m;
    if (spec.frame == 0) {
      // A marker on the trunk rides on the hip: its offset is in the trunk's frame.
      mt.position_in_plane_m =
          BodyPointInPlane(spec.offset_m, scene_.subject.trunk_half_width_m, t);
    } else {
      const int leg = LegIndex(spec.leg);
      mt.position_in_plane_m = PointInPlane(leg, frames[leg], spec.frame, spec.offset_m, t);
    }
    mt.pixel = Project(mt.position_in_plane_m);
    mt.in_image = scene_.camera.model.InImage(mt.pixel);
    truth.push_back(mt);
  }
  return truth;
}

}  // namespace gaitkit
