# One folder per shared library; each folder's CMakeLists.txt calls ejecta_add_plugin(), which
# adds the library to ejecta_plugins (the tests depend on it: they run the real plugins).
add_custom_target(ejecta_plugins)
file(GLOB _plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT _plugin_dirs)
foreach(_dir IN LISTS _plugin_dirs)
  if(IS_DIRECTORY "${_dir}" AND EXISTS "${_dir}/CMakeLists.txt")
    add_subdirectory("${_dir}")
  endif()
endforeach()
