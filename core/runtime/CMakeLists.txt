# libejecta_core: the runtime. Plugins link this library and nothing else of the core.
file(GLOB EJECTA_CORE_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp")
add_library(ejecta_core SHARED ${EJECTA_CORE_SOURCES})
# The installed plugin folder relative to the installed libejecta_core (see PluginLoader).
file(RELATIVE_PATH EJECTA_PLUGIN_DIR_FROM_LIBDIR "/${CMAKE_INSTALL_LIBDIR}" "/${EJECTA_PLUGIN_INSTALL_DIR}")
set_target_properties(ejecta_core PROPERTIES OUTPUT_NAME ejecta_core EXPORT_NAME core
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
target_include_directories(ejecta_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ejecta_core
  PUBLIC ejecta_sdk OpenMP::OpenMP_CXX
  PRIVATE yaml-cpp spdlog::spdlog hdf5::hdf5 nlohmann_json::nlohmann_json ejecta_hot_flags ejecta_warnings ${CMAKE_DL_LIBS})
target_compile_definitions(ejecta_core PRIVATE
  BOOST_DLL_USE_STD_FS
  EJECTA_PLUGIN_BUILD_DIR="${EJECTA_PLUGIN_BUILD_DIR}"
  EJECTA_CORE_BUILD_LIBDIR="${CMAKE_BINARY_DIR}/lib"
  EJECTA_PLUGIN_DIR_FROM_LIBDIR="${EJECTA_PLUGIN_DIR_FROM_LIBDIR}"
  EJECTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(ejecta_core PRIVATE ${Boost_INCLUDE_DIRS})

# The git revision goes into the run manifest.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}"
  OUTPUT_VARIABLE EJECTA_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT EJECTA_GIT_REVISION)
  set(EJECTA_GIT_REVISION "unknown")
endif()
target_compile_definitions(ejecta_core PRIVATE EJECTA_GIT_REVISION="${EJECTA_GIT_REVISION}")

install(TARGETS ejecta_core EXPORT ejectaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
