// `ejecta sweep`: one scenario run over a grid of settings, a value, its cost and its errors
// tabulated per run, the Pareto-optimal settings marked, and for one key the value's threshold
// crossing interpolated (core/cli/src/sweep_command.cpp, sweep_grid.hpp, sweep_pareto.hpp,
// sweep_runs.cpp, sweep_output.cpp). The runs here use the test plugin's `test-count` pass
// (tests/plugins/good), whose `particles` value is the node count, on a 10 km gravity-only rock of
// 3 steps: varying nodes_across gives values known in advance, so the table, the crossing and
// the errors against a reference run can be checked exactly. Also: a 2 x 2 grid with a reference
// run outside it and inside it (cost columns, error 0 for the reference, the Pareto column
// against a brute-force front), the Pareto and grid logic as pure functions, a run that fails at
// run time (recorded, the sweep goes on, exit 1), bad input (the loader's located error or the
// command line's, exit 2, nothing written), values with units shown in the unit written, keys
// that are not numbers (placed by index), a verification problem's metrics (a tiny Sedov blast),
// and the plots.
//
// Every command runs from the source folder with EJECTA_PLUGIN_PATH emptied (as test_cli.cpp);
// each run is a child process of 3 steps on one thread (well under a second each).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <fstream>
#include <string>
#include <vector>

#include "sweep_grid.hpp"
#include "sweep_pareto.hpp"
#include "csv.hpp"
#include "ejecta/sdk/error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using ejecta::test::CommandResult;
using ejecta::test::parse_csv;
using ejecta::test::read_text;
using ejecta::test::run_command;
using ejecta::test::scratch_dir;
using ejecta::test::shell_quote;
using ejecta::test::show;

namespace {

CommandResult ejecta(const std::vector<std::string>& args, const std::string& env = "") {
  return ejecta::test::run_cli_in_source(args, env);
}

// A 10 km rock, self-gravity by direct sum, a constant 1 s step (test-constant), 3 steps, no
// snapshots but the first and last; no analysis section: the sweep adds test-count.
fs::path write_rock(const fs::path& dir) {
  const fs::path file = dir / "rock.yaml";
  std::ofstream(file) << "schema_version: 1\n"
                         "plugin_paths: [" << EJECTA_TEST_PLUGIN_DIR << "/test-good]\n"
                         "bodies:\n"
                         "  rock: {radius: 10 km, density: 3000 kg/m^3, placer: grid, nodes_across: 4}\n"
                         "physics:\n"
                         "  gravity: {solver: direct, softening_factor: 0.5}\n"
                         "timestep:\n"
                         "  test-constant: {dt: 1 s}\n"
                         "run: {end_time: 100 s, max_steps: 3}\n"
                         "output: {snapshot_every: ~}\n";
  return file;
}

int manifest_particles(const fs::path& run_dir) {
  return json::parse(read_text(run_dir / "manifest.json")).at("particles").get<int>();
}

bool has_matplotlib() { return std::system("/usr/bin/python3 -I -c 'import matplotlib' >/dev/null 2>&1") == 0; }

TEST(Sweep, TabulatesAValueOverAKeyAndInterpolatesTheCrossing) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = write_rock(dir), out = dir / "out";

  // The node counts of 4, 6 and 8 across (the grid placer's lattice points inside the sphere),
  // from a first sweep; the crossing threshold is then put a quarter of the way from the
  // second count to the third, so the crossing is at nodes_across = 6 + 0.25 x 2 = 6.5.
  const CommandResult first = ejecta({"sweep", scenario.string(), "--vary", "bodies.rock.nodes_across=4,6,8",
                                      "--value", "test-count.particles", "--threads", "1", "--no-plot", "--out",
                                      (dir / "first").string()});
  ASSERT_EQ(first.exit_code, 0) << show(first);
  int p[3];
  for (int k = 0; k < 3; ++k) p[k] = manifest_particles(dir / "first" / ("run_0" + std::to_string(k)));
  EXPECT_EQ(p[0], 32);  // 4 across: the 4 x 4 x 4 lattice points within R
  EXPECT_LT(p[0], p[1]);
  EXPECT_LT(p[1], p[2]);
  // No crossing at the default threshold 0.5: every count is above it.
  EXPECT_NE(first.out.find("test-count.particles stays above 0.5 over bodies.rock.nodes_across = 4 to 8"),
            std::string::npos)
      << show(first);
  // One progress line per run on stderr.
  EXPECT_NE(first.err.find("/3] bodies.rock.nodes_across = 8: particles = " + std::to_string(p[2]) + " ("),
            std::string::npos)
      << show(first);

  const double threshold = p[1] + 0.25 * (p[2] - p[1]);
  const CommandResult r =
      ejecta({"sweep", scenario.string(), "--vary", "bodies.rock.nodes_across=8,4,6", "--value",
              "test-count.particles", "--threshold", std::to_string(threshold), "--threads", "1", "--jobs", "2",
              "--no-plot", "--quiet", "--json", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_EQ(r.err.find("[1/3]"), std::string::npos) << "--quiet: no progress lines\n" << show(r);

  // The runs, in the order given: run_00 is nodes_across 8.
  for (const char* f : {"sweep.csv", "sweep.md", "sweep.json", "run_00.log", "run_01.log", "run_02.log"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "sweep.png"));  // --no-plot
  EXPECT_EQ(manifest_particles(out / "run_00"), p[2]);
  EXPECT_EQ(manifest_particles(out / "run_01"), p[0]);
  // The pass was added (the scenario has no analysis section), and the run got the sweep's value.
  const std::string resolved = read_text(out / "run_00" / "resolved.yaml");
  EXPECT_NE(resolved.find("test-count"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("nodes_across: 8"), std::string::npos) << resolved;

  const auto csv = parse_csv(read_text(out / "sweep.csv"));
  ASSERT_EQ(csv.rows.size(), 3u);
  for (const char* c : {"run", "bodies.rock.nodes_across", "bodies.rock.nodes_across_si", "particles", "steps",
                        "wall_s", "status"})
    EXPECT_NE(csv.column(c), static_cast<std::size_t>(-1)) << c;
  const double across[] = {8, 4, 6}, particles[] = {double(p[2]), double(p[0]), double(p[1])};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(csv.value(i, "run"), double(i));
    EXPECT_EQ(csv.value(i, "bodies.rock.nodes_across_si"), across[i]);
    EXPECT_EQ(csv.value(i, "particles"), particles[i]);
    EXPECT_EQ(csv.value(i, "steps"), 3.0);
    EXPECT_GT(csv.value(i, "wall_s"), 0.0);
    EXPECT_EQ(csv.rows[i][csv.column("status")], "ok");
  }

  // The crossing, sorted by the key: between 6 and 8, rising.
  const json j = json::parse(r.out);  // --json: sweep.json on stdout
  EXPECT_EQ(j, json::parse(read_text(out / "sweep.json")));
  EXPECT_NEAR(j.at("crossing").at("value").get<double>(), 6.5, 1e-12) << j.dump(2);
  EXPECT_EQ(j.at("crossing").at("between"), json::array({6.0, 8.0}));
  EXPECT_EQ(j.at("crossing").at("direction"), "rising");
  EXPECT_EQ(j.at("runs").size(), 3u);
  EXPECT_EQ(j.at("runs")[0].at("particles"), p[2]);
  const std::string md = read_text(out / "sweep.md");
  EXPECT_NE(md.find("at bodies.rock.nodes_across = 6.5 (between 6 and 8), from below to above"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| run_02 | 6 |"), std::string::npos) << md;
}

TEST(Sweep, ValuesWithUnitsAreShownInTheUnitWritten) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = dir / "impact.yaml", out = dir / "out";
  std::ofstream(scenario) << "schema_version: 1\n"
                             "plugin_paths: [" << EJECTA_TEST_PLUGIN_DIR << "/test-good]\n"
                             "bodies:\n"
                             "  target: {radius: 100 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}\n"
                             "  impactor: {radius: 50 km, density: 1000 kg/m^3, placer: random}\n"
                             "impact: {target: target, impactor: impactor, speed: 3 km/s}\n"
                             "physics:\n"
                             "  gravity: {solver: direct, softening_factor: 0.5}\n"
                             "timestep:\n"
                             "  test-constant: {dt: 1 s}\n"
                             "run: {end_time: 100 s, max_steps: 2}\n"
                             "analysis:\n"
                             "  test-count: {at: end}\n";
  const CommandResult r = ejecta({"sweep", scenario.string(), "--vary", "impact.speed=1km/s, 2.5 km/s,4km/s",
                                  "--value", "test-count.step", "--threshold", "3", "--threads", "1", "--no-plot",
                                  "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  // The SI column holds the resolved speeds; the sentence uses km/s (steps: 2 < 3 everywhere).
  const auto csv = parse_csv(read_text(out / "sweep.csv"));
  ASSERT_EQ(csv.rows.size(), 3u);
  EXPECT_EQ(csv.value(0, "impact.speed_si"), 1000.0);
  EXPECT_EQ(csv.value(1, "impact.speed_si"), 2500.0);
  EXPECT_EQ(csv.value(2, "impact.speed_si"), 4000.0);
  EXPECT_EQ(csv.rows[1][csv.column("impact.speed")], "2.5 km/s");
  EXPECT_EQ(csv.value(2, "step"), 2.0);
  EXPECT_NE(r.out.find("test-count.step stays below 3 over impact.speed = 1 to 4 km/s"), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("] impact.speed = 2.5 km/s: step = 2 ("), std::string::npos) << show(r);

  // Values in different units: shown in SI, with the unit of the dimension.
  const CommandResult si = ejecta({"sweep", scenario.string(), "--vary", "impact.speed=1000 m/s,4km/s", "--value",
                                   "test-count.step", "--threshold", "1", "--threads", "1", "--no-plot", "--quiet",
                                   "--out", (dir / "si").string()});
  ASSERT_EQ(si.exit_code, 0) << show(si);
  EXPECT_NE(si.out.find("stays above 1 over impact.speed = 1000 to 4000 m s^-1"), std::string::npos) << show(si);
}

TEST(Sweep, KeysThatAreNotNumbersArePlacedByIndex) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = write_rock(dir), out = dir / "out";
  // grid and hcp place different node counts in the same sphere (32 and 48, 4 across).
  const CommandResult r = ejecta({"sweep", scenario.string(), "--vary", "bodies.rock.placer=grid,hcp", "--value",
                                  "test-count.particles", "--threshold", "36", "--threads", "1", "--no-plot",
                                  "--quiet", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_NE(r.out.find("crosses 36 between run_00 (bodies.rock.placer = grid) and run_01 (bodies.rock.placer = hcp), "
                       "from below to above; bodies.rock.placer is not a number, so the runs are placed by index "
                       "(crossing at index 0.25)"),
            std::string::npos)
      << show(r);
  const auto csv = parse_csv(read_text(out / "sweep.csv"));
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.rows[0][csv.column("bodies.rock.placer_si")], "");
  EXPECT_EQ(csv.value(0, "particles"), 32.0);
  EXPECT_EQ(csv.value(1, "particles"), 48.0);
  EXPECT_TRUE(json::parse(read_text(out / "sweep.json")).at("by_index").get<bool>());
}

TEST(Sweep, AFailedRunIsRecordedAndTheSweepGoesOn) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = write_rock(dir), out = dir / "out";
  // A step of 1e-20 s is below dt_min_fraction x end_time: that run stops at step 0 (exit 1).
  const CommandResult r = ejecta({"sweep", scenario.string(), "--vary", "timestep.test-constant.dt=1 s,1e-20 s,2 s",
                                  "--value", "test-count.particles", "--threads", "1", "--no-plot", "--out",
                                  out.string()});
  EXPECT_EQ(r.exit_code, 1) << show(r);
  EXPECT_NE(r.err.find("timestep.test-constant.dt = 1e-20 s: failed: exit 1"), std::string::npos) << show(r);
  EXPECT_NE(r.out.find("1 of 3 runs failed"), std::string::npos) << show(r);
  const auto csv = parse_csv(read_text(out / "sweep.csv"));
  ASSERT_EQ(csv.rows.size(), 3u);
  EXPECT_EQ(csv.rows[0][csv.column("status")], "ok");
  EXPECT_EQ(csv.rows[2][csv.column("status")], "ok");
  // (The status cell is quoted when the reason holds commas, which this little CSV reader splits.)
  EXPECT_NE(csv.rows[1][csv.column("status")].find("failed: exit 1"), std::string::npos);
  EXPECT_EQ(csv.rows[1][csv.column("particles")], "");
  EXPECT_NE(read_text(out / "run_01.log").find("below timestep.dt_min_fraction"), std::string::npos);
  const json j = json::parse(read_text(out / "sweep.json"));
  const std::string failed = j.at("runs")[1].at("status");
  EXPECT_EQ(failed.rfind("failed: exit 1", 0), 0u) << failed;
  EXPECT_NE(failed.find("below timestep.dt_min_fraction"), std::string::npos) << failed;  // the log's last line
  EXPECT_NE(failed.find((out / "run_01.log").string()), std::string::npos) << failed;
  EXPECT_TRUE(j.at("runs")[1].at("particles").is_null());
  EXPECT_EQ(j.at("runs")[1].at("exit_code"), 1);
  EXPECT_EQ(j.at("runs")[2].at("particles"), 32);
  EXPECT_TRUE(j.at("crossing").at("value").is_null());
}

TEST(Sweep, BadInputIsReportedBeforeAnythingRuns) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = write_rock(dir), out = dir / "out";
  auto sweep = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"sweep", scenario.string(), "--threads", "1", "--no-plot", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return ejecta(args);
  };

  // An unknown key: the loader's error, naming the override.
  CommandResult r = sweep({"--vary", "no.such.key=1,2", "--value", "test-count.particles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--set no.such.key=1: error: unknown key 'no' in the scenario"), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("1 error; nothing was run."), std::string::npos) << "reported once, not per value\n" << show(r);
  EXPECT_FALSE(fs::exists(out)) << show(r);

  // A bad value among good ones.
  r = sweep({"--vary", "bodies.rock.nodes_across=4,many", "--value", "test-count.particles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("bodies.rock.nodes_across=many: error: bodies.rock.nodes_across: expected a whole number"),
            std::string::npos)
      << show(r);
  EXPECT_FALSE(fs::exists(out));

  // A value the pass does not report, and a pass that does not exist.
  r = sweep({"--vary", "bodies.rock.nodes_across=4,6", "--value", "test-count.partcles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("did you mean 'particles'?"), std::string::npos) << show(r);
  r = sweep({"--vary", "bodies.rock.nodes_across=4,6", "--value", "test-cont.particles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--value test-cont.particles: unknown analysis pass 'test-cont'; did you mean 'test-count'?"),
            std::string::npos)
      << show(r);
  EXPECT_FALSE(fs::exists(out));

  // A key varied twice, a malformed --vary or --value.
  r = sweep({"--vary", "bodies.rock.nodes_across=4,6", "--vary", "bodies.rock.nodes_across=8", "--value",
             "test-count.particles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("command line: --vary bodies.rock.nodes_across is given twice: vary each key once"),
            std::string::npos)
      << show(r);
  r = sweep({"--vary", "bodies.rock.nodes_across", "--value", "test-count.particles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("expected KEY=V1,V2,..."), std::string::npos) << show(r);
  r = sweep({"--vary", "bodies.rock.nodes_across=4,,6", "--value", "test-count.particles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("an empty value"), std::string::npos) << show(r);
  r = sweep({"--vary", "bodies.rock.nodes_across=4,6", "--value", "particles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("expected PASS.VALUE"), std::string::npos) << show(r);
  EXPECT_FALSE(fs::exists(out));

  // --reference: a key that is not varied (with the did-you-mean), named twice, or not KEY=V.
  const std::vector<std::string> grid{"--vary", "bodies.rock.nodes_across=4,6", "--vary", "run.max_steps=2,3",
                                      "--value", "test-count.particles"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = grid;
    args.insert(args.end(), extra.begin(), extra.end());
    return sweep(args);
  };
  r = with({"--reference", "bodies.rock.nodes_acros=8"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("command line: --reference bodies.rock.nodes_acros=8: unknown varied key "
                       "'bodies.rock.nodes_acros'; did you mean 'bodies.rock.nodes_across'?"),
            std::string::npos)
      << show(r);
  r = with({"--reference", "physics.gravity.softening_factor=1"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("the reference run differs from the grid only in keys that are varied"), std::string::npos)
      << show(r);
  r = with({"--reference", "bodies.rock.nodes_across=8,run.max_steps=3", "--reference", "run.max_steps=4"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--reference names run.max_steps twice (3 and 4)"), std::string::npos) << show(r);
  r = with({"--reference", "bodies.rock.nodes_across=8,10"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("'10' is not KEY=V (the reference run has one value per key)"), std::string::npos) << show(r);
  // A bad value for the reference: the loader's located error, like any variant's.
  r = with({"--reference", "bodies.rock.nodes_across=lots"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("bodies.rock.nodes_across=lots: error: bodies.rock.nodes_across: expected a whole number"),
            std::string::npos)
      << show(r);
  // --verify, --error, --cost and verify.METRIC values.
  r = with({"--verify", "sedv"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--verify sedv: unknown verification problem 'sedv'; did you mean 'sedov'?"), std::string::npos)
      << show(r);
  r = with({"--error", "reference"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--error reference: the error against a reference run needs --reference"), std::string::npos)
      << show(r);
  r = with({"--error", "energy_drfit"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("unknown error measure 'energy_drfit'; did you mean 'energy_drift'?"), std::string::npos)
      << show(r);
  r = with({"--cost", "cpus"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--cost cpus: unknown cost 'cpus'; did you mean 'cpu'?"), std::string::npos) << show(r);
  r = sweep({"--vary", "bodies.rock.nodes_across=4,6", "--value", "verify.density_l1"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("verify.METRIC needs --verify PROBLEM"), std::string::npos) << show(r);
  r = sweep({"--vary", "bodies.rock.nodes_across=4,6", "--verify", "sedov", "--value", "verify.density_l2"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("unknown metric of verify sedov 'density_l2'; did you mean 'density_l1'?"), std::string::npos)
      << show(r);
  // An unknown key in a grid: reported once, though every grid point has it.
  r = sweep({"--vary", "bodies.rock.nodes_across=4,6", "--vary", "no.such.key=1,2", "--value", "test-count.particles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("1 error; nothing was run."), std::string::npos) << show(r);
  EXPECT_FALSE(fs::exists(out)) << show(r);
}

// The front by brute force over the table's rows: row i is optimal when no other rated row is
// at most as costly and as wrong, and strictly better in one.
std::vector<bool> brute_force_front(const std::vector<double>& cost, const std::vector<double>& error) {
  std::vector<bool> out(cost.size(), true);
  for (std::size_t i = 0; i < cost.size(); ++i)
    for (std::size_t j = 0; j < cost.size(); ++j)
      if (j != i && cost[j] <= cost[i] && error[j] <= error[i] && (cost[j] < cost[i] || error[j] < error[i]))
        out[i] = false;
  return out;
}

TEST(Sweep, AGridOfTwoKeysWithAReferenceRun) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = write_rock(dir), out = dir / "out";
  // 2 x 2: nodes_across 4, 6 (32 and p6 nodes) x the step 1 s, 2 s; the reference, 8 across at
  // the scenario's own step (1 s), is no grid point: it runs too, first, into run_ref/.
  const CommandResult r = ejecta({"sweep", scenario.string(), "--vary", "bodies.rock.nodes_across=4,6", "--vary",
                                  "timestep.test-constant.dt=1 s,2 s", "--reference", "bodies.rock.nodes_across=8",
                                  "--value", "test-count.particles", "--threads", "1", "--jobs", "2", "--no-plot",
                                  "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const int p4 = manifest_particles(out / "run_00"), p6 = manifest_particles(out / "run_02"),
            p8 = manifest_particles(out / "run_ref");
  EXPECT_EQ(p4, 32);
  EXPECT_LT(p6, p8);
  // The first key varies slowest: run_01 is 4 across with a step of 2 s.
  const std::string resolved = read_text(out / "run_01" / "resolved.yaml");
  EXPECT_NE(resolved.find("nodes_across: 4"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("dt: 2"), std::string::npos) << resolved;

  const auto csv = parse_csv(read_text(out / "sweep.csv"));
  ASSERT_EQ(csv.rows.size(), 5u) << read_text(out / "sweep.csv");  // 4 grid points + the reference
  for (const char* c : {"run", "bodies.rock.nodes_across", "bodies.rock.nodes_across_si", "timestep.test-constant.dt",
                        "timestep.test-constant.dt_si", "particles", "reference", "reference_error", "energy_drift",
                        "error", "pareto", "steps", "wall_s", "cpu_s", "max_rss_mib", "status"})
    EXPECT_NE(csv.column(c), static_cast<std::size_t>(-1)) << c;
  EXPECT_EQ(csv.rows[4][csv.column("run")], "ref");
  EXPECT_EQ(csv.rows[4][csv.column("bodies.rock.nodes_across")], "8");
  EXPECT_EQ(csv.value(1, "timestep.test-constant.dt_si"), 2.0);
  std::vector<double> cost, error;
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(csv.rows[i][csv.column("status")], "ok") << i;
    EXPECT_EQ(csv.value(i, "steps"), 3.0) << i;
    EXPECT_GT(csv.value(i, "wall_s"), 0.0) << i;
    EXPECT_GT(csv.value(i, "cpu_s"), 0.0) << i;
    EXPECT_GT(csv.value(i, "max_rss_mib"), 1.0) << i;  // a process of this program: megabytes
    EXPECT_GE(csv.value(i, "energy_drift"), 0.0) << i;
    EXPECT_EQ(csv.value(i, "reference"), i == 4 ? 1.0 : 0.0) << i;
    // The error is against the reference's node count; the Pareto error defaults to it.
    const double expected = i == 4 ? 0.0 : i < 2 ? p8 - p4 : p8 - p6;
    EXPECT_EQ(csv.value(i, "reference_error"), expected) << i;
    EXPECT_EQ(csv.value(i, "error"), expected) << i;
    if (i < 4) {
      cost.push_back(csv.value(i, "cpu_s"));
      error.push_back(csv.value(i, "error"));
    }
  }
  EXPECT_EQ(csv.rows[4][csv.column("pareto")], "");  // the reference is not rated
  // The Pareto column is the front of the rows as written (CPU time against the error).
  const auto front = brute_force_front(cost, error);
  std::size_t optimal = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(csv.value(i, "pareto"), front[i] ? 1.0 : 0.0) << i;
    optimal += front[i];
  }
  EXPECT_GE(optimal, 1u);

  const json j = json::parse(read_text(out / "sweep.json"));
  EXPECT_EQ(j.at("keys").size(), 2u);
  EXPECT_EQ(j.at("reference").at("run"), "run_ref");
  EXPECT_EQ(j.at("reference").at("in_grid"), false);
  EXPECT_EQ(j.at("reference").at("value"), p8);
  EXPECT_EQ(j.at("error"), "reference_error");
  EXPECT_EQ(j.at("cost"), "cpu_s");
  EXPECT_EQ(j.at("pareto").size(), optimal);
  EXPECT_TRUE(j.at("crossing").is_null());  // a grid has no crossing
  EXPECT_EQ(j.at("runs")[4].at("run"), "ref");
  EXPECT_EQ(j.at("runs")[2].at("settings").at("bodies.rock.nodes_across"), "6");
  const std::string md = read_text(out / "sweep.md");
  EXPECT_NE(md.find("| run_ref | 8 | 1 |"), std::string::npos) << md;  // the scenario's own step, resolved
  EXPECT_NE(md.find("**Pareto-optimal settings**"), std::string::npos) << md;
  EXPECT_NE(md.find("4 runs over the grid of bodies.rock.nodes_across (2 values) × timestep.test-constant.dt "
                    "(2 values)"),
            std::string::npos)
      << md;
  // The progress: one line per run (the reference starts first; with two jobs it need not end
  // first), and the bar after each.
  EXPECT_NE(r.err.find("] reference run (bodies.rock.nodes_across = 8, timestep.test-constant.dt = 1): "
                       "particles = " + std::to_string(p8) + " ("),
            std::string::npos)
      << show(r);
  EXPECT_NE(r.err.find("] bodies.rock.nodes_across = 6, timestep.test-constant.dt = 2 s: particles = " +
                       std::to_string(p6) + " ("),
            std::string::npos)
      << show(r);
  EXPECT_NE(r.err.find("sweep: [##############################] 100% 5/5 runs"), std::string::npos) << show(r);
  EXPECT_NE(r.out.find("Pareto-optimal (CPU time against |particles - reference|): "), std::string::npos) << show(r);

  // A reference that is a grid point (6 across at the scenario's own step, 1 s): no extra run,
  // that row is the reference, with error 0, and it is not rated.
  const CommandResult in = ejecta({"sweep", scenario.string(), "--vary", "bodies.rock.nodes_across=4,6", "--vary",
                                   "timestep.test-constant.dt=1 s,2 s", "--reference", "bodies.rock.nodes_across=6",
                                   "--value", "test-count.particles", "--threads", "1", "--jobs", "2", "--no-plot",
                                   "--quiet", "--cost", "wall", "--out", (dir / "in").string()});
  ASSERT_EQ(in.exit_code, 0) << show(in);
  EXPECT_FALSE(fs::exists(dir / "in" / "run_ref"));
  const auto csv2 = parse_csv(read_text(dir / "in" / "sweep.csv"));
  ASSERT_EQ(csv2.rows.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(csv2.value(i, "reference"), i == 2 ? 1.0 : 0.0) << i;
    EXPECT_EQ(csv2.value(i, "reference_error"), i < 2 ? double(p6 - p4) : 0.0) << i;
  }
  EXPECT_EQ(csv2.rows[2][csv2.column("pareto")], "");
  // run_03 (6 across too, so error 0, but not the reference) is rated, and optimal whatever the
  // costs: only a run with error 0 could dominate it, and the other one is the reference.
  EXPECT_EQ(csv2.value(3, "pareto"), 1.0);
  const json j2 = json::parse(read_text(dir / "in" / "sweep.json"));
  EXPECT_EQ(j2.at("reference").at("run"), "run_02");
  EXPECT_EQ(j2.at("reference").at("in_grid"), true);
  EXPECT_EQ(j2.at("cost"), "wall_s");
}

TEST(Sweep, ParetoFrontOfGivenPoints) {
  using ejecta::cli::sweep::CostError;
  using ejecta::cli::sweep::pareto_front;
  using ejecta::cli::sweep::pareto_optimal;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr double inf = std::numeric_limits<double>::infinity();
  //                     0 cheap, bad   1 dominated by 0   2 mid          3 dear, good    4 dominated by 2
  const std::vector<CostError> p{{1.0, 0.5}, {2.0, 0.6}, {3.0, 0.1}, {10.0, 0.01}, {3.0, 0.2},
                                 //  5 equal to 2     6 NaN cost   7 infinite error   8 dearer, as good as 3
                                 {3.0, 0.1}, {nan, 0.0}, {0.5, inf}, {11.0, 0.01}};
  const std::vector<bool> expected{true, false, true, true, false, true, false, false, false};
  EXPECT_EQ(pareto_optimal(p), expected);
  EXPECT_EQ(pareto_front(p), (std::vector<std::size_t>{0, 2, 5, 3}));  // cheapest first
  EXPECT_TRUE(pareto_optimal({}).empty());
  EXPECT_EQ(pareto_optimal({{1.0, 1.0}}), std::vector<bool>{true});
  EXPECT_EQ(pareto_optimal({{nan, nan}}), std::vector<bool>{false});
  // A zero error is a real value: the cheapest exact point dominates every dearer one.
  EXPECT_EQ(pareto_optimal({{2.0, 0.0}, {1.0, 0.3}, {3.0, 0.0}}), (std::vector<bool>{true, true, false}));
}

TEST(Sweep, GridAndReferenceParsing) {
  namespace sw = ejecta::cli::sweep;
  const auto varies = sw::parse_varies({"a.n=4,6,8", "b.theta=0.3, 0.5", "c.v=[0, 0, 1 km/s],[1, 0, 0]"});
  ASSERT_EQ(varies.size(), 3u);
  EXPECT_EQ(varies[1].values, (std::vector<std::string>{"0.3", "0.5"}));
  EXPECT_EQ(varies[2].values, (std::vector<std::string>{"[0, 0, 1 km/s]", "[1, 0, 0]"}));
  EXPECT_EQ(sw::grid_size(varies), 12u);
  // The first key slowest, the last fastest.
  EXPECT_EQ(sw::grid_point(varies, 0), (std::vector<std::size_t>{0, 0, 0}));
  EXPECT_EQ(sw::grid_point(varies, 1), (std::vector<std::size_t>{0, 0, 1}));
  EXPECT_EQ(sw::grid_point(varies, 2), (std::vector<std::size_t>{0, 1, 0}));
  EXPECT_EQ(sw::grid_point(varies, 11), (std::vector<std::size_t>{2, 1, 1}));
  const auto ref = sw::parse_reference({"a.n=16, b.theta=0.2", "c.v=[0, 0, 2 km/s]"}, varies);
  ASSERT_EQ(ref.size(), 3u);
  EXPECT_EQ(ref[0].key, "a.n");
  EXPECT_EQ(ref[0].value, "16");
  EXPECT_EQ(ref[1].value, "0.2");
  EXPECT_EQ(ref[2].value, "[0, 0, 2 km/s]");
  EXPECT_TRUE(sw::parse_reference({}, varies).empty());
  EXPECT_THROW(sw::parse_reference({"d.x=1"}, varies), ejecta::sdk::InputError);
  EXPECT_THROW(sw::parse_reference({"a.n="}, varies), ejecta::sdk::InputError);
  EXPECT_THROW(sw::parse_reference({"a.n=1,,b.theta=2"}, varies), ejecta::sdk::InputError);
  EXPECT_THROW(sw::parse_varies({"a.n=1", "a.n=2"}), ejecta::sdk::InputError);
}

TEST(Sweep, AVerificationProblemsMetricsAreTheError) {
  // A small Sedov blast (13^3 and 16^3 nodes, to t = 0.02) at two resolutions: the value defaults to the
  // check's density_l1 against the self-similar profile, and every metric is tabulated.
  const fs::path out = scratch_dir() / "out";
  // An earlier, longer sweep into the same folder left a later snapshot behind: the check must
  // read this run's last snapshot, not that one; the user's own files stay.
  fs::create_directories(out / "run_00");
  std::ofstream(out / "run_00" / "snapshot_0099.h5") << "an earlier sweep's snapshot";
  std::ofstream(out / "run_00" / "notes.txt") << "mine";
  const CommandResult r = ejecta({"sweep", "scenarios/verification/sedov.yaml", "--vary",
                                  "bodies.gas.nodes_across=13,16", "--verify", "sedov", "--set", "run.end_time=0.02",
                                  "--set", "output.snapshot_every=0.02", "--threads", "1", "--jobs", "2", "--no-plot",
                                  "--quiet", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const auto csv = parse_csv(read_text(out / "sweep.csv"));
  ASSERT_EQ(csv.rows.size(), 2u);
  for (const char* c : {"density_l1", "verify.shock_radius_rel_error", "verify.energy_drift", "energy_drift", "error"})
    EXPECT_NE(csv.column(c), static_cast<std::size_t>(-1)) << c << "\n" << read_text(out / "sweep.csv");
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(csv.value(i, "density_l1"), 0.0);
    EXPECT_LT(csv.value(i, "density_l1"), 1.0);  // rho = 1 outside, 4 behind the shock
    EXPECT_EQ(csv.value(i, "error"), csv.value(i, "density_l1"));
    EXPECT_LT(csv.value(i, "verify.energy_drift"), 1e-2);
  }
  const json j = json::parse(read_text(out / "sweep.json"));
  EXPECT_EQ(j.at("verify"), "sedov");
  EXPECT_EQ(j.at("error"), "verify.density_l1");
  EXPECT_EQ(j.at("runs")[0].at("verify_status"), "ok");
  EXPECT_TRUE(j.at("runs")[0].at("verify").contains("shock_radius"));
  EXPECT_FALSE(fs::exists(out / "run_00" / "snapshot_0099.h5"));
  EXPECT_TRUE(fs::exists(out / "run_00" / "notes.txt"));
}

TEST(Sweep, DrawsThePlotOrWarnsWithoutMatplotlib) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = write_rock(dir);
  const std::vector<std::string> args{"sweep", scenario.string(), "--vary", "bodies.rock.nodes_across=4,6", "--value",
                                      "test-count.particles", "--threshold", "40", "--threads", "1", "--quiet"};
  // Without matplotlib: a warning, the tables still written, exit 0.
  auto no_python = args;
  no_python.insert(no_python.end(), {"--out", (dir / "nopy").string()});
  const CommandResult w = ejecta(no_python, "EJECTA_PLOT_PYTHON=/nonexistent/python3");
  ASSERT_EQ(w.exit_code, 0) << show(w);
  EXPECT_NE(w.err.find("no plot"), std::string::npos) << show(w);
  EXPECT_TRUE(fs::exists(dir / "nopy" / "sweep.csv"));
  EXPECT_FALSE(fs::exists(dir / "nopy" / "sweep.png"));

  if (!has_matplotlib()) GTEST_SKIP() << "python3-matplotlib is not installed: sweep.png not checked";
  auto with_plot = args;
  with_plot.insert(with_plot.end(), {"--out", (dir / "plot").string()});
  const CommandResult r = ejecta(with_plot);
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_GT(fs::file_size(dir / "plot" / "sweep.png"), 1000u);
  EXPECT_GT(fs::file_size(dir / "plot" / "pareto.png"), 1000u);
  EXPECT_NE(r.out.find("sweep.png, pareto.png"), std::string::npos) << show(r);
}

}  // namespace
