# hydro.asph: adaptive SPH with tensor smoothing (Owen et al. 1998; Owen 2010). The library file
# reads libejecta-hydro-asph.so. It shares nothing with hydro.sph but the sdk (DESIGN.md).
ejecta_add_plugin(ejecta_plugin_hydro_asph SOURCES plugin.cpp asph_hydro.cpp)
set_target_properties(ejecta_plugin_hydro_asph PROPERTIES OUTPUT_NAME hydro-asph)
target_link_libraries(ejecta_plugin_hydro_asph PRIVATE OpenMP::OpenMP_CXX ejecta_hot_flags)
if(TARGET ejecta_warnings)
  target_link_libraries(ejecta_plugin_hydro_asph PRIVATE ejecta_warnings)
endif()
