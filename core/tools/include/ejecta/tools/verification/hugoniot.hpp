#pragma once
// The Rankine-Hugoniot jump of a steady planar shock in any equation of state (`ejecta verify
// shock`).
//
// A shock runs at speed U_s into material at rest with density rho0, specific internal energy e0
// and pressure P0 = P_eos(rho0, e0); behind it the material moves at the particle velocity u_p.
// Conservation of mass, momentum and energy across the shock (Zel'dovich & Raizer, "Physics of
// Shock Waves and High-Temperature Hydrodynamic Phenomena", 1966, ch. I; Melosh, "Impact
// Cratering", 1989, ch. 3):
//   mass      rho0 U_s = rho1 (U_s - u_p)                  =>  U_s = rho1 u_p / (rho1 - rho0)
//   momentum  P1 - P0 = rho0 U_s u_p
//   energy    P1 u_p = rho0 U_s (e1 - e0 + u_p^2 / 2)
// Eliminating U_s with the mass equation, 1/rho0 - 1/rho1 = u_p / (rho0 U_s), the energy
// equation becomes the Hugoniot energy equation
//   e1 - e0 = (P0 + P1)/2 (1/rho0 - 1/rho1)  =  u_p^2/2 + P0 (1/rho0 - 1/rho1).
// The second form depends on rho1 only through the compression, so for a given u_p the state
// behind the shock is the root rho1 > rho0 of
//   g(rho1) = P_eos(rho1, e1(rho1)) - (P0 + rho0 U_s(rho1) u_p).
#include "ejecta/sdk/eos.hpp"

namespace ejecta::core::verification {

struct HugoniotState {
  double rho1 = 0.0;         // density behind the shock [kg m^-3]
  double p1 = 0.0;           // pressure behind the shock, P_eos(rho1, e1) [Pa]
  double e1 = 0.0;           // specific internal energy behind the shock [J/kg]
  double shock_speed = 0.0;  // U_s relative to the unshocked material [m/s]
  double p0 = 0.0;           // pressure of the unshocked state, P_eos(rho0, e0) [Pa]
};

// The state behind a shock that gives unshocked material (rho0, e0) the particle velocity
// u_p > 0. Found by bisection on the compression x = 1 - rho0/rho1 in (0, 1): g < 0 as x -> 0
// (U_s -> infinity) and g > 0 at large compression for any EOS whose pressure grows with
// density; the bracket's upper end is x = 1 - 1e-9 (rho1 = 1e9 rho0). Throws sdk::InputError for
// rho0 <= 0, u_p <= 0 or non-finite input, and sdk::RuntimeError when g does not change sign on
// the bracket.
HugoniotState hugoniot_jump(const sdk::Eos& eos, double rho0, double e0, double particle_velocity);

}  // namespace ejecta::core::verification
