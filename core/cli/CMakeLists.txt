# The `ejecta` program: commands over the runtime and the tools.
file(GLOB EJECTA_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_executable(ejecta ${EJECTA_CLI_SOURCES})
target_link_libraries(ejecta PRIVATE ejecta_tools ejecta_core yaml-cpp spdlog::spdlog CLI11::CLI11
  nlohmann_json::nlohmann_json ejecta_warnings)
set_target_properties(ejecta PROPERTIES EXPORT_NAME ejecta RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ejecta EXPORT ejectaTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
