gaitkit_add_library(camera
  SOURCES camera_model.cc board.cc charuco_board.cc apriltag_detector.cc board_detection.cc
          board_target.cc intrinsic_calibration.cc view_selection.cc camera_file.cc
          walking_plane.cc
          camera_and_plane.cc
          scale_plane.cc
          plane_scale_uncertainty.cc
          calibrate_run.cc
  DEPS gaitkit::video gaitkit::util Eigen3::Eigen ${OpenCV_LIBS} apriltag::apriltag)
