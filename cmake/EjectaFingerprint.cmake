# The SDK hash is part of every plugin's build fingerprint: a plugin compiled against other SDK
# headers than the running core is refused at load time (see core/runtime/src/plugin_loader.cpp).
file(GLOB_RECURSE _ejecta_sdk_headers CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/sdk/include/ejecta/sdk/*.hpp")
list(SORT _ejecta_sdk_headers)
set(_ejecta_sdk_text "")
foreach(_h IN LISTS _ejecta_sdk_headers)
  file(READ "${_h}" _t)
  string(APPEND _ejecta_sdk_text "${_t}")
endforeach()
string(SHA256 _ejecta_sdk_sha "${_ejecta_sdk_text}")
string(SUBSTRING "${_ejecta_sdk_sha}" 0 16 EJECTA_SDK_HASH)
set(EJECTA_GENERATED_INCLUDE "${CMAKE_BINARY_DIR}/generated/include")
configure_file("${CMAKE_SOURCE_DIR}/sdk/include/ejecta/sdk/sdk_build.hpp.in"
               "${EJECTA_GENERATED_INCLUDE}/ejecta/sdk/sdk_build.hpp" @ONLY)

# The plugin ABI version, read from abi.hpp, for the CMake package (EJECTA_ABI_VERSION).
file(STRINGS "${CMAKE_SOURCE_DIR}/sdk/include/ejecta/sdk/abi.hpp" _ejecta_abi_lines
     REGEX "^#define EJECTA_ABI_(MAJOR|MINOR) [0-9]+$")
foreach(_l IN LISTS _ejecta_abi_lines)
  string(REGEX REPLACE "^#define (EJECTA_ABI_(MAJOR|MINOR)) ([0-9]+)$" "\\1;\\3" _kv "${_l}")
  list(GET _kv 0 _k)
  list(GET _kv 1 _v)
  set(${_k} "${_v}")
endforeach()
if(NOT DEFINED EJECTA_ABI_MAJOR OR NOT DEFINED EJECTA_ABI_MINOR)
  message(FATAL_ERROR "cannot read EJECTA_ABI_MAJOR/MINOR from sdk/include/ejecta/sdk/abi.hpp")
endif()
