find_package(GTest REQUIRED)
include(GoogleTest)

# Test-only plugins (good, ABI mismatch, duplicate name, missing symbol): tests/plugins/*.
set(EJECTA_TEST_PLUGIN_DIR "${CMAKE_BINARY_DIR}/test-plugins")
add_subdirectory(plugins)

set(EJECTA_TEST_DEFINES
  EJECTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  EJECTA_BINARY_DIR="${CMAKE_BINARY_DIR}"
  EJECTA_CLI="$<TARGET_FILE:ejecta>"
  EJECTA_TEST_PLUGIN_DIR="${EJECTA_TEST_PLUGIN_DIR}"
  EJECTA_PLUGIN_BUILD_DIR="${EJECTA_PLUGIN_BUILD_DIR}")

# One GoogleTest program per folder; every *.cpp in it is part of the program.
foreach(_suite unit integration verification)
  file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_suite}/*.cpp")
  if(_sources)
    if(_suite STREQUAL "unit")
      # Unit tests exercise plugin components directly: compile their sources (not their
      # plugin.cpp entry points) into the test program.
      file(GLOB _component_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/plugins/*/*.cpp")
      list(FILTER _component_sources EXCLUDE REGEX "/plugin\\.cpp$")
      list(APPEND _sources ${_component_sources})
    endif()
    add_executable(ejecta_${_suite}_tests ${_sources} support/test_support.cpp)
    target_include_directories(ejecta_${_suite}_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support"
      "${CMAKE_SOURCE_DIR}/core/cli/src")
    target_link_libraries(ejecta_${_suite}_tests PRIVATE ejecta_tools ejecta_core yaml-cpp hdf5::hdf5
      spdlog::spdlog nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main ejecta_hot_flags)
    target_compile_definitions(ejecta_${_suite}_tests PRIVATE ${EJECTA_TEST_DEFINES} BOOST_DLL_USE_STD_FS)
    add_dependencies(ejecta_${_suite}_tests ejecta ejecta_plugins ejecta_test_plugins)
    # The Quickstart.* tests share one run of the quickstart (test_support.hpp: shared_cli_run),
    # made by the first of them and read by the rest. Run at once, the others would only wait
    # for it and hold ctest's second slot idle (3.5 minutes of the ASan job): a resource lock
    # runs them one after another, so only the first pays for the run.
    set(_shared "Quickstart.*")
    gtest_discover_tests(ejecta_${_suite}_tests
      WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
      TEST_FILTER "-${_shared}"
      PROPERTIES LABELS ${_suite} ENVIRONMENT "EJECTA_PLUGIN_PATH="
      DISCOVERY_TIMEOUT 60)
    if(_suite STREQUAL "integration")
      gtest_discover_tests(ejecta_${_suite}_tests
        WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
        TEST_FILTER "${_shared}"
        PROPERTIES LABELS ${_suite} ENVIRONMENT "EJECTA_PLUGIN_PATH=" RESOURCE_LOCK quickstart-run
        DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()

# Install into a temporary prefix and build plugins out of tree against it (tests/install/).
add_subdirectory(install)

if(EJECTA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
