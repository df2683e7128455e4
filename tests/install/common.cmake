# Helpers for the install tests (run with cmake -P; see CMakeLists.txt for the variables).
cmake_minimum_required(VERSION 3.25)

# run(<what> COMMAND ... [EXPECT_RC n] [OUTPUT var] [ENV k=v ...]): runs a command, fails the test
# with its output unless it exits with EXPECT_RC (default 0); stores stdout+stderr in OUTPUT.
function(run what)
  cmake_parse_arguments(R "" "EXPECT_RC;OUTPUT;WORKING_DIRECTORY" "COMMAND;ENV" ${ARGN})
  if(NOT DEFINED R_EXPECT_RC)
    set(R_EXPECT_RC 0)
  endif()
  if(NOT R_WORKING_DIRECTORY)
    set(R_WORKING_DIRECTORY "${WORK_DIR}")
  endif()
  set(_cmd ${R_COMMAND})
  if(R_ENV)
    set(_cmd ${CMAKE_COMMAND} -E env ${R_ENV} ${R_COMMAND})
  endif()
  execute_process(COMMAND ${_cmd} WORKING_DIRECTORY "${R_WORKING_DIRECTORY}"
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  if(NOT "${_rc}" STREQUAL "${R_EXPECT_RC}")
    string(REPLACE ";" " " _shown "${_cmd}")
    message(FATAL_ERROR "${what}: exit ${_rc}, expected ${R_EXPECT_RC}\n  ${_shown}\n${_out}")
  endif()
  message(STATUS "ok: ${what}")
  if(R_OUTPUT)
    set(${R_OUTPUT} "${_out}" PARENT_SCOPE)
  endif()
endfunction()

# expect_in(<what> <text> <needle>...): every needle occurs in text.
function(expect_in what text)
  foreach(_needle IN LISTS ARGN)
    string(FIND "${text}" "${_needle}" _at)
    if(_at EQUAL -1)
      message(FATAL_ERROR "${what}: expected to find\n  ${_needle}\nin\n${text}")
    endif()
  endforeach()
endfunction()

# expect_not_in(<what> <text> <needle>...)
function(expect_not_in what text)
  foreach(_needle IN LISTS ARGN)
    string(FIND "${text}" "${_needle}" _at)
    if(NOT _at EQUAL -1)
      message(FATAL_ERROR "${what}: did not expect\n  ${_needle}\nin\n${text}")
    endif()
  endforeach()
endfunction()

# configure_and_build(<what> <source dir> <build dir> [PREFIX p]): a plugin project built out of
# tree against the installed ejecta, with this build's compiler and flags.
function(configure_and_build what src bin)
  cmake_parse_arguments(B "" "PREFIX" "" ${ARGN})
  if(NOT B_PREFIX)
    set(B_PREFIX "${PREFIX}")
  endif()
  file(REMOVE_RECURSE "${bin}")
  run("${what}: configure" COMMAND ${CMAKE_COMMAND} -S "${src}" -B "${bin}" -G "${GENERATOR}"
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
      "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_SHARED_LINKER_FLAGS=${LINKER_FLAGS}"
      "-DCMAKE_MODULE_LINKER_FLAGS=${LINKER_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}"
      -DCMAKE_PREFIX_PATH=${B_PREFIX})
  run("${what}: build" COMMAND ${CMAKE_COMMAND} --build "${bin}")
endfunction()

set(EJECTA "${PREFIX}/bin/ejecta")
