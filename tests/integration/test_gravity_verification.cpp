// Self-gravity with hydrodynamics: the Evrard (1988) collapse of scenarios/verification/evrard.yaml,
// run through the CLI as a user would (`ejecta run`, then `ejecta verify evrard`), and the radial
// density profile it starts from. The short form runs at fewer nodes to the same end time; the
// full N ~ 1e4 run is VerificationLong.EvrardCollapse27Across (left out of the presets' test runs:
// `cd build/release && ctest -R VerificationLong`).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ejecta/core/radial_profile.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "test_support.hpp"
#include "verify_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;
namespace verification = ejecta::core::verification;

namespace {

constexpr double kRadius = 1.0e6, kMeanDensity = 1000.0;  // evrard.yaml

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs evrard.yaml with --set overrides into `out`; returns the wall time [s].
double run_evrard(const fs::path& out, const std::vector<std::string>& sets) {
  std::vector<std::string> args{"run", source_path("scenarios/verification/evrard.yaml").string(), "--out", out.string(),
                                "--quiet"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const auto t0 = std::chrono::steady_clock::now();
  const CommandResult run = run_cli(args);
  const double wall = seconds_since(t0);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return wall;
}

nlohmann::json verify_evrard(const fs::path& out, const std::vector<std::string>& extra = {}, int expected_exit = 0) {
  return verify_json("evrard", out, expected_exit, extra);
}

// The largest |F(r) - M(<r)/M| over the particles' radii (F: the fraction within r).
double ks_distance(const ejecta::core::DensityProfile& p, std::vector<double> r) {
  std::sort(r.begin(), r.end());
  const double n = static_cast<double>(r.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < r.size();) {
    std::size_t j = i;
    while (j < r.size() && r[j] - r[i] <= 1e-9 * kRadius) ++j;
    const double f = p.enclosed_mass_fraction(r[i]);
    worst = std::max({worst, std::abs(static_cast<double>(i) / n - f), std::abs(static_cast<double>(j) / n - f)});
    i = j;
  }
  return worst;
}

// The first snapshot of an Evrard run: nodes follow rho ~ 1/r and start at its density. The
// remap carries the grid's own KS distance from a uniform sphere over unchanged (largest near the
// surface: 0.050 at 16 across, 0.0215 at 27), so the bound is the lattice's.
void expect_evrard_initial_state(const fs::path& out, double ks_bound) {
  const auto files = verification::snapshot_files(out);
  const verification::Snapshot s = verification::read_snapshot(files.front());
  ASSERT_EQ(s.time, 0.0);
  ASSERT_EQ(s.density.size(), s.size());
  const ejecta::core::DensityProfile evrard(ejecta::core::ProfileKind::power_law, kRadius, kMeanDensity, 1.0);
  std::vector<double> r(s.size());
  double mass = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    r[i] = std::hypot(s.position[0][i], s.position[1][i], s.position[2][i]);
    mass += s.mass[i];
    ASSERT_LE(r[i], kRadius * (1 + 1e-12));
    EXPECT_NEAR(s.density[i], evrard.node_density(r[i], s.size()), 1e-12 * s.density[i]) << "particle " << i;
  }
  EXPECT_NEAR(mass, evrard.mass(), 1e-12 * evrard.mass());
  EXPECT_LT(ks_distance(evrard, r), ks_bound);
}

TEST(GravityVerification, EvrardShortFormConservesEnergy) {
  // 16 nodes across (2,176 nodes) to the full end time, 0.8 t_ff, with the same softening
  // length, with the scenario's octree and with the exact direct sum. The threshold
  // 2e-3 is kept as it is: the error grows only mildly as the resolution drops (direct:
  // 4.3e-5 at 27 across, 7.5e-5 at 20, 9.7e-5 here in 157 steps; octree: 8.1e-5 at 27 across,
  // 1.1e-4 here), so the short form keeps a margin of about 20.
  for (const char* solver : {"octree", "direct"}) {
  SCOPED_TRACE(solver);
  const fs::path out = scratch_dir() / (std::string("evrard_") + solver);
  const double wall = run_evrard(out, {"bodies.gas.nodes_across=16", std::string("physics.gravity.solver=") + solver});
  std::printf("Evrard short form (16 across): %.1f s wall\n", wall);
  expect_evrard_initial_state(out, 0.06);
  const auto j = verify_evrard(out);
  std::printf("Evrard short form: energy_error %.3g, t/t_ff %.4g, kinetic peak %.3g |W0|, thermal gain %.3g\n",
              metric(j, "energy_error"), metric(j, "t_over_t_ff"), metric(j, "kinetic_energy_peak"),
              metric(j, "thermal_energy_gain"));
  EXPECT_LT(metric(j, "energy_error"), 2e-3);
  EXPECT_NEAR(metric(j, "t_over_t_ff"), 0.8, 1e-9);
  EXPECT_NEAR(metric(j, "internal_energy_over_gm_r"), 0.05, 1e-6);
  // The collapse is under way: kinetic energy has grown to a good fraction of |W0| and the gas
  // has been compressed and heated.
  EXPECT_GT(metric(j, "kinetic_energy_peak"), 0.1);
  EXPECT_GT(metric(j, "thermal_energy_gain"), 1.5);
  }
}

TEST(GravityVerification, EvrardCheckRefusesAnUnfinishedRun) {
  const fs::path out = scratch_dir() / "evrard_3_steps";
  run_evrard(out, {"bodies.gas.nodes_across=8", "run.max_steps=3"});
  const CommandResult check = run_cli({"verify", "evrard", out.string()});
  EXPECT_EQ(check.exit_code, 2) << check.out << check.err;
  EXPECT_NE(check.err.find("verify evrard: the run stopped at t = "), std::string::npos) << check.err;
  EXPECT_NE(check.err.find("before run.end_time"), std::string::npos) << check.err;
}

TEST(GravityVerification, EvrardCheckRefusesAnotherSetup) {
  // The cold collapse is a uniform, gravity-only sphere.
  const fs::path out = scratch_dir() / "cold_collapse";
  const CommandResult run = run_cli({"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--out", out.string(),
                                     "--quiet", "--set", "run.max_steps=2", "--set", "bodies.sphere.nodes_across=8"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CommandResult check = run_cli({"verify", "evrard", out.string()});
  EXPECT_EQ(check.exit_code, 2) << check.out << check.err;
  EXPECT_NE(check.err.find("verify evrard: the run has no hydrodynamics (physics.hydro)"), std::string::npos) << check.err;

  // The Evrard gas with a uniform density is not the Evrard setup either.
  const fs::path uniform = scratch_dir() / "uniform";
  run_evrard(uniform, {"bodies.gas.nodes_across=8", "run.max_steps=2", "bodies.gas.profile=power-law",
                       "bodies.gas.profile_exponent=0"});
  const CommandResult check2 = run_cli({"verify", "evrard", uniform.string()});
  EXPECT_EQ(check2.exit_code, 2) << check2.out << check2.err;
  EXPECT_NE(check2.err.find("must have `profile: power-law` with `profile_exponent: 1` (rho ~ 1/r), got profile "
                            "power-law with exponent 0"),
            std::string::npos)
      << check2.err;
}

TEST(GravityVerification, PlummerSphereStartsOnItsProfile) {
  // A gravity-only Plummer sphere (a = R/3, truncated at R): the nodes' enclosed mass follows
  // M(<r) and the mass is the uniform body's.
  const fs::path out = scratch_dir() / "plummer";
  const CommandResult run = run_cli({"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--out", out.string(),
                                     "--quiet", "--set", "run.max_steps=0", "--set", "bodies.sphere.profile=plummer",
                                     "--set", "bodies.sphere.scale_radius=333 km"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto s = verification::read_snapshot(verification::snapshot_files(out).front());
  const ejecta::core::DensityProfile plummer(ejecta::core::ProfileKind::plummer, kRadius, kMeanDensity, 1.0, 333e3);
  std::vector<double> r(s.size());
  double mass = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    r[i] = std::hypot(s.position[0][i], s.position[1][i], s.position[2][i]);
    mass += s.mass[i];
  }
  EXPECT_NEAR(mass, plummer.mass(), 1e-12 * mass);
  EXPECT_LT(ks_distance(plummer, r), 0.035);  // 20 across: the lattice's own 0.0296
  EXPECT_NE(read_text(out / "resolved.yaml").find("scale_radius: 333000"), std::string::npos);
}

TEST(VerificationLong, EvrardCollapse27Across) {
  // evrard.yaml as it stands: 10,395 nodes to 0.8 t_ff, energy error below 2e-3 of |E_pot(0)|
  // (octree: measured 8.1e-5 in 329 steps, 19 s on two threads; direct: 4.3e-5, 51 s on one).
  const fs::path out = scratch_dir() / "evrard";
  const double wall = run_evrard(out, {});
  expect_evrard_initial_state(out, 0.03);
  const auto j = verify_evrard(out);
  std::printf("Evrard 27 across: energy_error %.3g (%.0f s wall), t/t_ff %.4g, kinetic peak %.3g |W0|, thermal gain %.3g\n",
              metric(j, "energy_error"), wall, metric(j, "t_over_t_ff"), metric(j, "kinetic_energy_peak"),
              metric(j, "thermal_energy_gain"));
  EXPECT_LT(metric(j, "energy_error"), 2e-3);
  EXPECT_NEAR(metric(j, "t_over_t_ff"), 0.8, 1e-9);
}

}  // namespace
