// The self-similar Sedov-Taylor profile (core/tools/src/verification/sedov.cpp: SedovProfile), which
// `ejecta verify sedov` compares densities with (density_l1): its energy integral gives the
// tabulated xi0, the shock end satisfies the strong-shock jump, and the density vanishes at the
// centre.
#include <gtest/gtest.h>

#include <cmath>

#include "ejecta/tools/verification/sedov.hpp"
#include "ejecta/sdk/error.hpp"

namespace {

namespace verification = ejecta::core::verification;

TEST(SedovProfile, EnergyIntegralGivesTheTabulatedConstant) {
  // Kamm & Timmes (2007): 1.15167 for gamma = 5/3, about 1.033 for 1.4 (3D, uniform density).
  EXPECT_NEAR(verification::sedov_xi0(5.0 / 3.0), verification::kSedovXi0Gamma5Over3, 2e-5);
  EXPECT_NEAR(verification::sedov_xi0(1.4), 1.033, 1e-3);
}

TEST(SedovProfile, ShockJumpCentreAndOutside) {
  const verification::SedovProfile p(5.0 / 3.0);
  // Just behind the shock: the strong-shock compression (gamma + 1) / (gamma - 1) = 4.
  const auto shock = p.at(p.delta_max());
  EXPECT_NEAR(shock.xi, 1.0, 1e-14);
  EXPECT_NEAR(shock.density, 1.0, 1e-14);
  EXPECT_NEAR(shock.velocity, 1.0, 1e-14);
  EXPECT_NEAR(shock.pressure, 1.0, 1e-14);
  EXPECT_NEAR(p.density_ratio(1.0 - 1e-9), 4.0, 1e-4);
  EXPECT_EQ(p.density_ratio(1.0), 1.0);
  EXPECT_EQ(p.density_ratio(2.0), 1.0);
  // Falling monotonically to (nearly) 0 at the centre: a hot, evacuated core.
  double last = p.density_ratio(0.999);
  for (double xi = 0.99; xi > 0.0; xi -= 0.01) {
    const double rho = p.density_ratio(xi);
    EXPECT_LE(rho, last + 1e-12) << xi;
    last = rho;
  }
  EXPECT_LT(p.density_ratio(0.5), 0.1);
  EXPECT_LT(p.density_ratio(0.0), 1e-6);
  // The pressure tends to a constant (about 0.31 p2 for gamma = 5/3) at the centre.
  EXPECT_NEAR(p.at(1e-15).pressure, 0.306, 2e-3);
  EXPECT_THROW(verification::SedovProfile(2.0), ejecta::sdk::InputError);
  EXPECT_THROW(verification::SedovProfile(1.0), ejecta::sdk::InputError);
}

}  // namespace
