gaitkit_add_library(synth
  SOURCES backdrop.cc rasterizer.cc scene_geometry.cc scene_renderer.cc shape.cc
          subject_shapes.cc synthetic_gait.cc synthetic_motion.cc
          occluder.cc
  DEPS gaitkit::camera gaitkit::dynamics gaitkit::geometry gaitkit::gait gaitkit::util apriltag::apriltag
       ${OpenCV_LIBS})
