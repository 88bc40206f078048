include(GoogleTest)
add_subdirectory(support)

# gaitkit_add_test(NAME SOURCES... DEPS ...): one test binary per layer, registered with ctest.
function(gaitkit_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
  # opencv_videoio: tests read and write videos through OpenCV as an independent check of our
  # own decoder (the product itself no longer links it, video/frame_reader.h).
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} opencv_videoio GTest::gtest_main
                                        gaitkit_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

gaitkit_add_test(util_test
  SOURCES util/yaml_reader_test.cc util/atomic_file_test.cc util/stats_test.cc util/progress_test.cc
          util/csv_writer_test.cc
          util/staged_folder_test.cc
  DEPS gaitkit::util)
gaitkit_add_test(geometry_test
  SOURCES geometry/dh_chain_test.cc geometry/planar_leg_ik_test.cc geometry/workspace_test.cc
  DEPS gaitkit::geometry)
gaitkit_add_test(dynamics_test
  SOURCES dynamics/body_inertia_test.cc dynamics/newton_euler_test.cc dynamics/energy_test.cc
          dynamics/power_test.cc dynamics/metabolic_test.cc dynamics/savitzky_golay_test.cc
  DEPS gaitkit::dynamics Ceres::ceres)
gaitkit_add_test(gait_test
  SOURCES gait/contact_detection_test.cc gait/gait_parameters_test.cc gait/stride_analysis_test.cc gait/sample_truth_gait_test.cc
          gait/cycle_normalization_test.cc gait/floor_line_test.cc
          gait/robust_gait_test.cc
          gait/swing_profile_test.cc
          gait/treadmill_test.cc
  DEPS gaitkit::gait nlohmann_json::nlohmann_json)
gaitkit_add_test(pipeline_test
  SOURCES
    pipeline/fit_robustness_test.cc
    pipeline/gait_tables_test.cc
    pipeline/point_import_test.cc
    pipeline/sample_fit_test.cc
    pipeline/scene_fit_test.cc
    pipeline/source_paper_test.cc
    pipeline/subject_test.cc
    pipeline/synth_run_test.cc
    pipeline/track_run_test.cc
    pipeline/trial_energy_test.cc
    pipeline/trial_fit_test.cc
  DEPS gaitkit::pipeline gaitkit::fit nlohmann_json::nlohmann_json)
gaitkit_add_test(treadmill_run_test
  SOURCES pipeline/treadmill_run_test.cc
  DEPS gaitkit::pipeline gaitkit::fit nlohmann_json::nlohmann_json)
gaitkit_add_test(ostrich_test
  SOURCES pipeline/opensim_motion_test.cc pipeline/ostrich_test.cc
  DEPS gaitkit::pipeline gaitkit::dynamics gaitkit_test_support)
gaitkit_add_test(io_test
  SOURCES
    io/export_writers_test.cc
    io/study_manifest_test.cc
  DEPS gaitkit::io)
gaitkit_add_test(detect_test
  SOURCES detect/color_blob_detector_test.cc detect/blurred_tag_match_test.cc detect/smear_matting_test.cc
  DEPS gaitkit::detect gaitkit::pipeline)
gaitkit_add_test(track_test
  SOURCES track/color_tracking_test.cc
          track/color_marker_tracker_test.cc
          track/colour_gate_test.cc
  DEPS gaitkit::pipeline nlohmann_json::nlohmann_json)
target_compile_definitions(track_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(track_test gaitkit)
gaitkit_add_test(fit_test
  SOURCES fit/leg_fit_test.cc fit/banded_covariance_test.cc
          fit/pose_determination_test.cc
  DEPS gaitkit::fit gaitkit::synth)
gaitkit_add_test(synth_test
  SOURCES synth/synthetic_gait_test.cc synth/renderer_test.cc
  DEPS gaitkit::synth)
gaitkit_add_test(cli_test
  SOURCES cli/cli_test.cc
  DEPS gaitkit::util nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(cli_test gaitkit)
gaitkit_add_test(camera_test
  SOURCES camera/synthetic_views.cc camera/intrinsic_calibration_test.cc camera/real_data_test.cc
          camera/walking_plane_test.cc camera/board_test.cc camera/view_selection_test.cc
          camera/camera_and_plane_test.cc
          camera/plane_scale_uncertainty_test.cc
  DEPS gaitkit::camera)
gaitkit_add_test(calibrate_cli_test
  SOURCES cli/calibrate_cli_test.cc
  DEPS gaitkit::util nlohmann_json::nlohmann_json Eigen3::Eigen ${OpenCV_LIBS})
target_compile_definitions(calibrate_cli_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(calibrate_cli_test gaitkit)
gaitkit_add_test(fit_import_cli_test
  SOURCES cli/fit_import_cli_test.cc
  DEPS gaitkit::pipeline nlohmann_json::nlohmann_json)
target_compile_definitions(fit_import_cli_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(fit_import_cli_test gaitkit)
gaitkit_add_test(run_cli_test
  SOURCES cli/run_cli_test.cc
  DEPS gaitkit::util nlohmann_json::nlohmann_json)
target_compile_definitions(run_cli_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(run_cli_test gaitkit)
gaitkit_add_test(treadmill_cli_test
  SOURCES cli/treadmill_cli_test.cc
  DEPS gaitkit::util nlohmann_json::nlohmann_json)
target_compile_definitions(treadmill_cli_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(treadmill_cli_test gaitkit)
gaitkit_add_test(tag_track_test
  SOURCES track/tag_marker_tracker_test.cc pipeline/track_tags_test.cc
  DEPS gaitkit::track gaitkit::pipeline nlohmann_json::nlohmann_json)
gaitkit_add_test(output_atomicity_test
  SOURCES cli/output_atomicity_test.cc
  DEPS gaitkit::util nlohmann_json::nlohmann_json)
target_compile_definitions(output_atomicity_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(output_atomicity_test gaitkit)
gaitkit_add_test(fuzz_replay_test
  SOURCES fuzz/fuzz_replay_test.cc
  DEPS gaitkit::io gaitkit::config gaitkit::camera)
add_test(NAME bad_input_corpus
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bad_input/run_bad_input.sh
                 $<TARGET_FILE:gaitkit> ${PROJECT_SOURCE_DIR})
set_tests_properties(bad_input_corpus PROPERTIES TIMEOUT 600)
gaitkit_add_test(independent_energy_test
  SOURCES dynamics/independent_energy_test.cc
  DEPS gaitkit::config gaitkit::synth gaitkit::geometry nlohmann_json::nlohmann_json)
gaitkit_add_test(determinism_test
  SOURCES pipeline/determinism_test.cc
  DEPS gaitkit::pipeline)
target_compile_definitions(determinism_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(determinism_test gaitkit)

# Many trials (issue 16): the Snakemake workflow locally and on a one-node SLURM cluster the
# test starts itself (skipped, exit 77, with its reason when the daemons cannot run), and the
# installed library used through find_package(gaitkit) by tests/consumer. They run the three
# samples on both cores, so they run one at a time.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME study_workflow
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/study_workflow_test.py
                 --gaitkit $<TARGET_FILE:gaitkit> --source ${PROJECT_SOURCE_DIR})
add_test(NAME study_slurm
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/study_slurm_test.py
                 --gaitkit $<TARGET_FILE:gaitkit> --source ${PROJECT_SOURCE_DIR})
add_test(NAME install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(study_workflow study_slurm install_consumer PROPERTIES
                     RUN_SERIAL TRUE TIMEOUT 900)
set_tests_properties(study_slurm PROPERTIES SKIP_RETURN_CODE 77)
gaitkit_add_test(report_test
  SOURCES report/html_report_test.cc
  DEPS gaitkit::report nlohmann_json::nlohmann_json)
target_compile_definitions(report_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(report_test gaitkit)
# The report in headless Chromium (Debian's chromium), one ctest per case; screenshots in
# <build>/report_screenshots/.
foreach(report_case dove_slow dove_moderate robot_walk partial foot_never_lands broken)
  add_test(NAME report_browser_${report_case}
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/report/browser_test.sh $<TARGET_FILE:gaitkit>
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/report_screenshots ${report_case})
  set_tests_properties(report_browser_${report_case} PROPERTIES TIMEOUT 300)
endforeach()
gaitkit_add_test(video_test
  SOURCES video/video_io_test.cc
  DEPS gaitkit::video)
add_subdirectory(stress)
# The measured pipeline's energy (fit → smoother → energy) against the closed-form truth of
# tests/support/closed_form_energy.h (issue 17).
gaitkit_add_test(measured_energy_test
  SOURCES pipeline/measured_energy_test.cc
  DEPS gaitkit::pipeline gaitkit::fit gaitkit::synth nlohmann_json::nlohmann_json)
