// Entry point of libejecta-hydro-sph: registers hydro.sph.
#include <memory>

#include "ejecta/sdk/plugin.hpp"
#include "sph_hydro.hpp"

namespace {

void register_all(ejecta::sdk::Registrar& registrar) {
  using ejecta::plugins::sph::SphHydro;
  registrar.add<ejecta::sdk::Hydro>(
      SphHydro::name, "1.0.0",
      "Smoothed particle hydrodynamics: continuity or summation density, symmetric momentum and energy equations, "
      "Monaghan viscosity with optional Balsara switch, XSPH, h tied to density within [h_min, h_max] (seed A4)",
      SphHydro::declarations().schema(), [](const ejecta::sdk::Parameters& p) { return std::make_unique<SphHydro>(p); });
}

}  // namespace

EJECTA_PLUGIN("hydro-sph", "1.0.0", register_all)
