# The randomised stress suite (issue 12): one ctest per scene in scenes/ (label `stress`),
# then stress_summary, which runs after them all (DEPENDS: it runs even when one failed, so
# the table is printed) and prints the per-scene table
# and the confidence calibration. The scenes are drawn by generate_scenes.py.
add_library(gaitkit_stress_metrics STATIC stress_metrics.cc)
target_include_directories(gaitkit_stress_metrics PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(gaitkit_stress_metrics PUBLIC nlohmann_json::nlohmann_json gaitkit_options)

add_executable(stress_scene_test stress_scene_test.cc)
target_include_directories(stress_scene_test PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stress_scene_test PRIVATE gaitkit_stress_metrics gaitkit::pipeline
                      gaitkit::camera GTest::gtest gaitkit_options)
target_compile_definitions(stress_scene_test PRIVATE GAITKIT_BINARY="$<TARGET_FILE:gaitkit>")
add_dependencies(stress_scene_test gaitkit)

add_executable(stress_summary_test stress_summary_test.cc)
target_include_directories(stress_summary_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(stress_summary_test PRIVATE gaitkit_stress_metrics GTest::gtest gaitkit_options)

set(stress_results ${CMAKE_CURRENT_BINARY_DIR}/stress_results)
file(GLOB stress_scene_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/scenes
     ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*)
list(SORT stress_scene_dirs)
set(stress_scenes "")
set(stress_tests "")
foreach(scene ${stress_scene_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${scene}/scene.yaml)
    list(APPEND stress_scenes ${scene})
    list(APPEND stress_tests stress_${scene})
    add_test(NAME stress_${scene}
             COMMAND stress_scene_test --scene ${scene} --results ${stress_results})
    set_tests_properties(stress_${scene} PROPERTIES LABELS stress TIMEOUT 600)
  endif()
endforeach()
add_test(NAME stress_summary
         COMMAND stress_summary_test --results ${stress_results} ${stress_scenes})
set_tests_properties(stress_summary PROPERTIES LABELS stress DEPENDS "${stress_tests}")
