# Install.AbiMismatch: the template's EOS built against the SDK of an older ejecta (a copy of the
# installed headers whose abi.hpp says ABI MAJOR-1) is refused by this ejecta, and the message
# names both versions and what to do.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
math(EXPR old_major "${ABI_MAJOR} - 1")
set(old "${WORK_DIR}/old-sdk")
file(REMOVE_RECURSE "${old}")
file(COPY "${PREFIX}/include" DESTINATION "${old}")
file(READ "${old}/include/ejecta/sdk/abi.hpp" abi)
string(REPLACE "#define EJECTA_ABI_MAJOR ${ABI_MAJOR}\n" "#define EJECTA_ABI_MAJOR ${old_major}\n" abi "${abi}")
file(WRITE "${old}/include/ejecta/sdk/abi.hpp" "${abi}")

# The project: the template's sources, compiled with the old headers first on the include path
# (no manifest: the manifest writer is this ejecta, which refuses the library, as it should).
set(proj "${WORK_DIR}/abi-mismatch")
file(REMOVE_RECURSE "${proj}")
file(MAKE_DIRECTORY "${proj}")
file(WRITE "${proj}/CMakeLists.txt" "cmake_minimum_required(VERSION 3.25)
project(abi-mismatch LANGUAGES CXX)
find_package(ejecta REQUIRED)
ejecta_add_plugin(eos-murnaghan SOURCES \"${PREFIX}/share/ejecta/template/plugin.cpp\"
  \"${PREFIX}/share/ejecta/template/murnaghan_eos.cpp\" NO_MANIFEST)
target_include_directories(eos-murnaghan BEFORE PRIVATE \"${old}/include\")
")
configure_and_build("the old plugin" "${proj}" "${proj}/build")

# The copied headers keep this ejecta's minor version: only the major is older.
set(expected "was built for plugin ABI ${old_major}.${ABI_MINOR}, but this ejecta (${EJECTA_VERSION}) provides plugin ABI ${ABI_MAJOR}.${ABI_MINOR}: rebuild the plugin against this ejecta's SDK")
run("ejecta plugins" COMMAND "${EJECTA}" plugins ENV "EJECTA_PLUGIN_PATH=${proj}/build" OUTPUT out)
expect_in("ejecta plugins" "${out}" "libejecta-eos-murnaghan.so" "refused: " "${expected}")

# A scenario naming the EOS stops before anything runs, with the same message (exit 2).
file(READ "${PREFIX}/share/ejecta/template/scenario.yaml" scenario)
string(REPLACE "plugin_paths: [build]" "plugin_paths: [${proj}/build]" scenario "${scenario}")
file(WRITE "${proj}/scenario.yaml" "${scenario}")
run("ejecta check" COMMAND "${EJECTA}" check "${proj}/scenario.yaml" EXPECT_RC 2 OUTPUT out)
expect_in("ejecta check" "${out}" "${expected}")
