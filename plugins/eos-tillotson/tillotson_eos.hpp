#pragma once
// eos.tillotson: the Tillotson (1962) equation of state in the form of Melosh (1989, "Impact
// Cratering", appendix II), the EOS of the seed's impacts (seed Appendix A, point 1: "We
// implemented the Tillotson EOS [Tillotson, 1962; Melosh, 1989]. For water ice and for basalt we
// use the parameters suggested by Benz and Asphaug [1999, their Table II]").
//
// With eta = rho/rho0, mu = eta - 1, z = rho0/rho - 1 and omega = u/(u0 eta^2) + 1:
//   compressed form  P_c = [a + b/omega] rho u + A mu + B mu^2
//   expanded form    P_e = a rho u + [b rho u/omega + A mu exp(-beta z)] exp(-alpha z^2)
// (Melosh's convention, also Benz & Asphaug 1999: alpha on the quadratic term, beta on the
// linear one. The Reinhardt & Stadel library swaps the two names.)
//
// Regimes, exactly as regime() names them (rho and u after the guards below):
//   "compressed"     rho >= rho0                      P = P_c
//   "cold-expanded"  rho <  rho0 and u <= u_iv        P = P_c (with the cold_expanded option)
//   "hybrid"         rho <  rho0 and u_iv < u < u_cv  P = [(u - u_iv) P_e + (u_cv - u) P_c]
//                                                         / (u_cv - u_iv)
//   "expanded"       rho <  rho0 and u >= u_cv        P = P_e
// The expanded form is never chosen by density alone (peer codes that did so dropped the
// hybrid regime and put a pressure jump at u_iv). P is continuous across rho = rho0 (both forms
// equal a rho u + b rho u/omega there) and across u_iv and u_cv (by the interpolation).
//
// Sound speed: c_s^2 = dP/drho|_u + (P/rho^2) dP/du|_rho, analytic for each form (c_s^2, not
// sqrt of dP/drho), from the pressure before the pressure floor; in the hybrid regime c_s^2
// is interpolated in u like P (the usual convention, continuous at u_iv and u_cv; it is not the
// derivative of the interpolated P, whose extra term (P_e - P_c)/(u_cv - u_iv) can make c_s^2
// negative). Then c_s = sqrt(max(c_s^2, (sound_speed_floor c0)^2)), c0 = sqrt(A/rho0): c_s is
// real and positive everywhere (the plain formula goes negative in cold expanded states).
//
// Options (each off or documented by default):
//   cold_expanded: what P_c means below rho0 (cold-expanded states and the P_c half of the
//     hybrid interpolation):
//       none            plain Tillotson (Spheral, and the seed's study): tension down to the
//                       pressure floor;
//       zero-below-eta  P_c = 0 for eta < cold_eta_cut (miluphcuda's 0.9);
//       ramp            P_c times a factor falling linearly from 1 at ramp_eta_high to 0 at
//                       ramp_eta_low (SWIFT's 0.925 / 0.875).
//     Under zero-below-eta and ramp, c_s^2 is the analytic value of the modified P_c.
//   pressure_floor: P = max(P, pressure_floor). Default 0 Pa, no tension, as in the seed's
//     study; a negative value allows tension down to it; -.inf gives plain Tillotson.
//   sound_speed_floor: c_s >= sound_speed_floor * c0 (default 0.01: 1 % of c0).
//   min_density: states below it are evaluated at min_density (default 0: off).
//
// Every finite input gives finite output (defined behaviour at the edges):
//   - u < 0 is evaluated as u = 0 (a cold state; negative u comes from integrator overshoot);
//   - rho below max(min_density, 1e-20 rho0) is evaluated at that density (rho <= 0 included):
//     the guard keeps 1/rho, 1/eta^2 and rho0/rho finite; exp(-alpha z^2) and exp(-beta z)
//     underflow to 0 cleanly as rho -> 0, leaving P -> a rho u in the expanded regime;
//   - rho = 1000 rho0 and u = 1000 u_cv are ordinary states;
//   - a NaN or infinite rho or u is an error: sdk::RuntimeError naming the index and the values.
// There is no ideal-gas fallback far above u_cv (as some codes have): the expanded form is used
// for every u >= u_cv; as rho -> 0 it tends by itself to the ideal gas a rho u (gamma - 1 = a).
//
// Note for cold states far below rho0 with option none: the compressed form tends to B - A as
// rho -> 0, which is 0 for the Benz & Asphaug presets (A = B) but +3.8 GPa for the Spheral
// "pure ice" variant (B = 1.33e10 Pa). That is plain Tillotson; zero-below-eta or ramp avoid it.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/eos.hpp"
#include "ejecta/sdk/parameters.hpp"

namespace ejecta::plugins::eos_tillotson {

// The ten Tillotson material constants, SI.
struct TillotsonMaterial {
  double rho0 = 0.0;   // reference density [kg m^-3]
  double A = 0.0;      // bulk modulus term [Pa]
  double B = 0.0;      // non-linear compression term [Pa]
  double u0 = 0.0;     // E0 [J/kg]
  double u_iv = 0.0;   // energy of incipient vaporisation [J/kg]
  double u_cv = 0.0;   // energy of complete vaporisation [J/kg]
  double a = 0.0;      // dimensionless
  double b = 0.0;      // dimensionless
  double alpha = 0.0;  // on the quadratic term exp(-alpha z^2)
  double beta = 0.0;   // on the linear term exp(-beta z)
};

// A named set of the ten constants. The one table of them (TillotsonEos::presets()) gives the
// words of `preset`, the lookup and the preset's doc.
struct TillotsonPreset {
  std::string_view name;
  TillotsonMaterial material;
  std::string_view source;  // where the constants come from, for the doc
};

enum class ColdExpanded { none, zero_below_eta, ramp };

struct TillotsonOptions {
  TillotsonMaterial material;
  std::string preset = "none";  // for approximations() only
  ColdExpanded cold_expanded = ColdExpanded::none;
  double cold_eta_cut = 0.9;      // zero-below-eta
  double ramp_eta_high = 0.925;   // ramp: factor 1 at and above
  double ramp_eta_low = 0.875;    // ramp: factor 0 at and below
  double pressure_floor = 0.0;    // [Pa], <= 0 (-inf: none)
  double sound_speed_floor = 0.01;  // fraction of c0 = sqrt(A/rho0), 0 < f <= 1
  double min_density = 0.0;       // [kg m^-3]
};

enum class Regime { compressed, cold_expanded, hybrid, expanded };
const char* to_string(Regime r);  // "compressed", "cold-expanded", "hybrid", "expanded"

// One state, fully evaluated (for tests, `ejecta eos` and the conformance tester).
struct TillotsonState {
  double pressure = 0.0;           // after the cold_expanded option and the pressure floor [Pa]
  double sound_speed = 0.0;        // after the sound-speed floor [m/s]
  double raw_sound_speed_squared = 0.0;  // the analytic c_s^2 before the floor [m^2 s^-2]
  Regime regime = Regime::compressed;
};

class TillotsonEos final : public sdk::Eos {
 public:
  static constexpr const char* name = "tillotson";
  static const sdk::Declarations<TillotsonOptions>& declarations();
  // ice, basalt, pure-ice-spheral, basalt-spheral, ice-melosh (in that order), and by name:
  // nullopt for an unknown name and for "none".
  static std::span<const TillotsonPreset> presets();
  static const std::vector<std::string>& preset_names();
  static std::optional<TillotsonMaterial> preset(std::string_view preset_name);

  // From the resolved parameters: the preset's values, overridden by any material parameter
  // given; sdk::InputError listing the missing ones when there is no preset.
  explicit TillotsonEos(const sdk::Parameters& parameters);
  explicit TillotsonEos(const TillotsonOptions& options);

  void evaluate(std::span<const double> density, std::span<const double> internal_energy,
                std::span<double> pressure, std::span<double> sound_speed) const override;
  double reference_density() const override { return options_.material.rho0; }
  std::string regime(double density, double internal_energy) const override;
  std::string approximations() const override;

  // Throws sdk::RuntimeError for a NaN or infinite input, like evaluate().
  TillotsonState state(double density, double internal_energy) const;
  const TillotsonOptions& options() const { return options_; }
  double reference_sound_speed() const;  // c0 = sqrt(A / rho0) [m/s]
  double density_guard() const;          // max(min_density, 1e-20 rho0) [kg m^-3]

 private:
  TillotsonOptions options_;
};

}  // namespace ejecta::plugins::eos_tillotson
