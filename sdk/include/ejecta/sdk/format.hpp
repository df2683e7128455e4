#pragma once
// Numbers in text: the one formatter of the code base. By default six significant digits
// ("%.6g"), the format every component's errors and logs use; `digits` asks for another
// precision (17 shows every digit of a double: an EOS naming the exact state it refuses), and
// round_trip for the shortest text that reads back as the same double ("0.1", "1e+30":
// numbers written to be read again, CSV and XDMF). NaN reads "nan" whatever its sign bit (glibc
// prints "-nan", a sign that means nothing). YAML spells infinities and NaN its own way: the
// core's format_real writes resolved.yaml.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace ejecta::sdk {

inline constexpr int round_trip = -1;

inline std::string format_number(double v, int digits = 6) {
  if (std::isnan(v)) return "nan";
  char buf[40];
  if (digits == round_trip) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v);  // at most 24 characters
    return std::string(buf, r.ptr);
  }
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace ejecta::sdk
