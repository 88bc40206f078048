# Readers of other tools' files and our own tables. One source per line.
gaitkit_add_library(io
  SOURCES
    csv_cells.cc
    deeplabcut_csv.cc
    dlc_writer.cc
    dltdv_xypts.cc
    joints_csv_reader.cc
    mot_writer.cc
    opensim_motion.cc
    point_mapping.cc
    study_manifest.cc
    table_frames.cc
    trial_exports.cc
    trial_tables.cc
    trc_writer.cc
  DEPS gaitkit::config gaitkit::util yaml-cpp)
