# One source per line, so that additions merge cleanly.
gaitkit_add_library(pipeline
  SOURCES
    gait_tables.cc
    marker_source.cc
    overlay_video.cc
    synth_run.cc
    track_run.cc
    treadmill_summary.cc
    trial_energy.cc
    trial_fit.cc
    trial_run.cc
  DEPS gaitkit::report gaitkit::io gaitkit::config gaitkit::camera gaitkit::fit gaitkit::track gaitkit::synth gaitkit::dynamics gaitkit::gait gaitkit::geometry gaitkit::util
       ${OpenCV_LIBS})
