# What a user reads: the paper table, and the trial report (report.html and its figures). One
# source per line.
gaitkit_add_library(report
  SOURCES
    figures_energy.cc
    figures_kinematics.cc
    figures_quality.cc
    gnuplot_svg.cc
    html_report.cc
    leg_series.cc
    overlay_stills.cc
    overlay_video.cc
    paper_report.cc
    report_figure.cc
    source_paper.cc
    study_report.cc
    study_tables.cc
    trial_folder.cc
  DEPS gaitkit::io gaitkit::config gaitkit::camera gaitkit::fit gaitkit::gait gaitkit::dynamics gaitkit::synth gaitkit::geometry gaitkit::video gaitkit::util
       nlohmann_json::nlohmann_json ${OpenCV_LIBS})
