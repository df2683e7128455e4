// Limits checked before any work (limits.hpp).
#include "ejecta/core/limits.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "ejecta/sdk/error.hpp"

namespace ejecta::core {

std::optional<std::uint64_t> available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    std::uint64_t kib = 0;
    if (s >> key >> kib && key == "MemAvailable:") return kib * 1024;
  }
  return std::nullopt;
}

void check_memory(std::uint64_t bytes, const std::string& what, const std::string& how, const std::string& hint) {
  const auto available = available_memory();
  if (!available || bytes <= *available) return;
  auto gib = [](double b) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g GiB", b / (1024.0 * 1024.0 * 1024.0));
    return std::string(text);
  };
  throw sdk::InputError(what + " needs at least " + gib(static_cast<double>(bytes)) + " (" + how + "), more than the " +
                        gib(static_cast<double>(*available)) + " this machine has available now; " + hint);
}

}  // namespace ejecta::core
