# Readers of other tools' files and our own tables. One source per line.
gaitkit_add_library(io
  SOURCES
    csv_cells.cc
    markers_csv_reader.cc
    deeplabcut_csv.cc
    dltdv_xypts.cc
    fit_tables.cc
    gait_tables.cc
    marker_source.cc
    opensim_motion.cc
    point_mapping.cc
    trial_tables.cc
  DEPS gaitkit::config gaitkit::camera gaitkit::util yaml-cpp)
