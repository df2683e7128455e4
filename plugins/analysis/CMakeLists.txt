# Analysis passes: bound-mass (the seed's measurement), clumps (friends-of-friends),
# conservation and radial-profile. The library file reads libejecta-analysis.so.
ejecta_add_plugin(ejecta_plugin_analysis SOURCES plugin.cpp tree_potential.cpp bound_set.cpp bound_mass.cpp
                  clumps.cpp conservation.cpp radial_profile.cpp)
set_target_properties(ejecta_plugin_analysis PROPERTIES OUTPUT_NAME analysis)
target_link_libraries(ejecta_plugin_analysis PRIVATE OpenMP::OpenMP_CXX)
if(TARGET ejecta_warnings)
  target_link_libraries(ejecta_plugin_analysis PRIVATE ejecta_warnings)
endif()
