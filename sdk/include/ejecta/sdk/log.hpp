#pragma once
// Logging for plugins: UTF-8 narrow strings only (a wide-string log stream dies silently at the
// first character it cannot convert).
#include <string_view>

#include "ejecta/sdk/export.hpp"

namespace ejecta::sdk::log {
EJECTA_API void debug(std::string_view message);
EJECTA_API void info(std::string_view message);
EJECTA_API void warn(std::string_view message);
EJECTA_API void error(std::string_view message);
}  // namespace ejecta::sdk::log
