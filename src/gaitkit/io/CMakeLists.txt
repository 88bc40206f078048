# Readers of other tools' files and our own tables. One source per line.
gaitkit_add_library(io
  SOURCES
    csv_cells.cc
    markers_csv_reader.cc
    deeplabcut_csv.cc
    dlc_writer.cc
    dltdv_xypts.cc
    energy_table.cc
    fit_tables.cc
    gait_tables.cc
    joints_csv_reader.cc
    marker_source.cc
    mot_writer.cc
    opensim_motion.cc
    point_mapping.cc
    study_calibration.cc
    study_manifest.cc
    table_frames.cc
    trial_exports.cc
    trial_tables.cc
    trc_writer.cc
  DEPS gaitkit::config gaitkit::camera gaitkit::util yaml-cpp)
