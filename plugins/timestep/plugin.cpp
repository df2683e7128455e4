// Entry point of libejecta-timestep: registers timestep.acceleration (seed A2),
// timestep.gravity-density (seed A1) and timestep.courant (SPH, Monaghan 1997; needs hydro).
#include <memory>

#include "acceleration_criterion.hpp"
#include "courant_criterion.hpp"
#include "gravity_density_criterion.hpp"
#include "ejecta/sdk/plugin.hpp"

namespace {

void register_all(ejecta::sdk::Registrar& registrar) {
  using ejecta::plugins::timestep::AccelerationCriterion;
  registrar.add<ejecta::sdk::TimestepCriterion>(
      AccelerationCriterion::name, "1.0.0",
      "Acceleration step f * sqrt(L / a_max) (seed A2)", AccelerationCriterion::declarations().schema(),
      [](const ejecta::sdk::Parameters& p) { return std::make_unique<AccelerationCriterion>(p); });
  using ejecta::plugins::timestep::GravityDensityCriterion;
  registrar.add<ejecta::sdk::TimestepCriterion>(
      GravityDensityCriterion::name, "1.0.0", "Gravity step f * (G rho)^-1/2 (seed A1)",
      GravityDensityCriterion::declarations().schema(),
      [](const ejecta::sdk::Parameters& p) { return std::make_unique<GravityDensityCriterion>(p); });
  using ejecta::plugins::timestep::CourantCriterion;
  registrar.add<ejecta::sdk::TimestepCriterion>(
      CourantCriterion::name, "1.0.0",
      "Courant step C * min h / v_sig (SPH signal speed, Monaghan 1997; needs physics.hydro)",
      CourantCriterion::declarations().schema(),
      [](const ejecta::sdk::Parameters& p) { return std::make_unique<CourantCriterion>(p); });
}

}  // namespace

EJECTA_PLUGIN("timestep", "1.0.0", register_all)
