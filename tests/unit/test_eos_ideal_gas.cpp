// eos.ideal-gas: P = (gamma - 1) rho u, c_s = sqrt(gamma (gamma - 1) u), exercised directly.
// Hand values (Sod's states), the documented clamps (u < 0, rho < 0), NaN as an error naming the
// index, the parameter checks and the density_for_pressure round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../../plugins/eos-ideal-gas/ideal_gas_eos.hpp"
#include "ejecta/sdk/eos.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "test_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
using ejecta::plugins::eos_ideal_gas::IdealGasEos;

sdk::Parameters resolved(const std::vector<std::pair<std::string, sdk::ParamValue>>& overrides = {}) {
  sdk::Parameters p;
  const sdk::ParameterSchema schema = IdealGasEos::declarations().schema();
  for (const auto& spec : schema.specs()) p.set(spec.name, spec.default_value);
  for (const auto& [name, value] : overrides) p.set(name, value);
  return p;
}

struct PC {
  double p, c;
};
PC eval(const sdk::Eos& eos, double rho, double u) {
  PC r{};
  eos.evaluate_one(rho, u, r.p, r.c);
  return r;
}

TEST(IdealGas, SodStatesByHand) {
  const IdealGasEos eos(resolved({{"gamma", 1.4}}));
  // Left: P = 0.4 * 1 * 2.5 = 1; c_s = sqrt(1.4 * 0.4 * 2.5) = sqrt(1.4).
  EXPECT_DOUBLE_EQ(eval(eos, 1.0, 2.5).p, 1.0);
  EXPECT_DOUBLE_EQ(eval(eos, 1.0, 2.5).c, std::sqrt(1.4));
  // Right: P = 0.4 * 0.125 * 2 = 0.1; c_s = sqrt(1.12).
  EXPECT_DOUBLE_EQ(eval(eos, 0.125, 2.0).p, 0.1);
  EXPECT_DOUBLE_EQ(eval(eos, 0.125, 2.0).c, std::sqrt(1.12));
  // c_s^2 = gamma P / rho.
  EXPECT_DOUBLE_EQ(std::pow(eval(eos, 0.125, 2.0).c, 2), 1.4 * 0.1 / 0.125);
  EXPECT_EQ(eos.regime(1.0, 1.0), "");  // a single branch
}

TEST(IdealGas, DefaultsAreFiveThirdsAndUnitReferenceDensity) {
  const IdealGasEos eos(resolved());
  EXPECT_DOUBLE_EQ(eos.options().gamma, 5.0 / 3.0);
  EXPECT_EQ(eos.reference_density(), 1.0);
  // P = (2/3) rho u, c_s^2 = (10/9) u.
  EXPECT_DOUBLE_EQ(eval(eos, 3.0, 1.5).p, 3.0);
  EXPECT_DOUBLE_EQ(eval(eos, 3.0, 0.9).c, 1.0);
  const IdealGasEos dense(resolved({{"reference_density", 1.225}}));
  EXPECT_EQ(dense.reference_density(), 1.225);
  EXPECT_EQ(eval(dense, dense.reference_density(), 0.0).p, 0.0);
}

TEST(IdealGas, NegativeEnergyAndDensityAreClampedToZero) {
  const IdealGasEos eos(resolved());
  EXPECT_EQ(eval(eos, 1.0, -5.0).p, 0.0);
  EXPECT_EQ(eval(eos, 1.0, -5.0).c, 0.0);
  EXPECT_EQ(eval(eos, -1.0, 5.0).p, 0.0);
  EXPECT_DOUBLE_EQ(eval(eos, -1.0, 5.0).c, eval(eos, 1.0, 5.0).c);  // c_s does not depend on rho
  EXPECT_EQ(eval(eos, 0.0, 5.0).p, 0.0);
  for (double rho : {0.0, 1e-300, 1e300})
    for (double u : {-1e300, 0.0, 1e-300, 1e6}) {
      const PC r = eval(eos, rho, u);
      EXPECT_TRUE(std::isfinite(r.p) && std::isfinite(r.c)) << rho << " " << u;
    }
}

TEST(IdealGas, NonFiniteInputIsAnErrorNamingTheIndexAndValue) {
  const IdealGasEos eos(resolved());
  std::vector<double> rho{1, 2, 3}, u{1, std::numeric_limits<double>::quiet_NaN(), 1}, p(3), c(3);
  try {
    eos.evaluate(rho, u, p, c);
    FAIL() << "no error";
  } catch (const sdk::RuntimeError& e) {
    EXPECT_EQ(std::string(e.what()),
              "eos.ideal-gas: non-finite input at index 1: density = 2 kg/m^3, internal energy = nan J/kg");
  }
  u[1] = 1;
  rho[2] = -std::numeric_limits<double>::infinity();
  EXPECT_THROW(eos.evaluate(rho, u, p, c), sdk::RuntimeError);
  std::vector<double> shorter(2);
  EXPECT_THROW(eos.evaluate(rho, u, shorter, c), sdk::RuntimeError);
}

TEST(IdealGas, GammaMustExceedOne) {
  // Refused where the parameters are read (the EOS does not check them again).
  const sdk::ParameterSchema s = IdealGasEos::declarations().schema();
  for (const char* g : {"1", "0.5", ".inf"})
    EXPECT_NE(ejecta::test::loader_refusal(s, std::string("{gamma: ") + g + "}")
                  .find("p.gamma = " + std::string(g) + " is out of range: expected gamma > 1, finite"),
              std::string::npos)
        << g;
  EXPECT_NE(ejecta::test::loader_refusal(s, "{gamma: .nan}").find("NaN is not a valid value"), std::string::npos);
  EXPECT_NE(ejecta::test::loader_refusal(s, "{reference_density: 0}"), "");
  EXPECT_TRUE(s.find("gamma")->min_exclusive);
  EXPECT_EQ(*s.find("gamma")->min_value, 1.0);
  EXPECT_EQ(s.find("reference_density")->dimension, sdk::dim::density);
}

TEST(IdealGas, DensityForPressureRoundTrip) {
  const IdealGasEos eos(resolved({{"gamma", 1.4}}));
  for (double rho : {1e-3, 0.125, 1.0, 50.0})
    for (double u : {0.1, 2.5, 1e5}) {
      const double target = eval(eos, rho, u).p;
      const double found = sdk::density_for_pressure(eos, target, u, 0.5, 2.0, 1e-14);
      EXPECT_NEAR(found, rho, 1e-10 * rho) << rho << " " << u;
    }
}

TEST(IdealGas, BatchEqualsOneAtATime) {
  const IdealGasEos eos(resolved());
  std::vector<double> rho, u;
  for (int i = 0; i < 100; ++i) {
    rho.push_back(0.01 * (i + 1));
    u.push_back(i % 7 == 0 ? -1.0 : 0.5 * i);
  }
  std::vector<double> p(rho.size()), c(rho.size());
  eos.evaluate(rho, u, p, c);
  for (std::size_t k = 0; k < rho.size(); ++k) {
    const PC r = eval(eos, rho[k], u[k]);
    EXPECT_EQ(p[k], r.p);
    EXPECT_EQ(c[k], r.c);
  }
}

}  // namespace
