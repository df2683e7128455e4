# Node placers: grid, hcp, shells and random (the seed's four methods). The library file reads
# libejecta-placers.so.
ejecta_add_plugin(ejecta_plugin_placers SOURCES plugin.cpp placer_common.cpp grid_placer.cpp hcp_placer.cpp
                  shells_placer.cpp random_placer.cpp)
set_target_properties(ejecta_plugin_placers PROPERTIES OUTPUT_NAME placers)
if(TARGET ejecta_warnings)
  target_link_libraries(ejecta_plugin_placers PRIVATE ejecta_warnings)
endif()
