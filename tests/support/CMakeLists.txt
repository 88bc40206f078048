# Reference-data code only the tests use (the ostrich's OpenSim model and the Rankin et al. 2016
# trial); the gaitkit binary does not link it.
add_library(gaitkit_test_support STATIC opensim_model.cc ostrich_rankin2016.cc)
target_include_directories(gaitkit_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gaitkit_test_support PUBLIC gaitkit::io gaitkit::util PRIVATE gaitkit_options)
