// `ejecta sweep`: one scenario run over a list of values of one key, an analysis value
// tabulated against it and its threshold crossing interpolated (core/src/cli/sweep_command.cpp).
// The runs here use the test plugin's `test-count` pass (tests/plugins/good), whose `particles`
// value is the node count, on a 10 km gravity-only rock of 3 steps: varying nodes_across gives
// values known in advance, so the table and the crossing can be checked exactly. Also: a run
// that fails at run time (recorded, the sweep goes on, exit 1), bad input (the loader's located
// error, exit 2, nothing written), values with units shown in the unit written, keys that are
// not numbers (placed by run index), and the plot.
//
// Every command runs from the source folder with EJECTA_PLUGIN_PATH emptied (as test_cli.cpp);
// each run is a child process of 3 steps on one thread (well under a second each).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "csv.hpp"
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

  // Two --vary (grids come later), a malformed --vary or --value.
  r = sweep({"--vary", "bodies.rock.nodes_across=4,6", "--vary", "run.max_steps=1,2", "--value", "test-count.particles"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("a sweep varies one key for now"), std::string::npos) << show(r);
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
  EXPECT_NE(r.out.find("sweep.png"), std::string::npos) << show(r);
}

}  // namespace
