cmake_minimum_required(VERSION 3.22)
project(gaitkit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITKIT_WERROR "Treat compiler warnings as errors" OFF)
option(GAITKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAITKIT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GAITKIT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(GAITKIT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

# Every dependency is a Debian package; scripts/install_deps.sh installs them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.0 REQUIRED)
# No videoio in the product: videos are decoded by FFmpeg's libraries (video/frame_reader.h)
# and encoded by the ffmpeg program; the tests and benches link opencv_videoio themselves.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
find_package(apriltag REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings and sanitizers apply to our own targets only, through this interface target.
add_library(gaitkit_options INTERFACE)
target_compile_options(gaitkit_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict hits inside std::string's operator+ at -O3 (GCC bug 105329).
  target_compile_options(gaitkit_options INTERFACE -Wno-restrict)
endif()
if(GAITKIT_WERROR)
  target_compile_options(gaitkit_options INTERFACE -Werror)
endif()
if(GAITKIT_SANITIZE)
  # -O1, the level ASan's own documentation suggests: the Eigen/Ceres translation units take
  # several times longer to compile instrumented at -O3, which put the whole suite out of CI's
  # reach; -O1 keeps the tests' run time within a few times the plain build's. (This flag comes
  # after CMAKE_CXX_FLAGS_RELEASE's -O3 on the command line, so it is the one GCC uses.)
  target_compile_options(gaitkit_options INTERFACE -O1 -fsanitize=address,undefined
                                                   -fno-omit-frame-pointer)
  target_link_options(gaitkit_options INTERFACE -fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # ASan's instrumentation at -O3 makes GCC 12 report -Wmaybe-uninitialized inside
    # libstdc++'s std::regex and Eigen (false positives: GCC's manual warns that sanitizers
    # may cause them); the plain build keeps the warning as an error.
    target_compile_options(gaitkit_options INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
if(GAITKIT_FUZZ)
  # Coverage instrumentation for every library the fuzz targets link; -fsanitize=fuzzer on
  # the targets themselves (tests/fuzz/CMakeLists.txt).
  target_compile_options(gaitkit_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
target_compile_definitions(gaitkit_options INTERFACE GAITKIT_VERSION="${PROJECT_VERSION}")
# Absolute paths go into a generated header (gaitkit/source_paths.h), not the compile flags.
configure_file(cmake/source_paths.h.in ${PROJECT_BINARY_DIR}/generated/gaitkit/source_paths.h @ONLY)
target_include_directories(gaitkit_options INTERFACE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)

# gaitkit_add_library(NAME SOURCES... DEPS ...): one library per layer (DESIGN.md §6).
function(gaitkit_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(gaitkit_${name} STATIC ${ARG_SOURCES})
  add_library(gaitkit::${name} ALIAS gaitkit_${name})
  target_include_directories(gaitkit_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                    $<INSTALL_INTERFACE:include>)
  # Installed as gaitkit::<name> too (cmake/install.cmake, find_package(gaitkit)).
  set_target_properties(gaitkit_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY GAITKIT_LIBRARIES gaitkit_${name})
  target_link_libraries(gaitkit_${name} PUBLIC ${ARG_DEPS} PRIVATE gaitkit_options)
endfunction()

add_subdirectory(src/gaitkit/util)
add_subdirectory(src/gaitkit/video)
add_subdirectory(src/gaitkit/geometry)
add_subdirectory(src/gaitkit/camera)
add_subdirectory(src/gaitkit/detect)
add_subdirectory(src/gaitkit/track)
add_subdirectory(src/gaitkit/fit)
add_subdirectory(src/gaitkit/gait)
add_subdirectory(src/gaitkit/dynamics)
add_subdirectory(src/gaitkit/synth)
add_subdirectory(src/gaitkit/config)
add_subdirectory(src/gaitkit/io)
add_subdirectory(src/gaitkit/report)
add_subdirectory(src/gaitkit/pipeline)
add_subdirectory(src/cli)
# cmake --install: the libraries, headers, gaitkit binary, workflow and gaitkitConfig.cmake.
include(cmake/install.cmake)

if(GAITKIT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GAITKIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(GAITKIT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
