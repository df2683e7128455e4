#pragma once
// Console (stderr) and optional file logging through spdlog. UTF-8 narrow strings only.
#include <filesystem>
#include <string>

namespace ejecta::core {

// level: "debug", "info", "warn", "error". Safe to call again (replaces the sinks).
void configure_logging(const std::string& level);
// Adds <dir>/run.log as a second sink (append, flushed on every line).
void log_to_file(const std::filesystem::path& file);

}  // namespace ejecta::core
