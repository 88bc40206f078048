add_executable(dynamics_bench dynamics_bench.cc)
target_include_directories(dynamics_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dynamics_bench PRIVATE gaitkit::pipeline benchmark::benchmark gaitkit_options)

add_executable(fit_bench fit_bench.cc)
target_include_directories(fit_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fit_bench PRIVATE gaitkit::fit gaitkit::pipeline benchmark::benchmark
                      benchmark::benchmark_main gaitkit_options)

add_executable(run_bench run_bench.cc)
target_include_directories(run_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(run_bench PRIVATE gaitkit::pipeline opencv_videoio benchmark::benchmark
                      gaitkit_options)
add_executable(track_bench track_bench.cc)
target_include_directories(track_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(track_bench PRIVATE gaitkit::pipeline gaitkit::track nlohmann_json::nlohmann_json
                      opencv_videoio benchmark::benchmark gaitkit_options)
