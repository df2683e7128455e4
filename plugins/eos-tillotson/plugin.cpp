// Entry point of libejecta-eos-tillotson: registers eos.tillotson.
#include <memory>

#include "ejecta/sdk/plugin.hpp"
#include "tillotson_eos.hpp"

namespace {

void register_all(ejecta::sdk::Registrar& registrar) {
  using ejecta::plugins::eos_tillotson::TillotsonEos;
  registrar.add<ejecta::sdk::Eos>(
      TillotsonEos::name, "1.0.0",
      "Tillotson EOS (Melosh 1989 form): compressed, expanded and hybrid regimes; presets ice "
      "and basalt from Benz & Asphaug 1999 Table II",
      TillotsonEos::declarations().schema(),
      [](const ejecta::sdk::Parameters& p) { return std::make_unique<TillotsonEos>(p); });
}

}  // namespace

EJECTA_PLUGIN("eos-tillotson", "1.0.0", register_all)
