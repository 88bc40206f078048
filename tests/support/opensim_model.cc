#include "support/opensim_model.h"

#include <set>

#include "gaitkit/util/error.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

double AxisValue(const OpenSimTransformAxis& a, const CoordinateValues& values,
                 const std::map<std::string, double>& defaults) {
  if (a.coordinate.empty()) return a.constant;
  auto it = values.find(a.coordinate);
  const double q = it != values.end() ? it->second : defaults.at(a.coordinate);
  return a.slope * q + a.intercept;
}

bool Independent(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return std::abs(a.normalized().dot(b.normalized().cross(c.normalized()))) > 1e-5;
}

}  // namespace

Eigen::Isometry3d OpenSimOffsetFrame::BodyFromFrame() const {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = translation_m;
  x.linear() = (Eigen::AngleAxisd(orientation_rad.x(), Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(orientation_rad.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(orientation_rad.z(), Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  return x;
}

void OpenSimModel::Check() const {
  std::set<std::string> placed = {"ground"}, coordinates;
  for (const OpenSimJoint& j : joints) {
    for (const auto& [name, value] : j.default_values) {
      gaitkit::Check(coordinates.insert(name).second,
                     source + ": coordinate '" + name + "' is declared by two joints");
    }
  }
  for (const OpenSimJoint& j : joints) {
    gaitkit::Check(placed.count(j.parent.body),
                   source + ": joint '" + j.name + "': parent body '" + j.parent.body +
                       "' is neither ground nor the child of an earlier joint");
    gaitkit::Check(placed.insert(j.child.body).second,
                   source + ": joint '" + j.name + "': body '" + j.child.body +
                       "' is already placed by another joint (or is ground)");
    for (int k = 0; k < 6; ++k) {
      const OpenSimTransformAxis& a = j.axes[k];
      gaitkit::Check(a.axis.norm() > 1e-9, source + ": joint '" + j.name + "': axis " +
                                               std::to_string(k + 1) + " is zero");
      gaitkit::Check(a.coordinate.empty() || coordinates.count(a.coordinate),
                     source + ": joint '" + j.name + "': axis " + std::to_string(k + 1) +
                         " reads coordinate '" + a.coordinate + "', which no joint declares");
    }
    gaitkit::Check(Independent(j.axes[0].axis, j.axes[1].axis, j.axes[2].axis) &&
                       Independent(j.axes[3].axis, j.axes[4].axis, j.axes[5].axis),
                   source + ": joint '" + j.name +
                       "': the rotation (or translation) axes are not independent");
  }
}

const OpenSimJoint& OpenSimModel::Joint(const std::string& name) const {
  for (const OpenSimJoint& j : joints) {
    if (j.name == name) return j;
  }
  throw Error(source + ": no joint is called '" + name + "'");
}

bool OpenSimModel::IsRotational(const std::string& coordinate) const {
  for (const OpenSimJoint& j : joints) {
    for (int k = 0; k < 3; ++k) {
      if (j.axes[k].coordinate == coordinate) return true;
    }
  }
  return false;
}

OpenSimPose ComputePose(const OpenSimModel& model, const CoordinateValues& values) {
  std::map<std::string, double> defaults;
  for (const OpenSimJoint& j : model.joints)
    defaults.insert(j.default_values.begin(), j.default_values.end());
  OpenSimPose pose;
  pose.ground_from_body["ground"] = Eigen::Isometry3d::Identity();
  for (const OpenSimJoint& j : model.joints) {
    const Eigen::Isometry3d ground_from_f =
        pose.ground_from_body.at(j.parent.body) * j.parent.BodyFromFrame();
    Eigen::Isometry3d f_from_m = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      r = r * Eigen::AngleAxisd(AxisValue(j.axes[k], values, defaults), j.axes[k].axis.normalized())
                  .toRotationMatrix();
      t += AxisValue(j.axes[k + 3], values, defaults) * j.axes[k + 3].axis.normalized();
    }
    f_from_m.linear() = r;
    f_from_m.translation() = t;
    pose.ground_from_body[j.child.body] =
        ground_from_f * f_from_m * j.child.BodyFromFrame().inverse();
    pose.joint_centre_m[j.name] = ground_from_f.translation();
  }
  return pose;
}

std::vector<CoordinateValues> MotionCoordinates(const OpenSimModel& model,
                                                const OpenSimMotion& motion) {
  // A coordinate's column is labelled with its name, or (OpenSim 4 states files) with its
  // path, ".../<name>/value".
  std::vector<std::pair<std::string, int>> used;
  for (const OpenSimJoint& j : model.joints) {
    for (const auto& [name, value] : j.default_values) {
      const std::string suffix = "/" + name + "/value";
      for (std::size_t c = 1; c < motion.labels.size(); ++c) {
        const std::string& l = motion.labels[c];
        if (l == name || (l.size() > suffix.size() &&
                          l.compare(l.size() - suffix.size(), suffix.size(), suffix) == 0)) {
          used.push_back({name, static_cast<int>(c)});
          break;
        }
      }
    }
  }
  Check(!used.empty(),
        motion.source + ": no column names a coordinate of the model (" + model.source + ")");
  std::vector<CoordinateValues> out(motion.NumRows());
  for (const auto& [name, column] : used) {
    const double scale = motion.in_degrees && model.IsRotational(name) ? kDegToRad : 1.0;
    for (int r = 0; r < motion.NumRows(); ++r) out[r][name] = motion.values(r, column) * scale;
  }
  return out;
}

std::vector<MarkerRow> SagittalJointMarkers(const OpenSimModel& model, const OpenSimMotion& motion,
                                            const std::vector<JointCentreMarker>& markers) {
  for (const JointCentreMarker& m : markers) model.Joint(m.opensim_joint);  // throws if unknown
  const std::vector<CoordinateValues> q = MotionCoordinates(model, motion);
  std::vector<MarkerRow> rows;
  for (int r = 0; r < motion.NumRows(); ++r) {
    const OpenSimPose pose = ComputePose(model, q[r]);
    for (const JointCentreMarker& m : markers) {
      const Eigen::Vector3d& p = pose.joint_centre_m.at(m.opensim_joint);
      MarkerRow row;
      row.frame = r;
      row.time_s = motion.values(r, 0);
      row.marker = m.marker;
      row.leg = m.leg;
      row.joint = m.joint;
      row.x_mm = p.x() * kMToMm;
      row.y_mm = p.y() * kMToMm;
      row.visible = true;
      row.confidence = 1;
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace gaitkit
