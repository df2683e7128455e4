#pragma once
#include <cmath>
#include <span>
#include <string>

#include "ejecta/sdk/component.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::sdk {

// An equation of state (kind "eos", YAML materials.NAME.eos). Batch interface: one virtual
// call per array, never per particle.
class EJECTA_API Eos : public Component {
 public:
  static constexpr const char* kind = "eos";
  ~Eos() override;
  // P(rho, u) and c_s(rho, u) for whole arrays (all spans of equal length). A NaN or infinite
  // input is an error (sdk::RuntimeError naming the index and the values); every finite input
  // gives finite output.
  virtual void evaluate(std::span<const double> density, std::span<const double> internal_energy,
                        std::span<double> pressure, std::span<double> sound_speed) const = 0;
  // The material's reference (zero-pressure, cold) density rho_0 [kg m^-3].
  virtual double reference_density() const = 0;
  // Which branch of the EOS a state falls in ("compressed", "expanded", "hybrid", ...), for
  // `ejecta eos` and conformance checks; "" for an EOS with a single branch.
  virtual std::string regime(double /*density*/, double /*internal_energy*/) const { return {}; }

  // Convenience for one state (not for hot loops).
  void evaluate_one(double density, double internal_energy, double& pressure, double& sound_speed) const {
    evaluate(std::span<const double>(&density, 1), std::span<const double>(&internal_energy, 1),
             std::span<double>(&pressure, 1), std::span<double>(&sound_speed, 1));
  }
};

// For Eos::evaluate implementations: refuses spans of unequal length, naming the EOS.
inline void check_batch_sizes(const char* eos, std::span<const double> density, std::span<const double> internal_energy,
                              std::span<double> pressure, std::span<double> sound_speed) {
  const std::size_t n = density.size();
  if (internal_energy.size() != n || pressure.size() != n || sound_speed.size() != n)
    throw RuntimeError(std::string(eos) + ": evaluate() needs spans of equal length (density " + std::to_string(n) +
                       ", internal_energy " + std::to_string(internal_energy.size()) + ", pressure " +
                       std::to_string(pressure.size()) + ", sound_speed " + std::to_string(sound_speed.size()) + ")");
}

// rho such that P(rho, u) = target, by bisection on [rho_lo, rho_hi] (P must change sign on the
// bracket; the bracket is widened geometrically up to 60 times if it does not). Robust rather
// than fast: it serves initial conditions (hydrostatic targets), not time steps.
inline double density_for_pressure(const Eos& eos, double target, double internal_energy, double rho_lo,
                                   double rho_hi, double rel_tol = 1e-12) {
  auto f = [&](double rho) {
    double p = 0, c = 0;
    eos.evaluate_one(rho, internal_energy, p, c);
    return p - target;
  };
  double flo = f(rho_lo), fhi = f(rho_hi);
  for (int i = 0; i < 60 && flo * fhi > 0; ++i) {
    if (std::abs(flo) < std::abs(fhi)) rho_lo *= 0.5, flo = f(rho_lo);
    else rho_hi *= 2.0, fhi = f(rho_hi);
  }
  if (flo * fhi > 0)
    throw RuntimeError("density_for_pressure: no density between " + std::to_string(rho_lo) + " and " +
                       std::to_string(rho_hi) + " kg/m^3 gives P = " + std::to_string(target) + " Pa");
  if (flo == 0) return rho_lo;
  if (fhi == 0) return rho_hi;
  for (int i = 0; i < 200 && (rho_hi - rho_lo) > rel_tol * rho_hi; ++i) {
    const double mid = 0.5 * (rho_lo + rho_hi), fm = f(mid);
    if (fm == 0) return mid;
    if ((fm < 0) == (flo < 0)) rho_lo = mid, flo = fm;
    else rho_hi = mid, fhi = fm;
  }
  return 0.5 * (rho_lo + rho_hi);
}

}  // namespace ejecta::sdk
