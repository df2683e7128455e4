// The verification problems of scenarios/verification/, run through the CLI exactly as a user
// would (`ejecta run`, then `ejecta verify`), in short forms that fit CI. The full-resolution
// runs whose numbers docs/verification.md quotes are the VerificationLong.* tests, excluded from
// the presets' test runs (run them with `cd build/release && ctest -R VerificationLong`).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "verify_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

TEST(Verification, SodDensityErrorFallsWithResolution) {
  // Short form: 16 and 32 particles per unit length (the full problem uses 100). The L1 error
  // must fall, at an observed order above 0.5 (SPH with artificial viscosity converges at
  // about first order on shocks).
  const auto coarse = run_and_verify("sod.yaml", "sod", sod_at(16), -1);
  const double l1_coarse = metric(coarse, "density_l1");
  const auto fine = run_and_verify("sod.yaml", "sod", sod_at(32), -1);
  const double l1_fine = metric(fine, "density_l1");
  const double order = std::log2(l1_coarse / l1_fine);
  std::printf("Sod density L1: %.4g (16/length), %.4g (32/length), observed order %.2f\n", l1_coarse, l1_fine, order);
  EXPECT_GT(order, 0.5);
  EXPECT_LT(l1_fine, 0.03);
}

TEST(Verification, SedovShortFormAt24Cubed) {
  // The full thresholds at 24^3 (13824 nodes): shock radius within 3 % of the similarity
  // solution, total energy to 5e-4.
  const auto j = run_and_verify("sedov.yaml", "sedov", {"bodies.gas.nodes_across=24"});
  EXPECT_LT(metric(j, "shock_radius_rel_error"), 0.03);
  EXPECT_LT(metric(j, "energy_drift"), 5e-4);
}

TEST(Verification, TillotsonSlabStaysStatic) {
  const auto j = run_and_verify("tillotson_static.yaml", "static", {});
  EXPECT_EQ(metric(j, "max_speed_over_sound_speed"), 0.0);
}

TEST(Verification, TillotsonShockMatchesRankineHugoniot) {
  const auto j = run_and_verify("tillotson_shock.yaml", "shock", {});
  EXPECT_LT(metric(j, "plateau_density_rel_error"), 0.05);
  EXPECT_LT(metric(j, "plateau_pressure_rel_error"), 0.05);
}

TEST(Verification, PureHydroConservesMomentumToRoundOff) {
  // The two basalt slabs collide off axis in open space (no periodic faces, so angular momentum
  // is conserved too): linear and angular momentum drift, normalised by sum m |v| and
  // sum m |x| |v|, must stay at round-off (< 1e-12); the pair forces are antisymmetric bit for bit.
  const fs::path out = scratch_dir() / "off_axis";
  const CommandResult run = run_cli({"run", source_path("scenarios/verification/tillotson_shock.yaml").string(), "--out",
                                     out.string(), "--set", "domain.periodic=none", "--set",
                                     "bodies.left.position=[-0.25 m, 0.02 m, 0.01 m]", "--set", "run.end_time=3e-5 s"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CommandResult check = run_cli({"verify", "momentum", out.string(), "--json"});
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  const auto j = nlohmann::json::parse(check.out.substr(check.out.find('{')));
  EXPECT_LT(metric(j, "linear_momentum_drift"), 1e-12);
  EXPECT_LT(metric(j, "angular_momentum_drift"), 1e-12);
  EXPECT_GT(metric(j, "angular_momentum_scale"), 0.0);
}

TEST(Verification, TwoMaterialsImpactConservesMomentum) {
  // The planar shock with an ice slab hitting basalt: each particle's pressure comes from its
  // own material's EOS (one batch call per material); the total momentum of the unequal slabs
  // (ice is lighter) must be conserved to round-off.
  const fs::path out = scratch_dir() / "ice_on_basalt";
  const CommandResult run = run_cli({"run", source_path("scenarios/verification/tillotson_shock.yaml").string(), "--out",
                                     out.string(), "--set", "materials.ice.eos=tillotson", "--set",
                                     "materials.ice.preset=ice", "--set", "bodies.left.material=ice", "--set",
                                     "run.end_time=3e-5 s"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CommandResult check = run_cli({"verify", "momentum", out.string()});
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE(read_text(out / "resolved.yaml").find("preset: ice"), std::string::npos);
}

TEST(VerificationLong, SodAt100PerLength) {
  const auto j = run_and_verify("sod.yaml", "sod", {});
  EXPECT_LT(metric(j, "density_l1"), 1.5e-2);
}

TEST(VerificationLong, SedovAt32Cubed) {
  const auto j = run_and_verify("sedov.yaml", "sedov", {});
  EXPECT_LT(metric(j, "shock_radius_rel_error"), 0.03);
  EXPECT_LT(metric(j, "energy_drift"), 5e-4);
}
