// Rankine-Hugoniot jump for any sdk::Eos (hugoniot.hpp has the equations).
#include "ejecta/tools/verification/hugoniot.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::core::verification {

namespace {

double pressure(const sdk::Eos& eos, double rho, double e) {
  double p = 0.0, c = 0.0;
  eos.evaluate_one(rho, e, p, c);
  return p;
}

}  // namespace

HugoniotState hugoniot_jump(const sdk::Eos& eos, double rho0, double e0, double particle_velocity) {
  const double up = particle_velocity;
  if (!(rho0 > 0.0) || !(up > 0.0) || !std::isfinite(rho0) || !std::isfinite(e0) || !std::isfinite(up))
    throw sdk::InputError("Hugoniot: needs rho0 > 0, u_p > 0 and a finite e0, got rho0 = " + format_real(rho0) +
                          " kg/m^3, e0 = " + format_real(e0) + " J/kg, u_p = " + format_real(up) + " m/s");
  HugoniotState s;
  s.p0 = pressure(eos, rho0, e0);

  // With x = 1 - rho0/rho1: rho1 = rho0/(1 - x), U_s = u_p/x and 1/rho0 - 1/rho1 = x/rho0, so
  //   e1 = e0 + u_p^2/2 + P0 x/rho0,   g(x) = P_eos(rho1, e1) - (P0 + rho0 u_p^2 / x).
  // Working in x keeps rho1 - rho0 = rho0 x/(1 - x) exact for weak shocks, where U_s depends on
  // it directly.
  auto state_at = [&](double x, double& rho1, double& e1, double& p1) {
    rho1 = rho0 / (1.0 - x);
    e1 = e0 + 0.5 * up * up + s.p0 * x / rho0;
    p1 = pressure(eos, rho1, e1);
    return p1 - (s.p0 + rho0 * up * up / x);
  };
  double rho1 = 0.0, e1 = 0.0, p1 = 0.0;
  double lo = 1e-300, hi = 1.0 - 1e-9;
  const double g_lo = state_at(lo, rho1, e1, p1), g_hi = state_at(hi, rho1, e1, p1);
  if (!(g_lo < 0.0) || !(g_hi > 0.0))
    throw sdk::RuntimeError("Hugoniot: P_eos(rho1, e1) - (P0 + rho0 U_s u_p) does not change sign for rho1 in (rho0, "
                            "1e9 rho0] (rho0 = " + format_real(rho0) + " kg/m^3, e0 = " + format_real(e0) +
                            " J/kg, u_p = " + format_real(up) + " m/s): the EOS has no shock state for this u_p");
  // Bisection: geometric while the bracket spans more than a factor 2 (x may be ~1e-8 for a
  // weak shock), arithmetic after; stops when the bracket is a few ulps of x wide.
  for (int i = 0; i < 2000 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++i) {
    const double mid = hi > 2.0 * lo ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
    if (state_at(mid, rho1, e1, p1) < 0.0)
      lo = mid;
    else
      hi = mid;
  }
  const double x = 0.5 * (lo + hi);
  state_at(x, rho1, e1, p1);
  s.rho1 = rho1;
  s.e1 = e1;
  s.p1 = p1;
  s.shock_speed = up / x;
  return s;
}

}  // namespace ejecta::core::verification
