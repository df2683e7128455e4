# Google Benchmark programs (not tests): build/release/bench/<name>. Results and the commands
# that produce them are in docs/benchmarks.md. Plugin components are compiled in directly.
find_package(benchmark REQUIRED)
file(GLOB _bench CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB _component_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/plugins/*/*.cpp")
list(FILTER _component_sources EXCLUDE REGEX "/plugin\\.cpp$")
add_library(ejecta_bench_components STATIC ${_component_sources})
target_link_libraries(ejecta_bench_components PUBLIC ejecta_tools ejecta_core ejecta_hot_flags)
foreach(_src IN LISTS _bench)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(${_name} "${_src}")
  target_link_libraries(${_name} PRIVATE ejecta_bench_components benchmark::benchmark)
  set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
endforeach()
