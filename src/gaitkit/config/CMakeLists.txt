# The subject and scene files: strict readers into the stages' plain option structs.
gaitkit_add_library(config
  SOURCES
    scene_config.cc
    stage_models.cc
    subject.cc
    trial_config.cc
  DEPS gaitkit::camera gaitkit::fit gaitkit::gait gaitkit::dynamics gaitkit::synth gaitkit::geometry gaitkit::util
       yaml-cpp)
