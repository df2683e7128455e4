// The Rankine-Hugoniot jump for any EOS (core/tools/src/verification/hugoniot.cpp): against the
// closed form for the ideal gas, the strong-shock compression limit (gamma + 1)/(gamma - 1), the
// exact Riemann solver (two equal gases colliding make two shocks whose star state is the
// Hugoniot state), and the weak-shock limit of a Tillotson solid, where U_s -> c0 = sqrt(A/rho0)
// with the slope s = dU_s/du_p derived below.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "../../plugins/eos-ideal-gas/ideal_gas_eos.hpp"
#include "../../plugins/eos-tillotson/tillotson_eos.hpp"
#include "ejecta/tools/verification/hugoniot.hpp"
#include "ejecta/tools/verification/riemann.hpp"
#include "ejecta/sdk/error.hpp"

namespace {

namespace sdk = ejecta::sdk;
namespace verification = ejecta::core::verification;
using ejecta::plugins::eos_ideal_gas::IdealGasEos;
using ejecta::plugins::eos_ideal_gas::IdealGasOptions;
using ejecta::plugins::eos_tillotson::TillotsonEos;
using verification::hugoniot_jump;
using verification::HugoniotState;

IdealGasEos ideal_gas(double gamma) {
  IdealGasOptions o;
  o.gamma = gamma;
  return IdealGasEos(o);
}

TillotsonEos basalt() {
  sdk::Parameters p;
  for (const auto& spec : TillotsonEos::declarations().schema().specs()) p.set(spec.name, spec.default_value);
  p.set("preset", std::string("basalt"));
  return TillotsonEos(p);
}

// Ideal gas (e.g. Zel'dovich & Raizer ch. I): with M = U_s/c0 the compression is
// rho0/rho1 = ((gamma-1) M^2 + 2)/((gamma+1) M^2), so u_p = 2 (U_s^2 - c0^2)/((gamma+1) U_s), i.e.
// U_s = (gamma+1)/4 u_p + sqrt(((gamma+1)/4 u_p)^2 + c0^2).
double ideal_gas_shock_speed(double gamma, double c0, double up) {
  const double q = 0.25 * (gamma + 1.0) * up;
  return q + std::sqrt(q * q + c0 * c0);
}

void expect_ideal_gas_closed_form(double gamma, double rho0, double p0, double up) {
  const IdealGasEos eos = ideal_gas(gamma);
  const double e0 = p0 / ((gamma - 1.0) * rho0);
  const double c0 = std::sqrt(gamma * p0 / rho0);
  const HugoniotState s = hugoniot_jump(eos, rho0, e0, up);
  const double us = ideal_gas_shock_speed(gamma, c0, up);
  EXPECT_NEAR(s.p0, p0, 1e-14 * p0);
  EXPECT_NEAR(s.shock_speed, us, 1e-10 * us) << "u_p = " << up;
  EXPECT_NEAR(s.rho1, rho0 * us / (us - up), 1e-10 * s.rho1) << "u_p = " << up;
  EXPECT_NEAR(s.p1, p0 + rho0 * us * up, 1e-10 * s.p1) << "u_p = " << up;
  EXPECT_NEAR(s.e1, e0 + 0.5 * (p0 + s.p1) * (1.0 / rho0 - 1.0 / s.rho1), 1e-10 * s.e1) << "u_p = " << up;
}

TEST(Hugoniot, IdealGasWeakShockMatchesClosedForm) {
  expect_ideal_gas_closed_form(5.0 / 3.0, 1.0, 1.0, 1e-3);
  expect_ideal_gas_closed_form(1.4, 1.2, 1e5, 0.5);  // air at 1 bar, u_p = 0.5 m/s
}

TEST(Hugoniot, IdealGasStrongShockMatchesClosedForm) {
  expect_ideal_gas_closed_form(5.0 / 3.0, 1.0, 1.0, 30.0);
  expect_ideal_gas_closed_form(1.4, 1.2, 1e5, 3000.0);
}

TEST(Hugoniot, WeakShockTravelsAtTheSoundSpeed) {
  const IdealGasEos eos = ideal_gas(5.0 / 3.0);
  const HugoniotState s = hugoniot_jump(eos, 1.0, 1.5, 1e-7);  // P0 = 1, c0 = sqrt(5/3)
  EXPECT_NEAR(s.shock_speed, std::sqrt(5.0 / 3.0), 1e-6);
  EXPECT_GT(s.rho1, 1.0);
  EXPECT_NEAR(s.rho1, 1.0, 1e-6);
}

TEST(Hugoniot, StrongShockCompressionTendsToGammaLimit) {
  for (double gamma : {5.0 / 3.0, 1.4}) {
    const IdealGasEos eos = ideal_gas(gamma);
    // Cold gas: P0 = (gamma-1) 1e-12, u_p = 1: Mach ~ 1e6.
    const HugoniotState s = hugoniot_jump(eos, 1.0, 1e-12, 1.0);
    const double limit = (gamma + 1.0) / (gamma - 1.0);
    EXPECT_NEAR(s.rho1, limit, 1e-9 * limit) << "gamma = " << gamma;
    EXPECT_LT(s.rho1, limit) << "gamma = " << gamma;
    EXPECT_NEAR(s.e1, 0.5, 1e-9);  // e1 - e0 = u_p^2 / 2 when P0 -> 0
  }
}

TEST(Hugoniot, SymmetricCollisionMatchesExactRiemannSolver) {
  // Two equal gases meeting at +-u_p stop: the star state is the Hugoniot state for u_p, and each
  // shock runs into its gas at U_s - u_p in the lab frame.
  const double gamma = 1.4, rho0 = 1.0, p0 = 0.4, up = 2.0;
  const HugoniotState s = hugoniot_jump(ideal_gas(gamma), rho0, p0 / ((gamma - 1.0) * rho0), up);
  const verification::ExactRiemann r({rho0, up, p0}, {rho0, -up, p0}, gamma);
  EXPECT_NEAR(r.star_velocity(), 0.0, 1e-13);
  EXPECT_NEAR(r.star_pressure(), s.p1, 1e-11 * s.p1);
  EXPECT_NEAR(r.star_density_right(), s.rho1, 1e-11 * s.rho1);
  ASSERT_TRUE(r.right_wave().shock);
  EXPECT_NEAR(r.right_wave().head, s.shock_speed - up, 1e-11 * s.shock_speed);
}

// Tillotson near rho0, cold (e0 = 0, P0 = 0): with mu = rho1/rho0 - 1 ~ x + x^2 and omega ~ 1,
//   P1 = A mu + B mu^2 + (a + b) rho0 e1,  e1 = u_p^2/2,  P1 = rho0 U_s^2 x,
// so to first order in x ~ u_p/c0:  U_s^2 = c0^2 + x [c0^2 + B/rho0 + (a + b)/2 c0^2], i.e.
//   U_s = c0 + s u_p,  s = (1 + B/A + (a + b)/2) / 2  (= 1.5 for basalt: B = A, a + b = 2).
TEST(Hugoniot, TillotsonWeakShockGivesLinearUsUp) {
  const TillotsonEos eos = basalt();
  const auto& m = eos.options().material;
  const double c0 = std::sqrt(m.A / m.rho0);
  const double s_expected = 0.5 * (1.0 + m.B / m.A + 0.5 * (m.a + m.b));
  ASSERT_NEAR(s_expected, 1.5, 1e-15);

  const HugoniotState tiny = hugoniot_jump(eos, m.rho0, 0.0, 1e-3);
  EXPECT_NEAR(tiny.p0, 0.0, 1e-6);
  EXPECT_NEAR(tiny.shock_speed, c0, 1e-6 * c0);
  for (double up : {0.1, 1.0, 10.0}) {
    const HugoniotState h = hugoniot_jump(eos, m.rho0, 0.0, up);
    const double slope = (h.shock_speed - c0) / up;
    EXPECT_NEAR(slope, s_expected, 0.01 * s_expected) << "u_p = " << up;
    EXPECT_GT(h.rho1, m.rho0);
  }
  // A genuinely strong shock still satisfies the jump conditions it was solved from.
  const HugoniotState strong = hugoniot_jump(eos, m.rho0, 0.0, 2000.0);
  EXPECT_NEAR(strong.p1, strong.p0 + m.rho0 * strong.shock_speed * 2000.0, 1e-9 * strong.p1);
  EXPECT_NEAR(strong.shock_speed, strong.rho1 * 2000.0 / (strong.rho1 - m.rho0), 1e-9 * strong.shock_speed);
  EXPECT_GT(strong.shock_speed, c0 + 2000.0);  // s > 1: faster than the weak-shock line
}

TEST(Hugoniot, RefusesBadInput) {
  const IdealGasEos eos = ideal_gas(1.4);
  EXPECT_THROW(hugoniot_jump(eos, 1.0, 1.0, 0.0), sdk::InputError);
  EXPECT_THROW(hugoniot_jump(eos, 1.0, 1.0, -1.0), sdk::InputError);
  EXPECT_THROW(hugoniot_jump(eos, 0.0, 1.0, 1.0), sdk::InputError);
  EXPECT_THROW(hugoniot_jump(eos, 1.0, std::nan(""), 1.0), sdk::InputError);
}

}  // namespace
