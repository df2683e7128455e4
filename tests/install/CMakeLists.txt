# Install and out-of-tree tests: ejecta is installed into a temporary prefix (a ctest fixture),
# then plugins are built against that install exactly as an author outside this tree would:
#   Install.Prefix           cmake --install into build/install-test/prefix; the layout; the
#                            installed ejecta finds its own plugins and no build tree's
#   Install.TemplatePlugin   sdk/template copied from the prefix, configured with find_package,
#                            built, listed by `ejecta plugins`, its conformance data passed, its
#                            scenario run to the end, then installed beside ejecta's plugins
#   Install.AbiMismatch      the template's sources built against a copy of the SDK that says
#                            ABI MAJOR-1: refused, the message naming both versions
#   Install.Tutorial         every code block of docs/plugin-authoring/ extracted and built
# The scripts run cmake as a user would, with this build's compiler and flags (a sanitizer build
# must build its plugins with the same sanitizer: the fingerprint says so).
set(EJECTA_INSTALL_TEST_DIR "${CMAKE_BINARY_DIR}/install-test")
set(_common
  -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
  -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DWORK_DIR=${EJECTA_INSTALL_TEST_DIR}
  -DPREFIX=${EJECTA_INSTALL_TEST_DIR}/prefix
  -DGENERATOR=${CMAKE_GENERATOR}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
  "-DLINKER_FLAGS=${CMAKE_SHARED_LINKER_FLAGS}"
  -DABI_MAJOR=${EJECTA_ABI_MAJOR}
  -DABI_MINOR=${EJECTA_ABI_MINOR}
  -DEJECTA_VERSION=${PROJECT_VERSION})

add_test(NAME Install.Prefix
  COMMAND ${CMAKE_COMMAND} ${_common} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(Install.Prefix PROPERTIES FIXTURES_SETUP ejecta_install LABELS install)

foreach(_t TemplatePlugin AbiMismatch Tutorial)
  string(REGEX REPLACE "([a-z])([A-Z])" "\\1_\\2" _script "${_t}")
  string(TOLOWER "${_script}" _script)
  add_test(NAME Install.${_t}
    COMMAND ${CMAKE_COMMAND} ${_common} -P ${CMAKE_CURRENT_SOURCE_DIR}/${_script}.cmake)
  set_tests_properties(Install.${_t} PROPERTIES FIXTURES_REQUIRED ejecta_install LABELS install
    ENVIRONMENT "EJECTA_PLUGIN_PATH=" TIMEOUT 600)
endforeach()
