#include "ejecta/core/logging.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "ejecta/sdk/log.hpp"

namespace ejecta::core {

namespace {
std::shared_ptr<spdlog::logger> logger() {
  static std::shared_ptr<spdlog::logger> l = [] {
    auto lg = std::make_shared<spdlog::logger>("ejecta", std::make_shared<spdlog::sinks::stderr_sink_mt>());
    lg->set_pattern("[%l] %v");
    lg->set_level(spdlog::level::info);
    lg->flush_on(spdlog::level::debug);
    return lg;
  }();
  return l;
}
}  // namespace

void configure_logging(const std::string& level) {
  logger()->set_level(spdlog::level::from_str(level));
}

void log_to_file(const std::filesystem::path& file) {
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string(), /*truncate=*/false);
  sink->set_pattern("%Y-%m-%dT%H:%M:%S.%e [%l] %v");
  logger()->sinks().push_back(sink);
}

}  // namespace ejecta::core

namespace ejecta::sdk::log {
void debug(std::string_view m) { core::logger()->debug("{}", m); }
void info(std::string_view m) { core::logger()->info("{}", m); }
void warn(std::string_view m) { core::logger()->warn("{}", m); }
void error(std::string_view m) { core::logger()->error("{}", m); }
}  // namespace ejecta::sdk::log
