// Entry point of libejecta-eos-ideal-gas: registers eos.ideal-gas.
#include <memory>

#include "ejecta/sdk/plugin.hpp"
#include "ideal_gas_eos.hpp"

namespace {

void register_all(ejecta::sdk::Registrar& registrar) {
  using ejecta::plugins::eos_ideal_gas::IdealGasEos;
  registrar.add<ejecta::sdk::Eos>(
      IdealGasEos::name, "1.0.0",
      "Ideal gas, P = (gamma - 1) rho u, c_s = sqrt(gamma (gamma - 1) u): for verification problems",
      IdealGasEos::declarations().schema(),
      [](const ejecta::sdk::Parameters& p) { return std::make_unique<IdealGasEos>(p); });
}

}  // namespace

EJECTA_PLUGIN("eos-ideal-gas", "1.0.0", register_all)
