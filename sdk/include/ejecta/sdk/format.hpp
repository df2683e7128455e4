#pragma once
// Numbers in messages: six significant digits ("%.6g"), the one format every component's
// errors and logs use. (Round-tripping text, as in resolved.yaml, is the core's format_real.)
#include <cstdio>
#include <string>

namespace ejecta::sdk {

inline std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace ejecta::sdk
