#pragma once

// A synthetic scene as plain data: who walks, how, seen by which camera, imaged how. The
// pipeline layer reads it from a scene file; the renderer only reads it.

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "gaitkit/camera/camera_model.h"
#include "gaitkit/geometry/dh_chain.h"
#include "gaitkit/geometry/marker_set.h"
#include "gaitkit/synth/synthetic_gait.h"

namespace gaitkit {

enum class BodyStyle { kBird, kRobot };

struct SceneSubject {
  BodyStyle style = BodyStyle::kBird;
  DhChain chain;
  std::vector<LegSpec> legs;  // exactly two; SyntheticGait's leg k is legs[k]
  std::vector<MarkerSpec> markers;
  double trunk_length_m = 0.1;
  double trunk_half_width_m = 0.02;  // trunk markers sit on its side facing the camera
};

struct SceneMotion {
  GaitParameters gait;
  PostureSpec posture;
  int strides = 3;             // the clip lasts this many stride durations
  bool right_to_left = false;  // direction of travel in the image
  double start_x_m = 0;        // hip X in the plane frame at t = 0
  // A treadmill: the belt carries everything standing on it backward (−X of the gait's
  // frame) at belt_speed_m_s, stepping to belt_speed_after_m_s at belt_change_s (< 0: never).
  // The gait is relative to the belt, so its truth is the belt-relative stride.
  double belt_speed_m_s = 0;
  double belt_change_s = -1;
  double belt_speed_after_m_s = 0;
  // A ramp (or tilted belt): the gait's floor rises along travel at this angle to the plane's
  // X axis, turned about the gait frame's origin.
  double incline_rad = 0;
  // The belt's displacement since t = 0 (m, backward).
  double BeltDisplacementM(double t) const {
    if (belt_change_s < 0 || t <= belt_change_s) return belt_speed_m_s * t;
    return belt_speed_m_s * belt_change_s + belt_speed_after_m_s * (t - belt_change_s);
  }
};

struct SceneCamera {
  CameraModel model;
  double fps = 60;
  // The camera's pose: camera_from_plane maps plane-frame points (X right along the plane,
  // Y up, Z toward the camera, metres) into the OpenCV camera frame (x right, y down, z ahead).
  Eigen::Isometry3d camera_from_plane = Eigen::Isometry3d::Identity();
};

struct SceneImaging {
  std::uint64_t seed = 1;
  double noise_sd = 2.0;          // sensor noise, grey levels (0-255)
  double exposure_s = 1.0 / 250;  // shutter open time: the motion blur
  int blur_subframes = 4;         // samples over the exposure
  // Per axis, for anti-aliased shapes. 4 puts a dot's centroid within 0.03 px; AprilTag
  // corners need 8 for libapriltag to come within 0.15 px RMS.
  int supersample = 4;
  double lighting_amplitude = 0.06;  // slow change of the overall brightness
  double lighting_period_s = 2.5;
  double wall_distance_m = 0.35;  // the back wall behind the walking plane
  // H.264 constant quality (x264's CRF, 1-51, lower is better) of video.mp4; 0: CRF 23 (the
  // quality of OpenCV's avc1 writer, which rendered every scene without the key until it was
  // found to encode the same frames differently from run to run).
  int crf = 0;
};

// Something standing between the camera and the walking subject, such as a feeder or a post:
// an upright rectangle in a plane parallel to the walking plane, in front of both legs, that
// hides whatever passes behind it. It may slide along X (a swinging feeder, a keeper's arm).
struct SceneOccluder {
  double width_m = 0;  // 0: no occluder
  double x_m = 0;      // centre at t = 0, plane frame
  double bottom_m = 0, top_m = 0.1;
  double z_m = 0.05;   // toward the camera from the walking plane; in front of the near leg
  double speed_m_s = 0;
  cv::Vec3b bgr = cv::Vec3b(70, 96, 120);  // unsaturated brown wood: no marker colour
};

struct SceneCalibration {
  int board_cols = 9, board_rows = 6;  // inner corners
  double square_m = 0.025;
  int views = 12;
  // Where inner corner 0 of the board lies in the walking plane for the plane image (the
  // board's columns run along +X, its rows down along -Y).
  Eigen::Vector2d plane_board_corner0_m = Eigen::Vector2d(0, 0.2);
};

struct SynthScene {
  std::string name;
  SceneSubject subject;
  SceneMotion motion;
  SceneCamera camera;
  SceneImaging imaging;
  SceneCalibration calibration;
  SceneOccluder occluder;

  int NumFrames() const;
  double FrameTime(int frame) const { return frame / camera.fps; }
};

}  // namespace gaitkit
