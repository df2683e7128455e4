#include "ideal_gas_eos.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::plugins::eos_ideal_gas {
namespace {

constexpr const char* kLabel = "eos.ideal-gas";


}  // namespace

const sdk::Declarations<IdealGasOptions>& IdealGasEos::declarations() {
  static const sdk::Declarations<IdealGasOptions> d = [] {
    sdk::Declarations<IdealGasOptions> d;
    d.real("gamma", &IdealGasOptions::gamma, sdk::dim::none, "Adiabatic index: P = (gamma - 1) rho u")
        .min(1.0, true)
        .finite();
    d.real("reference_density", &IdealGasOptions::reference_density, sdk::dim::density,
           "An ideal gas has no zero-pressure density: this is only the initial density of bodies "
           "that do not give one (and rho_0 for the EOS conformance checks)")
        .positive()
        .finite();
    return d;
  }();
  return d;
}

IdealGasEos::IdealGasEos(const sdk::Parameters& parameters) : IdealGasEos(declarations().read(parameters)) {}

IdealGasEos::IdealGasEos(const IdealGasOptions& options) : options_(options) {}

std::string IdealGasEos::approximations() const { return {}; }

void IdealGasEos::evaluate(std::span<const double> density, std::span<const double> internal_energy,
                           std::span<double> pressure, std::span<double> sound_speed) const {
  const std::size_t n = density.size();
  sdk::check_batch_sizes(kLabel, density, internal_energy, pressure, sound_speed);
  const double* __restrict rho = density.data();
  const double* __restrict u = internal_energy.data();
  double* __restrict p = pressure.data();
  double* __restrict c = sound_speed.data();
  const double gm1 = options_.gamma - 1.0;
  const double ggm1 = options_.gamma * gm1;
  bool all_finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    all_finite &= std::isfinite(rho[i]);  // not &&: no branch, so the loop vectorises
    all_finite &= std::isfinite(u[i]);
    // Clamp rho < 0 and u < 0 to 0 (see the header); written with max so the loop vectorises.
    const double r = std::max(rho[i], 0.0);
    const double e = std::max(u[i], 0.0);
    p[i] = gm1 * r * e;
    c[i] = std::sqrt(ggm1 * e);
  }
  if (all_finite) return;
  // Only on failure: find the first bad state and name it.
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(rho[i]) || !std::isfinite(u[i]))
      throw sdk::RuntimeError(std::string(kLabel) + ": non-finite input at index " + std::to_string(i) +
                              ": density = " + sdk::format_number(rho[i], 17) + " kg/m^3, internal energy = " +
                              sdk::format_number(u[i], 17) + " J/kg");
}

}  // namespace ejecta::plugins::eos_ideal_gas
