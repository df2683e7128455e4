// The exact Riemann solver (core/tools/src/verification/riemann.cpp) against the exact solutions that
// Toro tabulates ("Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., Table 4.3:
// p*, u*, rho*_L, rho*_R to 5-6 figures for his tests 1-5, gamma = 1.4), and against properties
// any exact solution has: the Rankine-Hugoniot conditions across its shocks, constant entropy and
// Riemann invariant through its rarefaction fans, continuity at the fan edges and Galilean
// invariance.
#include <gtest/gtest.h>

#include <cmath>

#include "ejecta/tools/verification/riemann.hpp"
#include "ejecta/sdk/error.hpp"

namespace {

using ejecta::core::verification::ExactRiemann;
using ejecta::core::verification::GasState;

constexpr double kGamma = 1.4;

// Toro's test 1 (Sod): left (1, 0, 1), right (0.125, 0, 0.1).
ExactRiemann sod() { return ExactRiemann({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, kGamma); }

// Mass, momentum and energy fluxes in the frame of a wave moving at speed s: equal on both sides
// of a shock (Toro eqs. 3.55-3.57).
struct Fluxes {
  double mass, momentum, energy;
};
Fluxes fluxes(const GasState& w, double s, double gamma) {
  const double v = w.u - s;
  const double e = w.p / ((gamma - 1.0) * w.rho);
  return {w.rho * v, w.rho * v * v + w.p, w.rho * v * (e + 0.5 * v * v) + w.p * v};
}

void expect_jump_conditions(const GasState& ahead, const GasState& behind, double s, double gamma) {
  const Fluxes a = fluxes(ahead, s, gamma), b = fluxes(behind, s, gamma);
  const double scale = std::abs(a.momentum) + std::abs(b.momentum);
  EXPECT_NEAR(a.mass, b.mass, 1e-12 * (std::abs(a.mass) + ahead.rho * std::abs(s)));
  EXPECT_NEAR(a.momentum, b.momentum, 1e-12 * scale);
  EXPECT_NEAR(a.energy, b.energy, 1e-12 * (std::abs(a.energy) + std::abs(b.energy)));
}

TEST(Riemann, SodStarStateMatchesToroTable43Test1) {
  const ExactRiemann r = sod();
  // Table 4.3 gives 5 figures: allow half a unit in the last one.
  EXPECT_NEAR(r.star_pressure(), 0.30313, 0.5e-5);
  EXPECT_NEAR(r.star_velocity(), 0.92745, 0.5e-5);
  EXPECT_NEAR(r.star_density_left(), 0.42632, 0.5e-5);
  EXPECT_NEAR(r.star_density_right(), 0.26557, 0.5e-5);
  EXPECT_TRUE(r.right_wave().shock);
  EXPECT_FALSE(r.left_wave().shock);
  EXPECT_NEAR(r.right_wave().head, 1.75216, 0.5e-5);
  EXPECT_NEAR(r.left_wave().head, -std::sqrt(kGamma), 1e-14);  // head at -a_L
  EXPECT_LT(r.iterations(), 10);
}

TEST(Riemann, SodSampleGivesEachRegion) {
  const ExactRiemann r = sod();
  const GasState far_left = r.sample(-5.0), far_right = r.sample(5.0);
  EXPECT_EQ(far_left.rho, 1.0);
  EXPECT_EQ(far_left.p, 1.0);
  EXPECT_EQ(far_right.rho, 0.125);
  EXPECT_EQ(far_right.p, 0.1);
  // Between the fan tail (u* - a*_L = -0.0703) and the contact (0.927): star left.
  const GasState star_l = r.sample(0.5);
  EXPECT_DOUBLE_EQ(star_l.rho, r.star_density_left());
  EXPECT_DOUBLE_EQ(star_l.u, r.star_velocity());
  EXPECT_DOUBLE_EQ(star_l.p, r.star_pressure());
  // Between the contact and the shock (1.752): star right.
  const GasState star_r = r.sample(1.5);
  EXPECT_DOUBLE_EQ(star_r.rho, r.star_density_right());
  EXPECT_DOUBLE_EQ(star_r.p, r.star_pressure());
  EXPECT_NEAR(r.left_wave().tail, -0.07027, 1e-5);
}

TEST(Riemann, SodShockSatisfiesRankineHugoniot) {
  const ExactRiemann r = sod();
  const double s = r.right_wave().head;
  expect_jump_conditions(r.sample(s + 1e-9), r.sample(s - 1e-9), s, kGamma);
}

TEST(Riemann, SodFanIsIsentropicAndKeepsItsRiemannInvariant) {
  const ExactRiemann r = sod();
  const double a_l = std::sqrt(kGamma);
  const double invariant = 0.0 + 2.0 * a_l / (kGamma - 1.0);  // u + 2a/(gamma-1), left state
  const double head = r.left_wave().head, tail = r.left_wave().tail;
  for (int k = 1; k < 10; ++k) {
    const double xi = head + (tail - head) * k / 10.0;
    const GasState w = r.sample(xi);
    const double a = std::sqrt(kGamma * w.p / w.rho);
    EXPECT_NEAR(w.p / std::pow(w.rho, kGamma), 1.0, 1e-13) << "xi = " << xi;
    EXPECT_NEAR(w.u + 2.0 * a / (kGamma - 1.0), invariant, 1e-13) << "xi = " << xi;
    EXPECT_NEAR(w.u - a, xi, 1e-13) << "xi = " << xi;  // a C- characteristic through the origin
  }
  // Continuous at both edges of the fan.
  EXPECT_NEAR(r.sample(head + 1e-12).rho, 1.0, 1e-10);
  EXPECT_NEAR(r.sample(tail - 1e-12).rho, r.star_density_left(), 1e-10);
  EXPECT_NEAR(r.sample(tail - 1e-12).u, r.star_velocity(), 1e-10);
}

TEST(Riemann, Toro123ProblemHasTwoRarefactions) {
  // Test 2: left (1, -2, 0.4), right (1, 2, 0.4).
  const ExactRiemann r({1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, kGamma);
  EXPECT_NEAR(r.star_pressure(), 0.00189, 0.5e-5);
  EXPECT_NEAR(r.star_velocity(), 0.0, 1e-13);
  EXPECT_NEAR(r.star_density_left(), 0.02185, 0.5e-5);
  EXPECT_NEAR(r.star_density_right(), 0.02185, 0.5e-5);
  EXPECT_FALSE(r.left_wave().shock);
  EXPECT_FALSE(r.right_wave().shock);
  // Symmetric: the solution at -xi mirrors the one at xi.
  for (double xi : {0.1, 0.5, 1.0, 2.5, 4.0}) {
    EXPECT_NEAR(r.sample(xi).rho, r.sample(-xi).rho, 1e-13) << xi;
    EXPECT_NEAR(r.sample(xi).u, -r.sample(-xi).u, 1e-13) << xi;
  }
}

TEST(Riemann, ToroTest3StrongShockMatchesTable43) {
  // Test 3 (left half of Woodward-Colella): left (1, 0, 1000), right (1, 0, 0.01).
  const ExactRiemann r({1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, kGamma);
  EXPECT_NEAR(r.star_pressure(), 460.894, 0.5e-3);
  EXPECT_NEAR(r.star_velocity(), 19.5975, 0.5e-4);
  EXPECT_NEAR(r.star_density_left(), 0.57506, 0.5e-5);
  EXPECT_NEAR(r.star_density_right(), 5.99924, 0.5e-5);
  ASSERT_TRUE(r.right_wave().shock);
  const double s = r.right_wave().head;
  expect_jump_conditions(r.sample(s + 1e-9), r.sample(s - 1e-9), s, kGamma);
  // Near the strong-shock limit rho*/rho_R -> (gamma + 1)/(gamma - 1) = 6, from below.
  EXPECT_LT(r.star_density_right(), 6.0);
}

TEST(Riemann, ToroTest5TwoShocksMatchesTable43) {
  // Test 5: left (5.99924, 19.5975, 460.894), right (5.99242, -6.19633, 46.0950).
  const ExactRiemann r({5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, kGamma);
  // Toro's iteration stops at a relative change of 1e-6, so this row of the table agrees with
  // the converged root to about 1e-5 only (p* 1691.64 vs 1691.647, u* 8.68975 vs 8.689774) ...
  EXPECT_NEAR(r.star_pressure(), 1691.64, 1e-5 * 1691.64);
  EXPECT_NEAR(r.star_velocity(), 8.68975, 1e-5 * 8.68975);
  EXPECT_NEAR(r.star_density_left(), 14.2823, 1e-5 * 14.2823);
  EXPECT_NEAR(r.star_density_right(), 31.0426, 1e-5 * 31.0426);
  // ... and with the root of f(p) found independently by 200 bisections in double precision
  // (Python, eqs. 4.6-4.9 and 4.50/4.57): p* = 1691.6469553991262, u* = 8.689774411632381.
  EXPECT_NEAR(r.star_pressure(), 1691.6469553991262, 1e-10 * 1691.65);
  EXPECT_NEAR(r.star_velocity(), 8.689774411632381, 1e-10 * 8.69);
  EXPECT_NEAR(r.star_density_left(), 14.282349951978404, 1e-10 * 14.3);
  EXPECT_NEAR(r.star_density_right(), 31.042601641619882, 1e-10 * 31.0);
  ASSERT_TRUE(r.left_wave().shock);
  ASSERT_TRUE(r.right_wave().shock);
  const double sl = r.left_wave().head;
  expect_jump_conditions(r.sample(sl - 1e-9), r.sample(sl + 1e-9), sl, kGamma);
}

TEST(Riemann, SolutionIsGalileanInvariant) {
  const double w = 3.7;
  const ExactRiemann a = sod(), b({1.0, w, 1.0}, {0.125, w, 0.1}, kGamma);
  EXPECT_NEAR(b.star_pressure(), a.star_pressure(), 1e-13);
  EXPECT_NEAR(b.star_velocity(), a.star_velocity() + w, 1e-13);
  EXPECT_NEAR(b.right_wave().head, a.right_wave().head + w, 1e-13);
  EXPECT_NEAR(b.sample(0.3 + w).rho, a.sample(0.3).rho, 1e-13);
}

TEST(Riemann, RefusesVacuumAndBadStates) {
  EXPECT_THROW(ExactRiemann({1.0, -20.0, 1.0}, {1.0, 20.0, 1.0}, kGamma), ejecta::sdk::InputError);
  EXPECT_THROW(ExactRiemann({0.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, kGamma), ejecta::sdk::InputError);
  EXPECT_THROW(ExactRiemann({1.0, 0.0, -1.0}, {1.0, 0.0, 1.0}, kGamma), ejecta::sdk::InputError);
  EXPECT_THROW(ExactRiemann({1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, 1.0), ejecta::sdk::InputError);
}

}  // namespace
