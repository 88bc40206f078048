# What a user reads: the paper table (and later the overlay and report.html). One source per line.
gaitkit_add_library(report
  SOURCES
    overlay_video.cc
    paper_report.cc
    source_paper.cc
    study_report.cc
    study_tables.cc
  DEPS gaitkit::io gaitkit::config gaitkit::camera gaitkit::fit gaitkit::gait gaitkit::dynamics gaitkit::synth gaitkit::geometry gaitkit::util
       nlohmann_json::nlohmann_json ${OpenCV_LIBS})
