# libejecta_tools: the applications built on the runtime (verification problems, bombardment
# Monte Carlo, size sampling, EOS conformance, placement quality, plots, reference docs). Only
# the CLI and the tests link it; plugins never do.
file(GLOB EJECTA_TOOLS_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/src/verification/*.cpp")
add_library(ejecta_tools SHARED ${EJECTA_TOOLS_SOURCES})
set_target_properties(ejecta_tools PROPERTIES OUTPUT_NAME ejecta_tools EXPORT_NAME tools
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
target_include_directories(ejecta_tools PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ejecta_tools
  PUBLIC ejecta_core
  PRIVATE yaml-cpp spdlog::spdlog hdf5::hdf5 nlohmann_json::nlohmann_json ejecta_hot_flags ejecta_warnings)
install(TARGETS ejecta_tools EXPORT ejectaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
