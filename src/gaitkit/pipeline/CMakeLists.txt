# One source per line, so that additions merge cleanly.
gaitkit_add_library(pipeline
  SOURCES
    output_registry.cc
    stage_runs.cc
    synth_run.cc
    treadmill_summary.cc
    trial_run.cc
    trial_summary.cc
  DEPS gaitkit::report gaitkit::io gaitkit::config gaitkit::camera gaitkit::fit gaitkit::track gaitkit::synth gaitkit::dynamics gaitkit::gait gaitkit::geometry gaitkit::util gaitkit::video
       ${OpenCV_LIBS})
