// Entry point of libejecta-hydro-asph: registers hydro.asph.
#include <memory>

#include "asph_hydro.hpp"
#include "ejecta/sdk/plugin.hpp"

namespace {

void register_all(ejecta::sdk::Registrar& registrar) {
  using ejecta::plugins::asph::AsphHydro;
  registrar.add<ejecta::sdk::Hydro>(
      AsphHydro::name, "0.1.0",
      "Adaptive SPH (Owen et al. 1998; Owen 2010, SPHERAL's classic ASPH): a tensor smoothing scale H per particle, "
      "kernel det(H) W(|H r|), H following the velocity gradient and replaced each step by the ideal H of the "
      "neighbours' second moment; sph's equations, viscosity and density options otherwise",
      AsphHydro::declarations().schema(), [](const ejecta::sdk::Parameters& p) { return std::make_unique<AsphHydro>(p); });
}

}  // namespace

EJECTA_PLUGIN("hydro-asph", "0.1.0", register_all)
