gaitkit_add_library(gait
  SOURCES contact_detection.cc cycle_normalization.cc floor_line.cc gait_parameters.cc
          stride_analysis.cc table1_row.cc
          trial_gait.cc
          phase_merge.cc
          stride_plausibility.cc
          event_table.cc
          event_shape_fit.cc
          treadmill.cc
  DEPS gaitkit::fit gaitkit::track gaitkit::util)
