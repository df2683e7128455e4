// Individual time steps (run.timesteps: individual; core/runtime/src/time_bins.hpp): with one
// bin they are global steps bit for bit; with many they are deterministic (thread count,
// restart), compute fewer rates, and the limiter wakes a quiet region a shock enters.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "csv.hpp"
#include "snapshot_bytes.hpp"
#include "test_support.hpp"
#include "verify_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {

CommandResult run(const std::string& scenario, const fs::path& out, const std::vector<std::string>& sets,
                  std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"run", source_path(scenario).string(), "--quiet", "--out", out.string()};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args);
}

// One column of diagnostics.csv, by name (the reader of tests/support/csv.hpp).
std::vector<std::string> column(const fs::path& csv, const std::string& name) {
  const Csv table = parse_csv(read_text(csv));
  const std::size_t k = table.column(name);
  EXPECT_LT(k, table.header.size()) << name << " is not a column of " << csv;
  std::vector<std::string> out;
  for (const auto& row : table.rows) out.push_back(k < row.size() ? row[k] : "");
  return out;
}

std::vector<std::string> snapshots(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".h5" && e.path().filename().string().starts_with("snapshot_"))
      out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same_snapshots(const fs::path& a, const fs::path& b) {
  const auto names = snapshots(a);
  ASSERT_GE(names.size(), 2u);
  EXPECT_EQ(names, snapshots(b));
  for (const auto& s : names) {
    const auto da = particle_datasets(a / s), db = particle_datasets(b / s);
    ASSERT_FALSE(da.empty()) << s;
    for (const auto& [name, bytes] : da) {
      ASSERT_TRUE(db.count(name)) << s << " " << name;
      EXPECT_TRUE(bytes == db.at(name)) << s << ": " << name << " differs";
    }
  }
}

nlohmann::json manifest(const fs::path& dir) { return nlohmann::json::parse(read_text(dir / "manifest.json")); }

const char* kSedov = "scenarios/verification/sedov.yaml";
// The Sedov run of `sets` to t = 0.025 in dir/b, then continued from its last checkpoint to the
// end: dir/b must repeat dir/a, the uninterrupted run, byte for byte.
void expect_restart_repeats(const fs::path& dir, const std::vector<std::string>& sets) {
  auto first = sets;
  first.push_back("run.end_time=0.025");
  ASSERT_EQ(run(kSedov, dir / "b", first).exit_code, 0);
  fs::path checkpoint;
  for (const auto& e : fs::directory_iterator(dir / "b"))
    if (e.path().filename().string().starts_with("checkpoint_")) checkpoint = std::max(checkpoint, e.path());
  ASSERT_FALSE(checkpoint.empty()) << "the first leg wrote no checkpoint";
  const CommandResult r = run(kSedov, dir / "b", sets, {"--restart", checkpoint.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_snapshots(dir / "a", dir / "b");
  EXPECT_EQ(read_text(dir / "a" / "diagnostics.csv"), read_text(dir / "b" / "diagnostics.csv"));
}

const char* kQuickstart = "scenarios/quickstart.yaml";

}  // namespace

TEST(IndividualTimesteps, OneBinIsGlobalStepsBitForBit) {
  // dt_max below every particle's vote puts all of them in bin 0 of one-step blocks: the same
  // kicks, drifts and rates in the same order as global steps.
  const fs::path dir = scratch_dir();
  const std::vector<std::string> sets{"timestep.dt_max=1 s", "run.end_time=40 s", "output.snapshot_every=20 s"};
  auto g = sets, i = sets;
  g.push_back("run.timesteps=global");
  i.push_back("run.timesteps=individual");
  ASSERT_EQ(run(kQuickstart, dir / "g", g).exit_code, 0);
  const CommandResult r = run(kQuickstart, dir / "i", i);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_snapshots(dir / "g", dir / "i");
  EXPECT_EQ(column(dir / "g" / "diagnostics.csv", "e_tot"), column(dir / "i" / "diagnostics.csv", "e_tot"));
  EXPECT_EQ(manifest(dir / "i")["timesteps"], "individual");
  EXPECT_NE(read_text(dir / "i" / "resolved.yaml").find("timesteps: individual"), std::string::npos);
  // Every particle's own step is dt_max, the step everyone took: own steps would save nothing.
  const auto bound = manifest(dir / "g")["own_steps_bound"];
  EXPECT_NEAR(bound["fewer_updates"].get<double>(), 1.0, 1e-12) << bound.dump();
  EXPECT_FALSE(manifest(dir / "i").contains("own_steps_bound")) << "a bound for global steps only";
}

TEST(IndividualTimesteps, ManyBinsComputeFewerRatesAndStayIndependentOfThreads) {
  // A Sedov blast spreads the particles over many bins (the ambient gas asks for steps far
  // longer than the run, the blast for very short ones). The run with 1 thread and with 2 gives
  // the same bytes; it computes far fewer particle updates than global steps to the same time;
  // and diagnostics.csv says how many were active and which bins were in use.
  const fs::path dir = scratch_dir();
  const std::vector<std::string> sets{"bodies.gas.nodes_across=16", "run.timesteps=individual"};
  ASSERT_EQ(run(kSedov, dir / "one", sets, {"--threads", "1"}).exit_code, 0);
  ASSERT_EQ(run(kSedov, dir / "two", sets, {"--threads", "2"}).exit_code, 0);
  expect_same_snapshots(dir / "one", dir / "two");
  EXPECT_EQ(read_text(dir / "one" / "diagnostics.csv"), read_text(dir / "two" / "diagnostics.csv"));

  ASSERT_EQ(run(kSedov, dir / "global", {"bodies.gas.nodes_across=16"}).exit_code, 0);
  const auto mi = manifest(dir / "one"), mg = manifest(dir / "global");
  EXPECT_EQ(mg["timesteps"], "global");
  const std::int64_t ui = mi["particle_updates"], ug = mg["particle_updates"];
  EXPECT_LT(ui, ug / 3) << "individual steps computed " << ui << " particle updates, global " << ug;
  // The global run's bound on what own steps could save lies below what the bins did (they
  // round steps down to powers of two and the limiter shortens more), and far below global's.
  const double own = mg["own_steps_bound"]["particle_updates"];
  EXPECT_LT(own, static_cast<double>(ui)) << "bins cannot beat every particle at its own step";
  EXPECT_GT(own, 0.05 * static_cast<double>(ui));
  EXPECT_NEAR(mg["own_steps_bound"]["fewer_updates"].get<double>(), static_cast<double>(ug) / own, 1e-9 * ug / own);
  const auto active = column(dir / "one" / "diagnostics.csv", "active");
  const auto hi = column(dir / "one" / "diagnostics.csv", "bin_max");
  const std::int64_t n = mi["particles"];
  bool some_partial = false;
  for (std::size_t k = 1; k < active.size(); ++k) some_partial |= std::stoll(active[k]) < n;
  EXPECT_TRUE(some_partial) << "some steps must compute a subset";
  EXPECT_GE(std::stoi(hi[1]), 4) << "the blast must start several bins above the ambient gas";
}

TEST(IndividualTimesteps, RestartContinuesBitForBit) {
  // A checkpoint falls at the end of a block, where every particle is synchronised; the
  // continued run repeats the uninterrupted one byte for byte. The Sedov blast at 16^3 spreads
  // its particles over many bins, and the wake-ups of the limiter run in both legs.
  const fs::path dir = scratch_dir();
  const std::vector<std::string> sets{"bodies.gas.nodes_across=16", "run.timesteps=individual", "run.checkpoint_every=20"};
  ASSERT_EQ(run(kSedov, dir / "a", sets).exit_code, 0);
  expect_restart_repeats(dir, sets);
}

TEST(IndividualTimesteps, TheLimiterWakesTheQuietGasASedovBlastEnters) {
  // (Three Sedov runs at 24^3: left out of the sanitizer job, see README; the restart and
  // thread-count tests run the same wake-ups there at 16^3.)
  // The ambient gas (c_s ~ 4e-3) asks for steps far longer than the run, so it starts in bin 0
  // of blocks as long as the output interval, while the blast sits many bins higher. Only the
  // limiter wakes the ambient particles as the shock reaches them.
  //  - bin_limit 2 (the default): the shock radius within 3 % of the similarity solution, like
  //    global steps; energy to 1e-2 (measured 4.2e-3 at 24^3, against 4.7e-4 with global steps:
  //    a pair of particles in different bins exchanges energy at different times);
  //  - bin_limit 0 (neighbours share a bin): the global steps' thresholds (measured 3.2e-4);
  //  - bin_limit 8 (no limiter in effect): the shock runs into gas that does not move
  //    (measured: radius 12 % short, energy drift 0.32).
  const fs::path dir = scratch_dir();
  auto sedov = [&](const std::string& name, int limit, int exit_code) {
    const std::vector<std::string> sets{"bodies.gas.nodes_across=24", "run.timesteps=individual",
                                        "timestep.bin_limit=" + std::to_string(limit)};
    EXPECT_EQ(run(kSedov, dir / name, sets).exit_code, 0);
    return verify_json("sedov", dir / name, exit_code);
  };
  const auto standard = sedov("limit2", 2, -1);
  EXPECT_LT(metric(standard, "shock_radius_rel_error"), 0.03);
  EXPECT_LT(metric(standard, "energy_drift"), 1e-2);
  const auto strict = sedov("limit0", 0, 0);
  EXPECT_LT(metric(strict, "shock_radius_rel_error"), 0.03);
  EXPECT_LT(metric(strict, "energy_drift"), 5e-4);
  const auto loose = sedov("limit8", 8, -1);
  EXPECT_GT(metric(loose, "shock_radius_rel_error"), 0.05) << "without the limiter the quiet gas should miss the shock";
  EXPECT_GT(metric(loose, "energy_drift"), 0.1);
}

TEST(IndividualTimesteps, AsphRestartsBitForBitAndIgnoresTheThreadCount) {
  // hydro.asph with individual steps: the smoothing tensors are evolved fields kicked per bin and
  // replaced by their ideal H after each closing kick of the active particles. The Sedov blast at
  // 16^3: 1 and 2 threads give the same bytes, and a restart continues the run byte for byte.
  const fs::path dir = scratch_dir();
  const std::vector<std::string> sets{"bodies.gas.nodes_across=16", "run.timesteps=individual", "run.checkpoint_every=20",
                                      "physics.hydro.solver=asph", "physics.hydro.nodes_per_h=1.2"};
  ASSERT_EQ(run(kSedov, dir / "a", sets, {"--threads", "1"}).exit_code, 0);
  ASSERT_EQ(run(kSedov, dir / "two", sets, {"--threads", "2"}).exit_code, 0);
  expect_same_snapshots(dir / "a", dir / "two");
  expect_restart_repeats(dir, sets);
  const auto active = column(dir / "a" / "diagnostics.csv", "active");
  const std::int64_t n = manifest(dir / "a")["particles"];
  bool some_partial = false;
  for (std::size_t k = 1; k < active.size(); ++k) some_partial |= std::stoll(active[k]) < n;
  EXPECT_TRUE(some_partial) << "some steps must compute a subset";
}
