# libFuzzer targets, one per text reader (issue 17). Built only with -DGAITKIT_FUZZ=ON and
# clang (scripts/fuzz.sh does both, into build-fuzz/, under ASan and UBSan). Seeds in corpus/.
# One target per line.
set(GAITKIT_FUZZ_TARGETS
  subject
  scene
  camera_yaml
  plane_yaml
  markers_csv
  deeplabcut
  dltdv
  opensim_mot
  board_file
  board_spec
  point_mapping
  pixels_csv
  trial_yaml
  study_csv
)
# The readers alone, not their layers' libraries: gaitkit::config links fit, gait, dynamics,
# synth and track (Ceres and the whole pipeline), and compiling all of that with clang under
# ASan + coverage took most of an hour on 2 cores; the readers are ~20 translation units.
# Static libraries, so each target links only the objects it references, in three steps so
# that the camera-file targets can build (and start fuzzing) before the rest: the camera
# layer's readers (gaitkit_fuzz_readers), then config's (subject, scene, trial files) and
# io's. A reader that gains a dependency shows up here as an undefined symbol at link time:
# add its source below.
function(gaitkit_fuzz_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/src/gaitkit/)
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE gaitkit_options)
endfunction()
gaitkit_fuzz_library(gaitkit_fuzz_readers
  SOURCES
    camera/apriltag_detector.cc
    camera/board.cc
    camera/board_detection.cc
    camera/camera_file.cc
    camera/camera_model.cc
    camera/charuco_board.cc
    camera/plane_scale_uncertainty.cc
    camera/walking_plane.cc
  DEPS gaitkit::util Eigen3::Eigen ${OpenCV_LIBS} apriltag::apriltag)
gaitkit_fuzz_library(gaitkit_fuzz_config_readers
  SOURCES
    config/scene_config.cc
    config/subject.cc
    config/trial_config.cc
    dynamics/body_inertia.cc
    dynamics/metabolic.cc
    geometry/dh_chain.cc
  DEPS gaitkit_fuzz_readers Ceres::ceres yaml-cpp)
gaitkit_fuzz_library(gaitkit_fuzz_io_readers
  SOURCES
    io/csv_cells.cc
    io/deeplabcut_csv.cc
    io/dltdv_xypts.cc
    io/markers_csv_reader.cc
    io/opensim_motion.cc
    io/point_mapping.cc
    io/study_calibration.cc
    io/study_manifest.cc
    io/trial_tables.cc
  DEPS gaitkit_fuzz_config_readers)
# Which of the three each target needs.
set(GAITKIT_FUZZ_CAMERA_TARGETS camera_yaml plane_yaml pixels_csv board_file board_spec)
set(GAITKIT_FUZZ_CONFIG_TARGETS subject scene trial_yaml)
foreach(target ${GAITKIT_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_${target}.cc)
  if(target IN_LIST GAITKIT_FUZZ_CAMERA_TARGETS)
    target_link_libraries(fuzz_${target} PRIVATE gaitkit_fuzz_readers gaitkit_options)
  elseif(target IN_LIST GAITKIT_FUZZ_CONFIG_TARGETS)
    target_link_libraries(fuzz_${target} PRIVATE gaitkit_fuzz_config_readers gaitkit_options)
  else()
    target_link_libraries(fuzz_${target} PRIVATE gaitkit_fuzz_io_readers gaitkit_options)
  endif()
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
