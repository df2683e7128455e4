# Install.Prefix: install this build into a fresh prefix and check what an author gets there.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
run("install" COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}")

# The layout: the program, the core, the in-tree plugins with their manifests, the SDK headers,
# the CMake package, the template.
foreach(_f bin/ejecta lib/libejecta_core.so lib/libejecta_tools.so
           lib/ejecta/plugins/libejecta-eos-tillotson.so lib/ejecta/plugins/libejecta-eos-tillotson.so.manifest.json
           include/ejecta/sdk/sdk.hpp include/ejecta/sdk/sdk_build.hpp include/ejecta/sdk/eos.hpp
           include/ejecta/sdk/plugin.hpp include/ejecta/sdk/registrar.hpp include/ejecta/sdk/parameters.hpp
           include/ejecta/sdk/particles.hpp include/ejecta/sdk/units.hpp
           lib/cmake/ejecta/ejectaConfig.cmake lib/cmake/ejecta/ejectaConfigVersion.cmake
           lib/cmake/ejecta/ejectaTargets.cmake lib/cmake/ejecta/EjectaPlugin.cmake
           share/ejecta/template/CMakeLists.txt share/ejecta/template/conformance.yaml
           share/ejecta/template/scenario.yaml share/ejecta/template/README.md)
  if(NOT EXISTS "${PREFIX}/${_f}")
    message(FATAL_ERROR "the install lacks ${_f}")
  endif()
endforeach()
# Only the SDK is public: no core headers, no generator template, no test plugins.
foreach(_f include/ejecta/core include/ejecta/tools include/ejecta/sdk/sdk_build.hpp.in lib/ejecta/plugins/libejecta-test-good.so)
  if(EXISTS "${PREFIX}/${_f}")
    message(FATAL_ERROR "the install should not contain ${_f}")
  endif()
endforeach()

# The installed ejecta searches its own plugin folder, found from where libejecta_core is, and
# not the build tree it came from.
run("installed ejecta plugins" COMMAND "${EJECTA}" plugins ENV EJECTA_PLUGIN_PATH= OUTPUT out)
expect_in("installed ejecta plugins" "${out}" "${PREFIX}/lib/ejecta/plugins\n"
          "libejecta-eos-tillotson.so" "eos.tillotson" "gravity.octree")
expect_not_in("installed ejecta plugins" "${out}" "${BUILD_DIR}/plugins" "refused")
