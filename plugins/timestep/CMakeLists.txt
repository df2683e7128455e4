# Timestep criteria: acceleration (seed A2), gravity-density (seed A1) and courant (SPH; needs hydro).
# The library file reads libejecta-timestep.so.
ejecta_add_plugin(ejecta_plugin_timestep SOURCES plugin.cpp acceleration_criterion.cpp gravity_density_criterion.cpp
  courant_criterion.cpp)
set_target_properties(ejecta_plugin_timestep PROPERTIES OUTPUT_NAME timestep)
target_link_libraries(ejecta_plugin_timestep PRIVATE OpenMP::OpenMP_CXX)
if(TARGET ejecta_warnings)
  target_link_libraries(ejecta_plugin_timestep PRIVATE ejecta_warnings)
endif()
