// libFuzzer target: the scenario loader on arbitrary text. Every input must end in a scenario or
// in an sdk::InputError (the located error list a user sees); anything else (a crash, a sanitizer
// report, another exception, a hang past -timeout) is a bug. The plugins are the build's own, so
// component schemas are fuzzed too. Seeds: scenarios/, tests/errors/ and tests/fuzz/corpus/scenario/
// (see tests/fuzz/README.md for how to run it).
#include <cstddef>
#include <cstdint>
#include <string>

#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/log.hpp"

namespace {

ejecta::core::PluginLoader& loader() {
  // One registry for the whole session: libraries are loaded once, on first use.
  static ejecta::core::Registry registry;
  static ejecta::core::PluginLoader loader(registry);
  return loader;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ejecta::core::ScenarioOptions options;
  try {
    (void)ejecta::core::load_scenario_text(text, "fuzz.yaml", options, loader());
  } catch (const ejecta::sdk::InputError&) {
    // The expected outcome for almost every input: reported, nothing run.
  }
  return 0;
}
