#include "murnaghan_eos.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <ejecta/sdk/error.hpp>
#include <ejecta/sdk/format.hpp>
#include <ejecta/sdk/units.hpp>

namespace murnaghan {
namespace {

constexpr const char* kLabel = "eos.murnaghan";

// Numbers in messages as every component writes them (six significant digits).
std::string format_real(double v) { return ejecta::sdk::format_number(v); }

// Tait's water (Cole 1948, "Underwater Explosions", ch. 2): P = B [(rho/rho0)^n - 1] with
// B = 304.7 MPa and n = 7.15, which is the Murnaghan form with K0 = n B.
MurnaghanOptions water() {
  MurnaghanOptions o;
  o.preset = "water";
  o.rho0 = 1000.0;
  o.n = 7.15;
  o.bulk_modulus = 7.15 * 304.7e6;
  return o;
}

// Every preset, once: its name is a word of `preset`.
const std::vector<MurnaghanOptions>& presets() {
  static const std::vector<MurnaghanOptions> table{water()};
  return table;
}

}  // namespace

// Each key bound to its member: the type comes from the member, the default from the struct.
const ejecta::sdk::Declarations<MurnaghanOptions>& MurnaghanEos::declarations() {
  static const ejecta::sdk::Declarations<MurnaghanOptions> d = [] {
    namespace dim = ejecta::sdk::dim;
    using O = MurnaghanOptions;
    std::vector<std::string> words{"none"};
    for (const auto& p : presets()) words.push_back(p.preset);
    ejecta::sdk::Declarations<O> d;
    d.choice("preset", &O::preset, words,
             "Material constants: water (Tait's water, Cole 1948: rho0 = 1000 kg/m^3, n = 7.15, "
             "K0 = 7.15 x 304.7 MPa); none: give rho0, bulk_modulus and n. Any constant given "
             "overrides the preset's");
    // No default: unset means "the preset's" (the struct's values are only a starting point).
    d.real("rho0", &O::rho0, dim::density, "Reference (zero-pressure) density rho0; default: the preset's")
        .no_default()
        .positive()
        .finite();
    d.real("bulk_modulus", &O::bulk_modulus, dim::pressure, "Bulk modulus K0 at zero pressure; default: the preset's")
        .no_default()
        .positive()
        .finite();
    d.real("n", &O::n, dim::none, "Pressure derivative of the bulk modulus, n = dK/dP; default: the preset's")
        .no_default()
        .positive()
        .finite();
    d.real("min_pressure", &O::min_pressure, dim::pressure,
           "Pressure floor: P = max(P, min_pressure). 0 (the default) carries no tension; a negative "
           "value allows tension down to it")
        .max(0.0)
        .finite();
    // Without a preset every constant is needed: the loader says which is missing, at the material.
    for (const char* key : {"rho0", "bulk_modulus", "n"}) d.required_with(key, "preset", {"none"});
    return d;
  }();
  return d;
}

namespace {

// The preset's constants, then every key the scenario gives (read() leaves the others as the
// preset has them). The loader has checked every range and rule, so nothing is checked again.
MurnaghanOptions options_from(const ejecta::sdk::Parameters& p) {
  const auto& d = MurnaghanEos::declarations();
  MurnaghanOptions base = d.read(p);  // for its `preset`
  for (const auto& preset : presets())
    if (preset.preset == base.preset) base = preset;
  return d.read(p, base);
}

}  // namespace

MurnaghanEos::MurnaghanEos(const ejecta::sdk::Parameters& parameters) : MurnaghanEos(options_from(parameters)) {}

MurnaghanEos::MurnaghanEos(const MurnaghanOptions& options) : options_(options) {}

std::string MurnaghanEos::approximations() const {
  return options_.min_pressure == 0.0 ? "cold (P independent of u); no tension (P >= 0)"
                                      : "cold (P independent of u); tension down to " +
                                            format_real(options_.min_pressure) + " Pa";
}

std::string MurnaghanEos::regime(double density, double /*internal_energy*/) const {
  if (density >= options_.rho0) return "compressed";
  const double p = options_.bulk_modulus / options_.n * (std::pow(std::max(density, 0.0) / options_.rho0, options_.n) - 1.0);
  return p < options_.min_pressure ? "floor" : "tension";
}

void MurnaghanEos::evaluate(std::span<const double> density, std::span<const double> internal_energy,
                            std::span<double> pressure, std::span<double> sound_speed) const {
  ejecta::sdk::check_batch_sizes(kLabel, density, internal_energy, pressure, sound_speed);
  const std::size_t n = density.size();
  const double* __restrict rho = density.data();
  const double* __restrict u = internal_energy.data();
  double* __restrict p = pressure.data();
  double* __restrict c = sound_speed.data();
  const double inv_rho0 = 1.0 / options_.rho0;
  const double k_over_n = options_.bulk_modulus / options_.n;
  const double k_over_rho0 = options_.bulk_modulus * inv_rho0;
  const double exponent = options_.n, floor = options_.min_pressure;
  bool all_finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    all_finite &= std::isfinite(rho[i]);  // not &&: no branch, so the loop vectorises
    all_finite &= std::isfinite(u[i]);
    const double eta = std::max(rho[i], 0.0) * inv_rho0;
    const double eta_n1 = std::pow(eta, exponent - 1.0);       // (rho/rho0)^(n-1)
    p[i] = std::max(k_over_n * (eta_n1 * eta - 1.0), floor);  // P = K0/n (eta^n - 1), floored
    c[i] = std::sqrt(k_over_rho0 * eta_n1);                    // c_s^2 = dP/drho
  }
  if (all_finite) return;
  // Only on failure: find the first bad state and name it.
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(rho[i]) || !std::isfinite(u[i]))
      throw ejecta::sdk::RuntimeError(std::string(kLabel) + ": non-finite input at index " + std::to_string(i) +
                                      ": density = " + format_real(rho[i]) + " kg/m^3, internal energy = " +
                                      format_real(u[i]) + " J/kg");
}

}  // namespace murnaghan
