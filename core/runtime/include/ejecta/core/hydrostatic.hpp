#pragma once
// Hydrostatic-equilibrium structure of a self-gravitating, non-rotating sphere of one material at
// constant specific internal energy u (bodies.NAME.hydrostatic), for initial conditions.
//
// Two methods (the seed, Appendix A point 3):
//   first-order  the seed's eq. A3, p(r) = (2 pi / 3) G rho_bar^2 (a^2 - r^2), the pressure of a
//                uniform sphere of the body's mean density rho_bar, inverted through the EOS,
//                rho(r) = rho(p(r), u). rho_bar is the mean density of the resulting body, so
//                rho_bar <- M[rho]/(4/3 pi a^3) is iterated to a fixed point (secant-accelerated),
//                starting from the zero-pressure density rho(p = 0, u). Good when the body is
//                only slightly compressed (the seed's 200-2000 km icy moons).
//   exact        dP/dr = -G m(r) rho / r^2, dm/dr = 4 pi r^2 rho, rho = rho(P, u), integrated
//                inward from the surface (P(R) = 0, m(R) = M) with classical RK4 on the radial
//                grid (sub-stepped near the centre, where m/r^2 makes plain RK4 second order);
//                the innermost interval [0, r_1] uses the centre series
//                m = 4/3 pi rho_c r^3, P = P_c - (2 pi / 3) G rho_c^2 r^2. The total mass M is
//                found by shooting (bracket, then Illinois regula falsi with bisection fallback,
//                as in WoMa's L1_find_mass) until the mass left at the centre, m(0), vanishes.
//                The first-order mass is the initial guess.
//
// The surface density is the zero-pressure density of the EOS at u: the largest rho with
// P(rho, u) <= 0 (rho_0 for a cold Tillotson material, whose pressure floor makes P = 0 below
// rho_0; below rho_0 for u > 0). Only pressures in [0, P_c] are ever inverted. The EOS is called
// one state at a time (a root per grid point and RK4 stage, seeded from the neighbouring density:
// secant steps with a bisection fallback, 2-4 evaluations each).
#include <cstdint>
#include <string_view>
#include <vector>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/eos.hpp"

namespace ejecta::core {

enum class HydrostaticMethod { none, first_order, exact };

// "none", "first-order", "exact"; an unknown name throws sdk::InputError listing the valid ones.
std::string_view hydrostatic_name(HydrostaticMethod m);
HydrostaticMethod parse_hydrostatic(std::string_view name);

struct HydrostaticRequest {
  double radius = 0.0;            // R [m]
  const sdk::Eos* eos = nullptr;  // the body's material
  double internal_energy = 0.0;   // constant specific internal energy u [J/kg] (0: cold)
  HydrostaticMethod method = HydrostaticMethod::exact;
  int samples = 1000;             // radial grid points from 0 to R (uniform spacing)
  double G = sdk::constants::G;   // [m^3 kg^-1 s^-2]
};

struct HydrostaticProfile {
  HydrostaticMethod method = HydrostaticMethod::exact;
  // At the grid points, ascending r: r[0] = 0, r.back() = R. enclosed_mass[0] = 0 and
  // enclosed_mass.back() = mass.
  std::vector<double> r, density, pressure, enclosed_mass;
  double radius = 0, mass = 0, mean_density = 0, central_pressure = 0, central_density = 0, surface_density = 0;
  int iterations = 0;  // first-order: fixed-point evaluations; exact: shooting integrations
  // Added diagnostics:
  std::int64_t eos_calls = 0;          // single-state EOS evaluations used in all
  double centre_mass_residual = 0.0;   // exact: |m(0)| / M of the accepted shot; first-order: 0
  double seconds = 0.0;                // wall time of hydrostatic_profile()

  // Monotone piecewise-cubic (Fritsch-Carlson / PCHIP) interpolation of the grid values;
  // r is clamped to [0, R].
  double density_at(double r) const;
  double pressure_at(double r) const;
  double enclosed_mass_at(double r) const;
};

// Throws sdk::InputError for a bad request (R <= 0 or not finite, no eos, method none,
// samples < 16, u < 0 or not finite, G <= 0) and sdk::RuntimeError when no equilibrium exists or
// the iteration does not converge (the message says why, with the numbers).
HydrostaticProfile hydrostatic_profile(const HydrostaticRequest& request);

}  // namespace ejecta::core
