// hydro.asph against hydro.sph on the verification problems, at the same nodes and the same
// neighbour number (asph's nodes_per_h = sph's eta), through the CLI and the checkers of
// `ejecta verify`. Measured (docs/asph.md, "Accuracy against sph"): ASPH's kernel follows the
// node spacing along each axis, so it is finer where a flow pushes nodes together along x (the
// shock side of Sod, the Tillotson shock's plateau) and coarser where it pulls them apart (Sod's
// rarefaction and left plateau). The bounds below are the measured values with a margin of
// about a third, so that they catch a regression of either scheme's accuracy, not round-off;
// where ASPH is measured the better, the test asks that it stays so.
//
// Left out of the ASan preset (several runs, minutes there); the release suite runs them.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "verify_support.hpp"

using namespace ejecta::test;

namespace {

std::vector<std::string> with(std::vector<std::string> sets, const std::string& hydro) {
  sets.push_back("physics.hydro=" + hydro);
  sets.push_back("run.threads=1");
  return sets;
}

}  // namespace

TEST(AsphAccuracy, SodIsSharperAtTheShockAndBroaderInTheRarefaction) {
  // 32 per unit length (the short form of Verification.SodDensityErrorFallsWithResolution).
  // Measured: density L1 0.0168 (sph) and 0.0228 (asph); left of the contact 0.0156 and 0.0230,
  // right of it (the right plateau and the shock) 0.0266 and 0.0210.
  const auto sph = run_and_verify("sod.yaml", "sod", with(sod_at(32), "{solver: sph, density: summation, eta: 1.5}"),
                                  -1, "sph");
  const auto asph = run_and_verify(
      "sod.yaml", "sod", with(sod_at(32), "{solver: asph, density: summation, nodes_per_h: 1.5}"), -1, "asph");
  const double s_all = metric(sph, "density_l1"), a_all = metric(asph, "density_l1");
  const double s_right = metric(sph, "density_l1_right_of_contact"), a_right = metric(asph, "density_l1_right_of_contact");
  const double s_left = metric(sph, "density_l1_left_of_contact"), a_left = metric(asph, "density_l1_left_of_contact");
  std::printf("Sod density L1, sph / asph: all %.4g / %.4g, left of contact %.4g / %.4g, right %.4g / %.4g\n", s_all,
              a_all, s_left, a_left, s_right, a_right);
  EXPECT_LT(a_right, s_right) << "ASPH resolves the compressed side better";
  EXPECT_LT(a_all, 1.8 * s_all);
  EXPECT_LT(a_all, 0.03);
  EXPECT_LT(s_all, 0.022);
}

TEST(AsphAccuracy, TillotsonShockPlateauMatchesRankineHugoniot) {
  // The basalt slabs at 2 km/s (scenarios/verification/tillotson_shock.yaml), nodes_per_h 1.2
  // (sph's cubic-spline neighbour number). Measured: plateau density error 0.0018 (sph) and
  // 0.0015 (asph), pressure 0.0090 and 0.0037; shock position 0.017 and 0.021.
  const auto sph = run_and_verify("tillotson_shock.yaml", "shock", with({}, "{solver: sph}"), 0, "sph");
  const auto asph = run_and_verify("tillotson_shock.yaml", "shock", with({}, "{solver: asph, nodes_per_h: 1.2}"), 0,
                                   "asph");
  const double s_p = metric(sph, "plateau_pressure_rel_error"), a_p = metric(asph, "plateau_pressure_rel_error");
  const double s_rho = metric(sph, "plateau_density_rel_error"), a_rho = metric(asph, "plateau_density_rel_error");
  std::printf("Tillotson shock, sph / asph: plateau density %.3g / %.3g, pressure %.3g / %.3g, position %.3g / %.3g\n",
              s_rho, a_rho, s_p, a_p, metric(sph, "shock_position_rel_error"),
              metric(asph, "shock_position_rel_error"));
  EXPECT_LT(a_p, s_p) << "the plateau pressure is the closer with ASPH";
  EXPECT_LT(a_rho, 0.003);
  EXPECT_LT(a_p, 0.006);
  EXPECT_LT(metric(asph, "shock_position_rel_error"), 0.03);
}

TEST(AsphAccuracy, SedovShockRadiusAndDensityAtSixteenCubed) {
  // 16^3 nodes, nodes_per_h 1.2. Measured: shock radius error 0.55 % (sph) and 0.84 % (asph),
  // density L1 0.177 and 0.202, energy drift 4.0e-4 and 3.8e-4.
  const auto sph = run_and_verify("sedov.yaml", "sedov", with({"bodies.gas.nodes_across=16"}, "{solver: sph}"), -1,
                                  "sph");
  const auto asph = run_and_verify(
      "sedov.yaml", "sedov", with({"bodies.gas.nodes_across=16"}, "{solver: asph, nodes_per_h: 1.2}"), -1, "asph");
  std::printf("Sedov 16^3, sph / asph: shock radius error %.3g / %.3g, density L1 %.3g / %.3g\n",
              metric(sph, "shock_radius_rel_error"), metric(asph, "shock_radius_rel_error"),
              metric(sph, "density_l1"), metric(asph, "density_l1"));
  EXPECT_LT(metric(asph, "shock_radius_rel_error"), 0.015);
  EXPECT_LT(metric(asph, "density_l1"), 1.3 * metric(sph, "density_l1"));
  EXPECT_LT(metric(asph, "energy_drift"), 5e-4);
}

TEST(AsphAccuracy, CollidingSlabsConserveLinearMomentumToRoundOff) {
  // Verification.PureHydroConservesMomentumToRoundOff with asph: the two basalt slabs collide
  // off axis in open space. The pair forces lie along the mean kernel gradient, antisymmetric
  // in i and j, so linear momentum stays at round-off (< 1e-12 of sum m |v|) for any H. They
  // are not along r_ij for an anisotropic kernel, so angular momentum is not exact: measured
  // 1.6e-4 of sum m |x| |v| through the collision (sph: round-off), bounded at 1e-3, which
  // a one-sided force (of the order of the impulse itself) would exceed.
  const std::filesystem::path out = scratch_dir() / "off_axis";
  const CommandResult run = run_cli({"run", source_path("scenarios/verification/tillotson_shock.yaml").string(),
                                     "--out", out.string(), "--threads", "1", "--set", "physics.hydro.solver=asph",
                                     "--set", "domain.periodic=none", "--set",
                                     "bodies.left.position=[-0.25 m, 0.02 m, 0.01 m]", "--set", "run.end_time=3e-5 s"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CommandResult check = run_cli({"verify", "momentum", out.string(), "--json"});
  const auto j = nlohmann::json::parse(check.out.substr(check.out.find('{')));
  std::printf("colliding slabs, asph: linear momentum drift %.3g, angular %.3g\n", metric(j, "linear_momentum_drift"),
              metric(j, "angular_momentum_drift"));
  EXPECT_LT(metric(j, "linear_momentum_drift"), 1e-12);
  EXPECT_LT(metric(j, "angular_momentum_drift"), 1e-3);
}
