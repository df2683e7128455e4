// Initial conditions from YAML through the CLI: hydrostatic bodies start on their structure (the
// structure computed here again, independently of the run), the impact block places the bodies
// by speed and angle, and settling runs are written and leave the body at rest. The settled
// target (scenarios/verification/settled_target.yaml) has a short form here and its full form
// under VerificationLong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>

#include "ejecta/core/hydrostatic.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "ejecta/sdk/eos.hpp"
#include "test_support.hpp"
#include "verify_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;
namespace core = ejecta::core;
namespace sdk = ejecta::sdk;

namespace {

CommandResult run_scenario(const fs::path& scenario, const fs::path& out, const std::vector<std::string>& sets) {
  // One thread: ctest runs two tests at once on the 2-core CI machine, and oversubscribed OpenMP
  // threads spin (measured: the quickstart 50 s with 2 threads beside another test, 8.5 s alone).
  std::vector<std::string> args{"run", scenario.string(), "--quiet", "--out", out.string(), "--threads", "1"};
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return run_cli(args);
}

fs::path write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// A 2000 km basalt body: compressed by ~10 % at the centre (P_c ~ 4.9 GPa), so the radial remap
// moves nodes measurably.
const char* kBasaltBody = R"(schema_version: 1
materials:
  basalt: {eos: tillotson, preset: basalt}
bodies:
  moon: {material: basalt, radius: 2000 km, placer: hcp, nodes_across: 20, hydrostatic: exact,
         internal_energy_profile: cold}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 1 t_grav, max_steps: 0}
)";

}  // namespace

TEST(InitialConditions, HydrostaticBodyStartsOnItsStructure) {
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "out";
  const auto r = run_scenario(write_file(dir / "basalt.yaml", kBasaltBody), out, {});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto snap = core::verification::read_snapshot(out / "snapshot_0000.h5");

  // The same structure, computed here from the plugin's EOS.
  core::Registry registry;
  core::PluginLoader loader(registry);
  ASSERT_TRUE(loader.ensure("eos", "tillotson"));
  const auto& entry = registry.require("eos", "tillotson");
  sdk::Parameters params;
  for (const auto& s : entry.info.schema.specs()) params.set(s.name, s.default_value);
  params.set("preset", std::string("basalt"));
  const auto eos = registry.create<sdk::Eos>("tillotson", params);
  core::HydrostaticRequest req;
  req.radius = 2000e3;
  req.eos = eos.get();
  req.method = core::HydrostaticMethod::exact;
  const core::HydrostaticProfile st = core::hydrostatic_profile(req);

  // Mass: the structure's, not rho_0 x volume.
  const double mass = std::accumulate(snap.mass.begin(), snap.mass.end(), 0.0);
  EXPECT_NEAR(mass / st.mass, 1.0, 1e-12);
  EXPECT_GT(st.mass, eos->reference_density() * 4.0 / 3.0 * M_PI * std::pow(2000e3, 3) * 1.01) << "compressed";

  // Nodes follow the structure's enclosed mass: the fraction of nodes inside r equals M(<r)/M
  // to within the lattice's shell noise (a few nodes in ~6,000, measured 0.3 % at r = R/2).
  std::vector<double> radius(snap.size());
  for (std::size_t i = 0; i < snap.size(); ++i)
    radius[i] = std::hypot(snap.position[0][i], snap.position[1][i], snap.position[2][i]);
  for (double x : {0.4, 0.6, 0.8}) {
    const double r0 = x * req.radius;
    const auto inside = std::count_if(radius.begin(), radius.end(), [&](double v) { return v < r0; });
    const double fraction = static_cast<double>(inside) / static_cast<double>(snap.size());
    double m_inside = 0;  // the structure's M(<r0), by the trapezoid rule on its table
    for (std::size_t k = 1; k < st.r.size() && st.r[k - 1] < r0; ++k) {
      const double hi = std::min(st.r[k], r0), w = (hi - st.r[k - 1]) / (st.r[k] - st.r[k - 1]);
      m_inside = st.enclosed_mass[k - 1] + w * (st.enclosed_mass[k] - st.enclosed_mass[k - 1]);
    }
    EXPECT_NEAR(fraction, m_inside / st.mass, 0.015) << "r = " << x << " R";
    // ... and not the uniform sphere's x^3: compression puts more mass inside.
    EXPECT_GT(m_inside / st.mass, x * x * x * 1.02) << "r = " << x << " R";
  }

  // Densities: each node starts at the structure's density at its radius.
  ASSERT_EQ(snap.density.size(), snap.size());
  double worst = 0;
  for (std::size_t i = 0; i < snap.size(); ++i)
    worst = std::max(worst, std::abs(snap.density[i] / st.density_at(radius[i]) - 1.0));
  // The store interpolates the structure's table linearly, density_at() monotone-cubically:
  // they differ by ~5e-8 between the 1000 table points.
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(*std::max_element(snap.density.begin(), snap.density.end()), 1.08 * eos->reference_density());
  // Pressures: positive inside (no tension), ~P_c near the centre.
  ASSERT_EQ(snap.pressure.size(), snap.size());
  const auto centre = std::min_element(radius.begin(), radius.end()) - radius.begin();
  EXPECT_NEAR(snap.pressure[centre] / st.pressure_at(radius[centre]), 1.0, 1e-6);
  EXPECT_GT(st.central_pressure, 4.5e9);
}

TEST(InitialConditions, ImpactAngleSetsTheImpactParameterInTheTargetFrame) {
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "out";
  const auto r = run_scenario(source_path("scenarios/impact-ice-1000km.yaml"), out,
                              {"run.max_steps=0", "bodies.target.relax=0", "bodies.target.nodes_across=10",
                               "impact.angle=30 deg", "impact.offset_angle=0", "impact.frame=target",
                               "impact.separation=10 km"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto snap = core::verification::read_snapshot(out / "snapshot_0000.h5");
  ASSERT_EQ(snap.body.size(), snap.size());
  Eigen::Vector3d com[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d vel[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double mass[2] = {0, 0};
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const int b = static_cast<int>(snap.body[i]);
    const Eigen::Vector3d x(snap.position[0][i], snap.position[1][i], snap.position[2][i]);
    const Eigen::Vector3d v(snap.velocity[0][i], snap.velocity[1][i], snap.velocity[2][i]);
    com[b] += snap.mass[i] * x;
    vel[b] += snap.mass[i] * v;
    mass[b] += snap.mass[i];
  }
  for (int b = 0; b < 2; ++b) com[b] /= mass[b], vel[b] /= mass[b];
  // frame: target: the target at rest at the origin; the impactor at d = R_t + R_i + gap along
  // (cos 30, sin 30, 0), moving at -13 km/s along x, so the impact parameter is d sin 30.
  const double d = 1000e3 + 200e3 + 10e3;
  EXPECT_LT(com[0].norm(), 1e-6 * d);
  EXPECT_LT(vel[0].norm(), 1e-9);
  EXPECT_NEAR(com[1].x(), d * std::cos(M_PI / 6), 1e-6 * d);
  EXPECT_NEAR(com[1].y(), d * std::sin(M_PI / 6), 1e-6 * d);
  EXPECT_NEAR(com[1].z(), 0.0, 1e-6 * d);
  EXPECT_NEAR(vel[1].x(), -13e3, 1e-9);
  EXPECT_NEAR(vel[1].y(), 0.0, 1e-9);
}

TEST(InitialConditions, SettlingIsWrittenAndTheBodyStartsAtRest) {
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "out";
  const auto r = run_scenario(source_path("scenarios/verification/settled_target.yaml"), out,
                              {"run.max_steps=0", "bodies.target.nodes_across=8", "bodies.target.relax=0.3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path relax = out / "relax" / "target";
  for (const char* f : {"diagnostics.csv", "manifest.json", "snapshot_0000.h5", "snapshot_0001.h5"})
    EXPECT_TRUE(fs::exists(relax / f)) << f;
  const auto settled = core::verification::read_snapshot(relax / "snapshot_0001.h5");
  EXPECT_NEAR(settled.time, 0.3 / std::sqrt(6.67430e-11 * 917.0 * 1.005), 0.01 * settled.time)
      << "0.3 of the body's gravity time";
  const auto first = core::verification::read_snapshot(out / "snapshot_0000.h5");
  ASSERT_EQ(first.size(), settled.size());
  double v_max = 0, moved = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    v_max = std::max(v_max, std::hypot(first.velocity[0][i], first.velocity[1][i], first.velocity[2][i]));
    moved = std::max(moved, std::abs(first.density[i] - settled.density[i]));
  }
  EXPECT_EQ(v_max, 0.0) << "settled bodies start at rest";
  // The main run starts from the settled state, not from the structure: its densities are
  // the settling run's last ones (same node order).
  EXPECT_EQ(moved, 0.0);
  EXPECT_NE(read_text(out / "run.log").find("body target: settled after"), std::string::npos);
}

TEST(InitialConditions, SettledTargetSitsStillForFiveGravityTimes) {
  // The check users run, at 10 nodes across (~700 nodes): settled for 1 gravity time, then left
  // alone for the scenario's 5. Measured v_rms / v_esc = 5.2e-4 and radius drift 4.2e-4, 20 times
  // inside the thresholds (without the settling: see docs/scenarios.md, "Settling").
  const fs::path out = scratch_dir() / "out";
  const auto r = run_scenario(source_path("scenarios/verification/settled_target.yaml"), out,
                              {"bodies.target.nodes_across=10", "bodies.target.relax=1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = verify_json("settled", out);
  RecordProperty("v_rms_over_v_esc", std::to_string(metric(j, "v_rms_over_v_esc")));
  RecordProperty("radius_drift", std::to_string(metric(j, "radius_drift")));
  EXPECT_TRUE(j.at("passed").get<bool>()) << j.dump(2);
  EXPECT_NEAR(metric(j, "t_over_t_grav"), 5.0, 1e-9);
}

TEST(VerificationLong, SettledTarget16Across) {
  const fs::path out = scratch_dir() / "out";
  const auto r = run_scenario(source_path("scenarios/verification/settled_target.yaml"), out, {});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = verify_json("settled", out);
  RecordProperty("v_rms_over_v_esc", std::to_string(metric(j, "v_rms_over_v_esc")));
  RecordProperty("radius_drift", std::to_string(metric(j, "radius_drift")));
  EXPECT_TRUE(j.at("passed").get<bool>()) << j.dump(2);
}

namespace {

// The largest |e_tot(t) - e_tot(0)| over diagnostics.csv, relative to the initial kinetic energy
// (the impact's energy in the centre-of-momentum frame).
double energy_error_over_impact_energy(const fs::path& out) {
  const auto d = core::verification::read_diagnostics(out / "diagnostics.csv");
  const auto e = d.column("e_tot"), k = d.column("e_kin");
  double worst = 0;
  for (double v : e) worst = std::max(worst, std::abs(v - e.front()));
  return worst / k.front();
}

}  // namespace

TEST(InitialConditions, SeedImpactRunsAtTestResolution) {
  // scenarios/impact-ice-1000km.yaml shrunk: 10 nodes across the target (~740 nodes, an
  // impactor of ~6), a short settling, the first 0.05 t_grav of the impact.
  const fs::path out = scratch_dir() / "out";
  const auto r = run_scenario(source_path("scenarios/impact-ice-1000km.yaml"), out,
                              {"bodies.target.nodes_across=10", "bodies.target.relax=0.25", "run.end_time=0.05 t_grav"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "relax" / "target" / "diagnostics.csv"));
  const std::string log = read_text(out / "run.log");
  EXPECT_NE(log.find("(count matched)"), std::string::npos) << log;
  const double err = energy_error_over_impact_energy(out);
  RecordProperty("energy_error_over_impact_energy", std::to_string(err));
  EXPECT_LT(err, 2e-3);
}

TEST(VerificationLong, SeedImpactAsWritten) {
  // The scenario as written: 16 across (~3,000 nodes), settled for 2 t_grav, 0.25 t_grav of
  // impact at 13 km/s.
  const fs::path out = scratch_dir() / "out";
  const auto r = run_scenario(source_path("scenarios/impact-ice-1000km.yaml"), out, {});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double err = energy_error_over_impact_energy(out);
  RecordProperty("energy_error_over_impact_energy", std::to_string(err));
  EXPECT_LT(err, 2e-3);
}
