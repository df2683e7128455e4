// The plugin's entry point: registers eos.murnaghan. EJECTA_PLUGIN exports the one versioned
// symbol the loader looks for and stamps the library with the SDK's ABI version and build
// fingerprint; the loader checks both before it calls register_all.
#include <memory>

#include <ejecta/sdk/plugin.hpp>

#include "murnaghan_eos.hpp"

namespace {

void register_all(ejecta::sdk::Registrar& registrar) {
  using murnaghan::MurnaghanEos;
  registrar.add<ejecta::sdk::Eos>(
      MurnaghanEos::name, "1.0.0",
      "Murnaghan EOS, P = K0/n ((rho/rho0)^n - 1): cold liquids and solids (the SDK's template plugin)",
      MurnaghanEos::schema(),
      [](const ejecta::sdk::Parameters& p) { return std::make_unique<MurnaghanEos>(p); });
}

}  // namespace

// Plugin name (the library's, shown by `ejecta plugins`), plugin version, registration function.
EJECTA_PLUGIN("eos-murnaghan", "1.0.0", register_all)
