# ejecta_add_plugin(<target> SOURCES <files...> [OUTPUT_DIRECTORY <dir>] [NO_MANIFEST] [NO_INSTALL])
#
# Builds an Ejecta plugin: a shared library named libejecta-<OUTPUT_NAME>.so with hidden symbol
# visibility (only the versioned entry point is exported, and the SDK's abi.hpp stamps it with the
# ABI version and build fingerprint the loader checks), linked against libejecta_core, written to
# OUTPUT_DIRECTORY (default: the plugin folder in tree, the current binary folder out of tree),
# and installed to <prefix>/<libdir>/ejecta/plugins. After the build, `ejecta plugins --write-manifest`
# records which components the library registers in <library>.manifest.json, so that a run can
# pick the libraries it needs without loading the others. Works in tree and out of tree
# (find_package(ejecta) provides this function and the ejecta::sdk target).
function(ejecta_add_plugin target)
  cmake_parse_arguments(ARG "NO_MANIFEST;NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "ejecta_add_plugin(${target}): no SOURCES given")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "ejecta_add_plugin(${target}): unknown arguments '${ARG_UNPARSED_ARGUMENTS}' "
                        "(known: SOURCES, OUTPUT_DIRECTORY, NO_MANIFEST, NO_INSTALL)")
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET ejecta_plugins AND NOT ARG_NO_INSTALL)  # in tree: the aggregate the tests depend on
    add_dependencies(ejecta_plugins ${target})
  endif()
  if(TARGET ejecta_core)
    target_link_libraries(${target} PRIVATE ejecta_core ejecta_hot_flags)
  else()
    # Out of tree: the installed package. ejecta::core brings the SDK headers, C++20 and OpenMP;
    # linking it records libejecta_core as a dependency, so the library also loads outside ejecta.
    target_link_libraries(${target} PRIVATE ejecta::core)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3> -fno-math-errno)
    if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
      message(STATUS "ejecta_add_plugin(${target}): no CMAKE_BUILD_TYPE given; building unoptimised "
                     "(configure with -DCMAKE_BUILD_TYPE=Release for production runs)")
    endif()
  endif()
  if(NOT ARG_OUTPUT_DIRECTORY)
    if(DEFINED EJECTA_PLUGIN_BUILD_DIR)
      set(ARG_OUTPUT_DIRECTORY "${EJECTA_PLUGIN_BUILD_DIR}")
    else()
      set(ARG_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    endif()
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX "libejecta-"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  if(NOT ARG_NO_MANIFEST)
    if(TARGET ejecta)
      set(_ejecta_exe $<TARGET_FILE:ejecta>)
      add_dependencies(${target} ejecta)
    else()
      set(_ejecta_exe ejecta::ejecta)
    endif()
    add_custom_command(TARGET ${target} POST_BUILD
      COMMAND ${_ejecta_exe} plugins --write-manifest $<TARGET_FILE:${target}>
      COMMENT "Writing the component manifest of ${target}")
  endif()
  if(NOT ARG_NO_INSTALL)
    include(GNUInstallDirs)
    if(NOT DEFINED EJECTA_PLUGIN_INSTALL_DIR)
      set(EJECTA_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/ejecta/plugins")
    endif()
    # Installed, the library still finds libejecta_core by itself (for tools other than ejecta
    # that open it): beside ejecta's own plugins that is $ORIGIN/../.., and out of tree also the
    # folder of the ejecta::core it was linked against.
    file(RELATIVE_PATH _to_libdir "/${EJECTA_PLUGIN_INSTALL_DIR}" "/${CMAKE_INSTALL_LIBDIR}")
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_libdir}" INSTALL_RPATH_USE_LINK_PATH ON)
    install(TARGETS ${target} LIBRARY DESTINATION "${EJECTA_PLUGIN_INSTALL_DIR}")
    if(NOT ARG_NO_MANIFEST)
      install(FILES "$<TARGET_FILE:${target}>.manifest.json" DESTINATION "${EJECTA_PLUGIN_INSTALL_DIR}")
    endif()
  endif()
endfunction()
