# The SDK: public headers for plugin authors (ejecta::sdk), its CMake package and the template.
add_library(ejecta_sdk INTERFACE)
add_library(ejecta::sdk ALIAS ejecta_sdk)
target_include_directories(ejecta_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${EJECTA_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ejecta_sdk INTERFACE Eigen3::Eigen)
target_compile_features(ejecta_sdk INTERFACE cxx_std_20)
set_target_properties(ejecta_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS ejecta_sdk EXPORT ejectaTargets)

install(DIRECTORY include/ejecta DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES "${EJECTA_GENERATED_INCLUDE}/ejecta/sdk/sdk_build.hpp"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ejecta/sdk)

# The CMake package: <prefix>/lib/cmake/ejecta/ejectaConfig.cmake, so that an out-of-tree plugin's
# CMakeLists.txt says find_package(ejecta) and ejecta_add_plugin(...) (sdk/template/). The
# exported targets are ejecta::sdk, ejecta::core and ejecta::ejecta (core/CMakeLists.txt).
include(CMakePackageConfigHelpers)
set(EJECTA_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ejecta")
configure_package_config_file(cmake/ejectaConfig.cmake.in
  "${CMAKE_BINARY_DIR}/package/ejectaConfig.cmake"
  INSTALL_DESTINATION "${EJECTA_PACKAGE_DIR}"
  PATH_VARS EJECTA_PLUGIN_INSTALL_DIR)
# 0.x: a new minor version may change the SDK, so only the same major.minor is compatible.
write_basic_package_version_file("${CMAKE_BINARY_DIR}/package/ejectaConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(EXPORT ejectaTargets NAMESPACE ejecta:: DESTINATION "${EJECTA_PACKAGE_DIR}")
install(FILES "${CMAKE_BINARY_DIR}/package/ejectaConfig.cmake"
              "${CMAKE_BINARY_DIR}/package/ejectaConfigVersion.cmake"
              cmake/EjectaPlugin.cmake
        DESTINATION "${EJECTA_PACKAGE_DIR}")
# The template plugin, to copy from: <prefix>/share/ejecta/template.
install(DIRECTORY template/ DESTINATION "${CMAKE_INSTALL_DATADIR}/ejecta/template")
