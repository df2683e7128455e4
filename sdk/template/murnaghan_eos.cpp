#include "murnaghan_eos.hpp"

#include <algorithm>
#include <cmath>
#include <string>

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
  o.rho0 = 1000.0;
  o.n = 7.15;
  o.bulk_modulus = 7.15 * 304.7e6;
  return o;
}

MurnaghanOptions options_from(const ejecta::sdk::Parameters& p) {
  const std::string preset = p.string("preset");
  MurnaghanOptions o = preset == "water" ? water() : MurnaghanOptions{};
  std::string missing;
  // A constant given in the scenario overrides the preset's; without a preset all are needed.
  auto take = [&](const char* key, double& field) {
    if (p.has(key)) field = p.real(key);
    else if (preset == "none") missing += missing.empty() ? key : std::string(", ") + key;
  };
  take("rho0", o.rho0);
  take("bulk_modulus", o.bulk_modulus);
  take("n", o.n);
  o.min_pressure = p.real("min_pressure");
  if (!missing.empty())
    throw ejecta::sdk::InputError(std::string(kLabel) + ": no preset chosen and these parameters are missing: " +
                                  missing + " (give them, or choose `preset: water`)");
  return o;
}

}  // namespace

ejecta::sdk::ParameterSchema MurnaghanEos::schema() {
  namespace dim = ejecta::sdk::dim;
  ejecta::sdk::ParameterSchema s;
  s.choice("preset", {"none", "water"},
           "Material constants: water (Tait's water, Cole 1948: rho0 = 1000 kg/m^3, n = 7.15, "
           "K0 = 7.15 x 304.7 MPa); none: give rho0, bulk_modulus and n. Any constant given "
           "overrides the preset's")
      .def(std::string("none"));
  s.real("rho0", dim::density, "Reference (zero-pressure) density rho0; default: the preset's").positive();
  s.real("bulk_modulus", dim::pressure, "Bulk modulus K0 at zero pressure; default: the preset's").positive();
  s.real("n", dim::none, "Pressure derivative of the bulk modulus, n = dK/dP; default: the preset's").positive();
  s.real("min_pressure", dim::pressure,
         "Pressure floor: P = max(P, min_pressure). 0 (the default) carries no tension; a negative "
         "value allows tension down to it")
      .def(0.0)
      .max(0.0);
  return s;
}

MurnaghanEos::MurnaghanEos(const ejecta::sdk::Parameters& parameters) : MurnaghanEos(options_from(parameters)) {}

MurnaghanEos::MurnaghanEos(const MurnaghanOptions& options) : options_(options) {
  // The scenario loader checks the declared ranges already; a component built directly (a unit
  // test, another program) gets the same checks here.
  auto require = [](bool ok, const std::string& what, double value) {
    if (!ok) throw ejecta::sdk::InputError(std::string(kLabel) + ": " + what + ", got " + format_real(value));
  };
  require(std::isfinite(options_.rho0) && options_.rho0 > 0, "rho0 must be a finite density > 0 kg/m^3", options_.rho0);
  require(std::isfinite(options_.bulk_modulus) && options_.bulk_modulus > 0,
          "bulk_modulus must be a finite pressure > 0 Pa", options_.bulk_modulus);
  require(std::isfinite(options_.n) && options_.n > 0, "n must be a finite number > 0", options_.n);
  require(std::isfinite(options_.min_pressure) && options_.min_pressure <= 0,
          "min_pressure must be a finite pressure <= 0 Pa", options_.min_pressure);
}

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
