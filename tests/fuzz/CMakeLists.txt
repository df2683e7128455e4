# libFuzzer targets (clang only; the `fuzz` preset): the scenario loader, the snapshot and
# checkpoint readers, and the plugin loader's check of a library's entry. Each links
# libejecta_core (and libejecta_tools, whose run reader the snapshot target uses), which the
# preset compiles with -fsanitize=fuzzer-no-link (coverage for libFuzzer) and ASan + UBSan.
# tests/fuzz/README.md says how to run them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "EJECTA_BUILD_FUZZERS needs clang (libFuzzer): cmake --preset fuzz")
endif()
foreach(_target scenario snapshot plugin_entry)
  add_executable(ejecta_fuzz_${_target} fuzz_${_target}.cpp)
  target_link_libraries(ejecta_fuzz_${_target} PRIVATE ejecta_tools ejecta_core)
  target_compile_options(ejecta_fuzz_${_target} PRIVATE -fsanitize=fuzzer)
  target_link_options(ejecta_fuzz_${_target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(ejecta_fuzz_${_target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
  # The plugins must be there for the loader to find (scenario) and the program to run.
  add_dependencies(ejecta_fuzz_${_target} ejecta_plugins)
endforeach()
