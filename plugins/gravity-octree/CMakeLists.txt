# gravity.octree: Barnes-Hut on the core's octree (sdk/octree.hpp) with monopole + quadrupole
# moments, grouped walks, the same kernel softening as gravity.direct. The library file reads
# libejecta-gravity-octree.so.
ejecta_add_plugin(ejecta_plugin_gravity_octree SOURCES plugin.cpp octree_gravity.cpp)
set_target_properties(ejecta_plugin_gravity_octree PROPERTIES OUTPUT_NAME gravity-octree)
target_link_libraries(ejecta_plugin_gravity_octree PRIVATE OpenMP::OpenMP_CXX)
if(TARGET ejecta_warnings)
  target_link_libraries(ejecta_plugin_gravity_octree PRIVATE ejecta_warnings)
endif()
