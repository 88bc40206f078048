add_executable(gaitkit main.cc paper_command.cc synth_command.cc calibrate_command.cc track_command.cc
  fit_command.cc run_command.cc
  export_command.cc
  report_command.cc
  study_command.cc)
target_sources(gaitkit PRIVATE library_logging.cc)
target_include_directories(gaitkit PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gaitkit PRIVATE gaitkit::pipeline gaitkit::camera CLI11::CLI11 gaitkit_options)
