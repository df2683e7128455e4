#pragma once
// Numbers in the tables that commands print and write (markdown, CSV): printf-formatted with
// `format` ("%.4g", "%+.3e"), and an empty cell for NaN, a value that was not measured.
#include <cmath>
#include <cstdio>
#include <string>

namespace ejecta::cli {

inline std::string fmt(const char* format, double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace ejecta::cli
