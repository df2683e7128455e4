// The cold collapse of a uniform self-gravitating sphere to 0.8 free-fall times
// (scenarios/verification/cold_collapse.yaml; the quickstart before the small impact took its
// place). Checks energy conservation, the collapse against the analytic
// homogeneous solution, and that its outputs open in h5py, h5dump and as XML.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "csv.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Homogeneous pressureless collapse: r/r0 = cos^2(b) with b + sin(b)cos(b) = (pi/2) t/t_ff.
double collapse_ratio(double t_over_tff) {
  double lo = 0, hi = kPi / 2;
  for (int i = 0; i < 200; ++i) {
    const double b = 0.5 * (lo + hi);
    (b + std::sin(b) * std::cos(b) < 0.5 * kPi * t_over_tff ? lo : hi) = b;
  }
  return std::pow(std::cos(0.5 * (lo + hi)), 2);
}

struct CollapseRun {
  fs::path out;
  CommandResult result;
  double wall_seconds = 0;
};

// ctest runs every test in a process of its own, so each test runs the collapse into its
// own folder (about 5 s of CPU each).
const CollapseRun& collapse() {
  static const CollapseRun run = [] {
    CollapseRun r;
    r.out = scratch_dir() / "out";
    const auto t0 = std::chrono::steady_clock::now();
    r.result = run_cli({"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--out", r.out.string(), "--quiet"});
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }();
  return run;
}
}  // namespace

TEST(ColdCollapse, RunsToTheEndInUnderAMinute) {
  const auto& q = collapse();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  EXPECT_LT(q.wall_seconds, 60.0);
  for (const char* f : {"resolved.yaml", "diagnostics.csv", "manifest.json", "snapshots.xmf", "snapshot_0000.h5",
                        "snapshot_0000.xmf", "snapshot_0004.h5"})
    EXPECT_TRUE(fs::exists(q.out / f)) << f;
  EXPECT_FALSE(fs::exists(q.out / "snapshot_0005.h5")) << "snapshots at 0, 0.2, ..., 0.8 t_ff and no more";
  for (const auto& e : fs::directory_iterator(q.out))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "leftover temporary " << e.path();
  const auto manifest = nlohmann::json::parse(read_text(q.out / "manifest.json"));
  EXPECT_EQ(manifest["status"], "finished");
  EXPECT_EQ(manifest["end"]["reason"], "end_time");
}

TEST(ColdCollapse, ConservesTotalEnergyToBetterThan1e3OfThePotentialEnergy) {
  const auto& q = collapse();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  const Csv csv = parse_csv(read_text(q.out / "diagnostics.csv"));
  ASSERT_GT(csv.rows.size(), 10u);
  const std::size_t last = csv.rows.size() - 1;
  const double e0 = csv.value(0, "e_tot"), e1 = csv.value(last, "e_tot");
  const double w0 = csv.value(0, "e_pot");
  ASSERT_LT(w0, 0.0);
  EXPECT_EQ(csv.value(0, "e_kin"), 0.0) << "a cold start";
  const double drift = std::abs(e1 - e0) / std::abs(w0);
  RecordProperty("energy_drift", std::to_string(drift));
  EXPECT_LT(drift, 1e-3);
  // It must actually have collapsed: kinetic energy of the order of the potential's change.
  EXPECT_GT(csv.value(last, "e_kin"), 0.3 * std::abs(w0));
  // t_ff = sqrt(3 pi / (32 G rho)) for rho = 1000 kg/m^3; the run lands on 0.8 t_ff exactly.
  const double t_ff = std::sqrt(3 * kPi / (32 * 6.67430e-11 * 1000.0));
  EXPECT_NEAR(csv.value(last, "time"), 0.8 * t_ff, 1e-9 * t_ff);
  EXPECT_EQ(csv.rows[last][csv.column("limited_by")], "end_time");
}

TEST(ColdCollapse, CollapsesLikeTheAnalyticHomogeneousSphere) {
  const auto& q = collapse();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  // rms radius of the first and last snapshot, read with h5py (Debian's python3-h5py).
  const std::string script =
      "import h5py, numpy as np\n"
      "def rms(f):\n"
      "    h = h5py.File(f, 'r')\n"
      "    x = h['PartType1/Coordinates'][:] - h['Header'].attrs['Shift']\n"
      "    return np.sqrt((x**2).sum(axis=1).mean())\n"
      "print(rms('" + (q.out / "snapshot_0004.h5").string() + "') / rms('" + (q.out / "snapshot_0000.h5").string() + "'))\n";
  const auto r = run_command("/usr/bin/python3 -c " + shell_quote(script));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double ratio = std::stod(r.out), expected = collapse_ratio(0.8);
  RecordProperty("rms_radius_ratio", r.out);
  // Softening and the lattice slow the collapse a little. Measured rms radius ratios at
  // eps = 0.5, 0.25, 0.1 d: 0.548, 0.539, 0.537 against the analytic 0.528 (3.8 %, 2.2 %, 1.6 %;
  // the rest is the lattice). 5 % holds that with margin and is far below the 47 % by which a
  // run that did not collapse (or collapsed at twice the rate) would miss.
  EXPECT_NEAR(ratio, expected, 0.05 * expected) << "analytic " << expected;
  EXPECT_GT(ratio, expected) << "softening can only slow the collapse";
}

TEST(ColdCollapse, SnapshotOpensWithH5pyAndH5dumpAndItsXdmfIsValidXml) {
  const auto& q = collapse();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  const fs::path snap = q.out / "snapshot_0002.h5";
  const auto dump = run_command("h5dump -H " + shell_quote(snap.string()));
  ASSERT_EQ(dump.exit_code, 0) << dump.err;
  for (const char* ds : {"Coordinates", "Velocities", "Masses", "ParticleIDs", "Potentials"})
    EXPECT_NE(dump.out.find(std::string("DATASET \"") + ds + "\""), std::string::npos) << ds;
  EXPECT_EQ(dump.out.find("DATASET \"Densities\""), std::string::npos) << "gravity-only: no density field";
  const std::string script =
      "import h5py\n"
      "f = h5py.File('" + snap.string() + "', 'r')\n"
      "p = f['PartType1']  # N-body particles, as SWIFT writes them\n"
      "n = p['Coordinates'].shape\n"
      "assert n[1] == 3 and n[0] == f['Header'].attrs['NumPart_ThisFile'][1], n\n"
      "print(sorted(p.keys()))\n";
  const auto py = run_command("/usr/bin/python3 -c " + shell_quote(script));
  ASSERT_EQ(py.exit_code, 0) << py.err;
  for (const char* xmf : {"snapshot_0002.xmf", "snapshots.xmf"}) {
    const auto lint = run_command("xmllint --noout " + shell_quote((q.out / xmf).string()));
    EXPECT_EQ(lint.exit_code, 0) << xmf << ": " << lint.err;
  }
  const std::string xmf = read_text(q.out / "snapshot_0002.xmf");
  for (const char* ds : {"Coordinates", "Velocities", "Masses", "Potentials"})
    EXPECT_NE(xmf.find(std::string("/PartType1/") + ds), std::string::npos) << ds;
  EXPECT_EQ(xmf.find("Densities"), std::string::npos);
}

TEST(ColdCollapse, YtLoadsASnapshotWithEveryParticleAndItsUnits) {
  if (run_command("/usr/bin/python3 -c 'import yt'").exit_code != 0)
    GTEST_SKIP() << "Debian's python3-yt is not installed (.ci/install-deps installs it)";
  const auto& q = collapse();
  ASSERT_EQ(q.result.exit_code, 0) << q.result.err;
  const fs::path snap = q.out / "snapshot_0004.h5";
  const std::string script =
      "import yt, h5py\n"
      "yt.set_log_level(50)\n"
      "ds = yt.load('" + snap.string() + "')\n"
      "ad = ds.all_data()\n"
      "n = h5py.File('" + snap.string() + "', 'r')['Header'].attrs['NumPart_ThisFile'][1]\n"
      "m = ad['PartType1', 'Mass']  # yt 4.1's SWIFT reader names the Masses dataset so\n"
      "assert len(m) == n, (len(m), n)\n"
      "print(float(m.sum().to('kg')), str(ad['PartType1', 'Coordinates'].units))\n";
  const auto r = run_command("/usr/bin/python3 -c " + shell_quote(script));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Total mass of the collapsing sphere: 1000 kg/m^3 * 4/3 pi (1000 km)^3.
  const double mass = std::stod(r.out.substr(0, r.out.find(' ')));
  EXPECT_NEAR(mass, 1000.0 * 4.0 / 3.0 * kPi * 1e18, 1e-9 * 4.19e21) << r.out;
}
