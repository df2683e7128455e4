#pragma once
// eos.ideal-gas: the polytropic ideal gas of the verification problems (Sod, Sedov),
//   P = (gamma - 1) rho u,   c_s^2 = gamma P / rho = gamma (gamma - 1) u.
//
// Behaviour at the edges (every finite input gives finite output):
//   - u < 0 is clamped to 0 (P = 0, c_s = 0): a cold gas, not tension. Negative u only arises
//     from an integrator overshooting; an ideal gas has no state with negative pressure.
//   - rho < 0 is clamped to 0 the same way; rho = 0 gives P = 0 and c_s = sqrt(gamma (gamma-1) u)
//     (c_s of an ideal gas does not depend on rho).
//   - a NaN or infinite rho or u is an error (sdk::RuntimeError naming the index and the value).
// An ideal gas has no zero-pressure reference density; `reference_density` only gives bodies
// that do not state a density their initial density (and the conformance tester its rho_0).
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/eos.hpp"
#include "ejecta/sdk/parameters.hpp"

namespace ejecta::plugins::eos_ideal_gas {

struct IdealGasOptions {
  double gamma = 5.0 / 3.0;        // adiabatic index, > 1
  double reference_density = 1.0;  // [kg m^-3], > 0
};

class IdealGasEos final : public sdk::Eos {
 public:
  static constexpr const char* name = "ideal-gas";
  static const sdk::Declarations<IdealGasOptions>& declarations();

  explicit IdealGasEos(const sdk::Parameters& parameters);
  explicit IdealGasEos(const IdealGasOptions& options);

  void evaluate(std::span<const double> density, std::span<const double> internal_energy,
                std::span<double> pressure, std::span<double> sound_speed) const override;
  double reference_density() const override { return options_.reference_density; }
  std::string approximations() const override;

  const IdealGasOptions& options() const { return options_; }

 private:
  IdealGasOptions options_;
};

}  // namespace ejecta::plugins::eos_ideal_gas
