#include "gravity_density_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"

namespace ejecta::plugins::timestep {

const sdk::Declarations<GravityDensityOptions>& GravityDensityCriterion::declarations() {
  static const sdk::Declarations<GravityDensityOptions> d = [] {
    using O = GravityDensityOptions;
    sdk::Declarations<O> d;
    d.real("fraction", &O::fraction, sdk::dim::none, "dt = fraction * (G rho)^-1/2 (seed A1)").positive().max(10.0);
    d.choice("density_from", &O::source,
             {{"scene", DensitySource::scene}, {"maximum", DensitySource::maximum}, {"mean", DensitySource::mean}},
             "Which density is rho: the target's mean density at the start (scene; the impact's target, else the "
             "most massive body), or the largest "
             "(maximum) or mass-weighted mean (mean) particle density now (needs hydro's density field)");
    d.real("density", &O::density, sdk::dim::density, "A fixed rho; overrides density_from").positive();
    d.real("G", &O::G, sdk::dim::length.pow(3) / sdk::dim::mass / sdk::dim::time.pow(2), "Gravitational constant")
        .positive();
    return d;
  }();
  return d;
}

GravityDensityCriterion::GravityDensityCriterion(const sdk::Parameters& p)
    : options_(declarations().read(p)) {}

void GravityDensityFields::bind(const sdk::ParticleStore& store, DensitySource source) {
  density = store.get(sdk::field::density);
  if (source == DensitySource::mean) mass = store.get(sdk::field::mass);
}

double GravityDensityCriterion::vote(const sdk::ParticleStore& store, const sdk::TimestepContext& ctx) {
  double rho = 0;
  if (options_.density) {
    rho = *options_.density;
  } else if (options_.source == DensitySource::scene) {
    rho = ctx.scene.mean_density;
  } else {
    if (!store.has(sdk::field::density))
      throw sdk::RuntimeError("timestep.gravity-density: density_from = " +
                              std::string(options_.source == DensitySource::maximum ? "maximum" : "mean") +
                              " needs particle densities, and this scene has none (no hydro); use density_from: scene");
    const GravityDensityFields& f = fields_.get(store, options_.source);  // once per store layout
    const auto d = f.density;
    if (options_.source == DensitySource::maximum) {
      for (double v : d) rho = std::max(rho, v);
    } else {
      const auto m = f.mass;
      double mass = 0, sum = 0;
      for (std::size_t i = 0; i < d.size(); ++i) {
        sum += m[i] * d[i];
        mass += m[i];
      }
      rho = mass > 0 ? sum / mass : 0;
    }
  }
  if (!(rho > 0) || !std::isfinite(rho))
    throw sdk::RuntimeError("timestep.gravity-density: the density rho = " + std::to_string(rho) +
                            " kg/m^3 gives no step; set `density`");
  return options_.fraction / std::sqrt(options_.G * rho);
}

}  // namespace ejecta::plugins::timestep
