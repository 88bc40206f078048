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
foreach(target ${GAITKIT_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${target} PRIVATE gaitkit::io gaitkit::config gaitkit::camera
                                               gaitkit_options)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
