# hydro.sph: the SPH solver. The library file reads libejecta-hydro-sph.so.
ejecta_add_plugin(ejecta_plugin_hydro_sph SOURCES plugin.cpp sph_hydro.cpp)
set_target_properties(ejecta_plugin_hydro_sph PROPERTIES OUTPUT_NAME hydro-sph)
target_link_libraries(ejecta_plugin_hydro_sph PRIVATE OpenMP::OpenMP_CXX ejecta_hot_flags)
if(TARGET ejecta_warnings)
  target_link_libraries(ejecta_plugin_hydro_sph PRIVATE ejecta_warnings)
endif()
