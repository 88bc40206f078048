# Threads: the staging folder's background writes (std::async).
find_package(Threads REQUIRED)
gaitkit_add_library(util
  SOURCES atomic_file.cc progress.cc stats.cc yaml_reader.cc
    staged_folder.cc
    number_format.cc
    csv_writer.cc
  DEPS yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads)
target_sources(gaitkit_util PRIVATE input_limits.cc)
