// The quickstart is a real run: a small impact (a 150 km ice impactor on a 500 km ice moon at
// 3 km/s, hydrostatic bodies on hexagonal close packings, node masses matched, centre-of-momentum
// frame). Checks that it finishes in under a minute with every output, that the set-up is the
// one the scenario describes (touching bodies, matched node masses, zero total momentum), and
// that it conserves energy and momentum through the impact.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>

#include "csv.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {

struct QuickstartRun {
  fs::path out;
  CommandResult result;
  double wall_seconds = 0;
};

// ctest runs every test in a process of its own: the tests share one run of the quickstart
// (test_support.hpp: shared_cli_run), made by whichever test comes first.
const QuickstartRun& quickstart() {
  static const QuickstartRun run = [] {
    QuickstartRun r;
    r.out = shared_run_dir("quickstart");
    const SharedRun shared = shared_cli_run(
        "quickstart", {"run", source_path("scenarios/quickstart.yaml").string(), "--out", r.out.string(), "--quiet",
                       "--threads", "1"});  // ctest runs two tests at once on 2 cores
    r.result = shared.result;
    r.wall_seconds = shared.wall_seconds;
    return r;
  }();
  return run;
}

}  // namespace

TEST(Quickstart, RunsToTheEndWithEveryOutput) {
  const auto& q = quickstart();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  RecordProperty("wall_seconds", std::to_string(q.wall_seconds));
  // 12.4 s on 1 thread alone, 8.5 s on 2 (docs/benchmarks.md); ctest runs another test beside it,
  // and a sanitizer build is several times slower.
#if defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(q.wall_seconds, 600.0);
#else
  EXPECT_LT(q.wall_seconds, 90.0);
#endif
  for (const char* f : {"resolved.yaml", "diagnostics.csv", "manifest.json", "run.log", "snapshots.xmf",
                        "snapshot_0000.h5", "snapshot_0005.h5"})
    EXPECT_TRUE(fs::exists(q.out / f)) << f;
  EXPECT_FALSE(fs::exists(q.out / "snapshot_0006.h5")) << "snapshots at 0, 0.1, ..., 0.5 t_grav and no more";
  const auto manifest = nlohmann::json::parse(read_text(q.out / "manifest.json"));
  EXPECT_EQ(manifest["status"], "finished");
  EXPECT_EQ(manifest["end"]["reason"], "end_time");
  // Every component's approximations are named, the EOS and the analysis passes' too: an
  // approximation that changes results must be visible in the manifest.
  const std::string approximations = manifest["approximations"].dump();
  for (const char* part : {"gravity.octree: ", "eos.tillotson (material ice): preset ice", "(no tension)",
                           "analysis.bound-mass: "})
    EXPECT_NE(approximations.find(part), std::string::npos) << part << " in " << approximations;
  // The manifest records what the initial conditions made: nodes, node masses, the match.
  ASSERT_EQ(manifest["bodies"].size(), 2u);
  EXPECT_EQ(manifest["bodies"][0]["name"], "target");
  EXPECT_EQ(manifest["bodies"][0]["placer"], "hcp");
  EXPECT_EQ(manifest["bodies"][0]["hydrostatic"], "exact");
  EXPECT_GT(manifest["bodies"][0]["central_pressure"].get<double>(), 2.5e7);  // 2 pi/3 G rho^2 R^2 = 29 MPa
  const double ratio = manifest["impact"]["node_mass_ratio"].get<double>();
  EXPECT_NEAR(ratio, manifest["bodies"][1]["node_mass"].get<double>() / manifest["bodies"][0]["node_mass"].get<double>(),
              1e-12 * ratio);
  EXPECT_EQ(manifest["impact"]["count_matched"], true);
  EXPECT_EQ(manifest["particles"].get<std::size_t>(),
            manifest["bodies"][0]["nodes"].get<std::size_t>() + manifest["bodies"][1]["nodes"].get<std::size_t>());
}

TEST(Quickstart, ResolvedScenarioLoadsBackToItself) {
  // resolved.yaml of an impact leaves out what the impact block sets (positions, velocities)
  // and the matched impactor count, so it validates and resolves to the same text.
  const auto& q = quickstart();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  const auto check = run_cli({"check", (q.out / "resolved.yaml").string(), "--json"});
  ASSERT_EQ(check.exit_code, 0) << check.out << check.err;
  const auto j = nlohmann::json::parse(check.out);
  EXPECT_EQ(j.at("resolved").get<std::string>(), read_text(q.out / "resolved.yaml"));
}

TEST(Quickstart, LogsTheMatchedNodeMassAndHydrostaticBodies) {
  const auto& q = quickstart();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  const std::string log = read_text(q.out / "run.log");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(node-mass ratio ([0-9.]+) \(count matched\))"))) << log;
  const double ratio = std::stod(m[1]);
  // An HCP impactor of ~80 nodes: the placer's count comes within about one node of the wish.
  EXPECT_NEAR(ratio, 1.0, 0.03);
  EXPECT_NE(log.find("tabulated density profile"), std::string::npos) << "hydrostatic bodies are remapped";
}

TEST(Quickstart, StartsTouchingInTheCentreOfMomentumFrame) {
  const auto& q = quickstart();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  // The first snapshot, read with h5py: per body, the centre of mass, the largest radius, and
  // the momentum of the whole system.
  const std::string script =
      "import h5py, numpy as np\n"
      "h = h5py.File('" + (q.out / "snapshot_0000.h5").string() + "', 'r')\n"
      "p = h['PartType0']\n"
      "x = p['Coordinates'][:] - h['Header'].attrs['Shift']\n"
      "v = p['Velocities'][:]; m = p['Masses'][:]; b = p['BodyIDs'][:]\n"
      "c = [np.average(x[b == k], axis=0, weights=m[b == k]) for k in (0, 1)]\n"
      "r = [np.sqrt(((x[b == k] - c[k])**2).sum(axis=1)).max() for k in (0, 1)]\n"
      "gap = np.sqrt(((x[b == 0][:, None, :] - x[b == 1][None, :, :])**2).sum(axis=2)).min()\n"
      "P = (m[:, None] * v).sum(axis=0); scale = (m * np.sqrt((v**2).sum(axis=1))).sum()\n"
      "d = c[1] - c[0]\n"
      "print(np.linalg.norm(d), r[0], r[1], gap, np.linalg.norm(P) / scale, np.degrees(np.arctan2(d[2], d[0])),\n"
      "      np.linalg.norm(np.average(x, axis=0, weights=m)))\n";
  const auto r = run_command("/usr/bin/python3 -c " + shell_quote(script));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  double distance = 0, r_target = 0, r_impactor = 0, gap = 0, momentum = 0, tilt = 0, com = 0;
  in >> distance >> r_target >> r_impactor >> gap >> momentum >> tilt >> com;
  // Centres R_t + R_i = 650 km apart (surfaces touching); the nodes reach within a node spacing
  // of the surface, so the nearest pair across the contact is less than two spacings apart
  // (target spacing 62.5 km).
  EXPECT_NEAR(distance, 650e3, 1.0);
  EXPECT_LT(r_target, 500e3);
  EXPECT_LT(r_impactor, 150e3);
  EXPECT_GT(gap, 0.0);
  EXPECT_LT(gap, 2 * 62.5e3);
  EXPECT_NEAR(tilt, 3.0, 1e-6) << "impact.offset_angle: 3 degrees out of the x-y plane";
  EXPECT_LT(momentum, 1e-12) << "centre-of-momentum frame";
  EXPECT_LT(com, 1.0) << "the centre of mass at the origin [m]";
}

TEST(Quickstart, ConservesEnergyAndMomentumThroughTheImpact) {
  const auto& q = quickstart();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  const Csv csv = parse_csv(read_text(q.out / "diagnostics.csv"));
  ASSERT_GT(csv.rows.size(), 50u);
  const std::size_t last = csv.rows.size() - 1;
  const double e0 = csv.value(0, "e_tot"), k0 = csv.value(0, "e_kin"), w0 = csv.value(0, "e_pot");
  ASSERT_GT(k0, 0.0);
  ASSERT_LT(w0, 0.0);
  double drift = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) drift = std::max(drift, std::abs(csv.value(i, "e_tot") - e0));
  drift /= k0;
  RecordProperty("energy_drift_over_impact_energy", std::to_string(drift));
  // Energy is exchanged between kinetic, internal and potential energy through the shock; the
  // total is kept to the accuracy of the leapfrog and the tree. Measured 1.1e-4 of the impact's
  // kinetic energy (5 km/s: the same); 2e-3 catches a viscous heating term of the wrong sign (which
  // doubles the error to the order of E_kin itself) or a dropped du/dt.
  EXPECT_LT(drift, 2e-3);
  EXPECT_GT(csv.value(last, "e_int"), 0.1 * k0) << "the impact must heat the bodies (shock heating)";
  double dp = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i)
    dp = std::max(dp, std::hypot(csv.value(i, "px") - csv.value(0, "px"), csv.value(i, "py") - csv.value(0, "py"),
                                 csv.value(i, "pz") - csv.value(0, "pz")));
  // Against the impactor's momentum m_i v = 917 kg/m^3 4/3 pi (150 km)^3 x 3 km/s = 3.9e22 kg m/s.
  // The octree's forces are not exactly antisymmetric, so momentum changes by about the force
  // error times the impulse: measured 2e-5 of it; 1e-3 catches a one-sided force.
  const double impactor_momentum = 917.0 * 4.0 / 3.0 * 3.14159265358979 * std::pow(150e3, 3) * 3e3;
  RecordProperty("momentum_change_over_impactor_momentum", std::to_string(dp / impactor_momentum));
  EXPECT_LT(dp, 1e-3 * impactor_momentum);
}

TEST(Quickstart, AnalyzePrintsTheBoundFractionOfItsLastSnapshotAsJson) {
  const auto& q = quickstart();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  const auto r = run_cli({"analyze", (q.out / "snapshot_0005.h5").string(), "--pass", "bound-mass", "--json",
                          "--threads", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto got = nlohmann::json::parse(r.out);
  for (const char* key : {"bound_mass", "bound_fraction", "bound_fraction_of_target"})
    ASSERT_TRUE(got.contains(key) && got[key].is_number()) << key << "\n" << r.out;
  // 150 km at 3 km/s (8 escape speeds) on a 500 km moon: most of the mass stays (0.868).
  const double f = got["bound_fraction"].get<double>();
  EXPECT_GT(f, 0.75);
  EXPECT_LT(f, 0.95);
  const auto manifest = nlohmann::json::parse(read_text(q.out / "manifest.json"));
  const double total = manifest["bodies"][0]["mass"].get<double>() + manifest["bodies"][1]["mass"].get<double>();
  EXPECT_NEAR(got["bound_mass"].get<double>(), f * total, 1e-9 * total);
  // The run measured the same state at its end (one node is 3e-4 of the mass; the snapshot's
  // positions carry a shift, so a marginal node may read differently).
  const auto run_record = nlohmann::json::parse(read_text(q.out / "analysis" / "bound-mass.json"))["records"].back();
  EXPECT_NEAR(f, run_record["bound_fraction"].get<double>(), 1e-3);
}
