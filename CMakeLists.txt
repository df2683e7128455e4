cmake_minimum_required(VERSION 3.25)
project(ejecta VERSION 0.1.0 LANGUAGES C CXX)

# Ejecta: gravity-regime SPH impact simulations. See README.md and docs/architecture.md.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EJECTA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EJECTA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(EJECTA_NATIVE "Tune hot code for this machine (-march=native)" OFF)
option(EJECTA_BUILD_FUZZERS "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake" "${CMAKE_CURRENT_SOURCE_DIR}/sdk/cmake")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Hot code: -O3 and -fno-math-errno (GCC 12 does not vectorise loops that call sqrt without it).
add_library(ejecta_hot_flags INTERFACE)
target_compile_options(ejecta_hot_flags INTERFACE
  $<$<CONFIG:Release,RelWithDebInfo>:-O3> -fno-math-errno
  $<$<BOOL:${EJECTA_NATIVE}>:-march=native>)
add_library(ejecta_warnings INTERFACE)
target_compile_options(ejecta_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# Where plugins are put in the build tree and in the install prefix: the loader searches both.
set(EJECTA_PLUGIN_BUILD_DIR "${CMAKE_BINARY_DIR}/plugins")
set(EJECTA_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/ejecta/plugins")

include(EjectaFingerprint)
include(EjectaPlugin)

add_subdirectory(sdk)
add_subdirectory(core)
add_subdirectory(plugins)
if(EJECTA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EJECTA_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
