#pragma once
// eos.murnaghan: the Murnaghan equation of state, a cold (barotropic) EOS for liquids and solids
// under moderate compression:
//
//   P(rho) = (K0 / n) [ (rho / rho0)^n - 1 ],      c_s^2 = dP/drho = (K0 / rho0) (rho / rho0)^(n - 1)
//
// with K0 the bulk modulus at zero pressure and n = dK/dP its pressure derivative (Murnaghan
// 1944). With n = 7.15 and K0 / n = 304.7 MPa it is Tait's equation for water (Cole 1948), the
// `water` preset.
//
// What it does not model, on purpose (this is the SDK's template: short, but complete):
//   - The internal energy does not enter: shock heating is tracked by the hydro solver in u but
//     never pushes back. Use Tillotson (eos.tillotson) where vaporisation matters.
//   - Tension: below rho0 the formula gives P < 0 (down to -K0/n at rho -> 0). P is clamped at
//     `min_pressure` (default 0: a fluid that cannot carry tension, so no SPH tensile
//     instability); a negative min_pressure allows tension down to that value.
//   - c_s is the formula's everywhere, also where P is clamped: the Courant step stays set by
//     the material's sound speed. rho <= 0 is evaluated as rho = 0 (P = max(-K0/n, min_pressure),
//     c_s = 0 for n > 1). A NaN or infinite input is an error naming the index and the values.
#include <string>

#include <ejecta/sdk/declarations.hpp>
#include <ejecta/sdk/eos.hpp>
#include <ejecta/sdk/parameters.hpp>

namespace murnaghan {

// The parameters, one member each; the defaults here are the schema's (murnaghan_eos.cpp binds
// each key to its member).
struct MurnaghanOptions {
  std::string preset = "none";   // a named set of rho0, bulk_modulus and n
  double rho0 = 1000.0;          // reference (zero-pressure) density [kg m^-3], > 0
  double bulk_modulus = 2.0e9;   // K0 [Pa], > 0
  double n = 7.0;                // dK/dP, > 0
  double min_pressure = 0.0;     // [Pa], <= 0
};

class MurnaghanEos final : public ejecta::sdk::Eos {
 public:
  static constexpr const char* name = "murnaghan";
  static const ejecta::sdk::Declarations<MurnaghanOptions>& declarations();
  static ejecta::sdk::ParameterSchema schema() { return declarations().schema(); }

  explicit MurnaghanEos(const ejecta::sdk::Parameters& parameters);
  explicit MurnaghanEos(const MurnaghanOptions& options);

  void evaluate(std::span<const double> density, std::span<const double> internal_energy,
                std::span<double> pressure, std::span<double> sound_speed) const override;
  double reference_density() const override { return options_.rho0; }
  std::string regime(double density, double internal_energy) const override;
  std::string approximations() const override;

  const MurnaghanOptions& options() const { return options_; }

 private:
  MurnaghanOptions options_;
};

}  // namespace murnaghan
