// sdk::evaluate_eos_by_material: one batch call per material, results scattered back to the
// right particles (interleaved materials, as after a Morton sort), and a clear error for a
// material index outside the scene.
#include <gtest/gtest.h>

#include <memory>

#include "../../plugins/eos-ideal-gas/ideal_gas_eos.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/hydro.hpp"

namespace {
using namespace ejecta;

std::shared_ptr<const sdk::Eos> gas(double gamma) {
  plugins::eos_ideal_gas::IdealGasOptions o;
  o.gamma = gamma;
  return std::make_shared<plugins::eos_ideal_gas::IdealGasEos>(o);
}

TEST(EosByMaterial, InterleavedMaterialsGetTheirOwnEos) {
  const std::vector<std::shared_ptr<const sdk::Eos>> eos{gas(5.0 / 3.0), gas(1.4), gas(1.1)};
  const std::size_t n = 1000;
  std::vector<std::int64_t> material(n);
  std::vector<double> rho(n), u(n), P(n), c(n);
  for (std::size_t i = 0; i < n; ++i) {
    material[i] = static_cast<std::int64_t>((i * 7) % 3);
    rho[i] = 1.0 + 0.001 * static_cast<double>(i);
    u[i] = 2.0 + 0.01 * static_cast<double>(i % 17);
  }
  std::vector<std::vector<double>> scratch;
  sdk::evaluate_eos_by_material(eos, material, rho, u, P, c, scratch);
  for (std::size_t i = 0; i < n; ++i) {
    double p1, c1;
    eos[static_cast<std::size_t>(material[i])]->evaluate_one(rho[i], u[i], p1, c1);
    EXPECT_EQ(P[i], p1) << i;
    EXPECT_EQ(c[i], c1) << i;
  }
}

TEST(EosByMaterial, RefusesAMaterialOutsideTheScene) {
  const std::vector<std::shared_ptr<const sdk::Eos>> eos{gas(5.0 / 3.0), gas(1.4)};
  std::vector<std::int64_t> material{0, 1, 2};
  std::vector<double> rho(3, 1.0), u(3, 1.0), P(3), c(3);
  std::vector<std::vector<double>> scratch;
  try {
    sdk::evaluate_eos_by_material(eos, material, rho, u, P, c, scratch);
    FAIL() << "material 2 of 2 accepted";
  } catch (const sdk::RuntimeError& e) {
    EXPECT_STREQ(e.what(), "hydro: particle index 2 has material 2, outside the scene's 2 materials");
  }
  const std::vector<std::shared_ptr<const sdk::Eos>> one{gas(5.0 / 3.0)};
  EXPECT_THROW(sdk::evaluate_eos_by_material(one, material, rho, u, P, c, scratch), sdk::RuntimeError);
}
}  // namespace
