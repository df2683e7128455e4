// The time loop seen from outside: steps land on output times and end_time, a body with no
// forces still gets positive steps (never dt = 0 for a body at rest: the run would spin
// forever), analysis cadences.
#include <gtest/gtest.h>

#include <fstream>

#include "csv.hpp"
#include "ejecta/core/io/snapshot.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {
CommandResult run_scenario(const fs::path& dir, const std::string& yaml, std::vector<std::string> extra = {}) {
  const fs::path file = dir / "scenario.yaml";
  std::ofstream(file) << yaml;
  std::vector<std::string> args{"run", file.string(), "--quiet", "--out", (dir / "out").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args);
}

const char* kAtRest = R"(schema_version: 1
bodies:
  rock: {radius: 10 km, density: 3000 kg/m^3, placer: grid, nodes_across: 4}
timestep:
  acceleration: {fraction: 0.25, length: 1 km}
run: {end_time: 100 s}
output: {snapshot_every: 30 s}
)";
}  // namespace

TEST(Scheduler, ABodyAtRestWithNoForcesTakesPositiveStepsToEachOutputTime) {
  const fs::path dir = scratch_dir();
  const auto r = run_scenario(dir, kAtRest);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = parse_csv(read_text(dir / "out" / "diagnostics.csv"));
  // No force: the criterion has nothing to say (+inf), so steps run from output to output.
  ASSERT_EQ(csv.rows.size(), 5u);  // t = 0, 30, 60, 90, 100
  const double times[] = {0, 30, 60, 90, 100};
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_EQ(csv.value(i, "time"), times[i]) << "row " << i;
    if (i) EXPECT_GT(csv.value(i, "dt"), 0.0);
  }
  EXPECT_EQ(csv.rows[1][csv.column("limited_by")], "output");
  EXPECT_EQ(csv.rows[4][csv.column("limited_by")], "end_time");
  for (int k = 0; k <= 4; ++k) EXPECT_TRUE(fs::exists(dir / "out" / ejecta::io::snapshot_file_name(k))) << k;
  EXPECT_EQ(ejecta::io::snapshot_file_name(4), "snapshot_0004.h5");
  EXPECT_EQ(ejecta::io::snapshot_file_name(12345), "snapshot_12345.h5") << "four digits at least";
}

TEST(Scheduler, DtMaxCapsTheStepAndIsNamedAsTheLimit) {
  const fs::path dir = scratch_dir();
  const auto r = run_scenario(dir, kAtRest, {"--set", "timestep.dt_max=7 s", "--set", "output.snapshot_every=~"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = parse_csv(read_text(dir / "out" / "diagnostics.csv"));
  ASSERT_EQ(csv.rows.size(), 16u);  // 14 steps of 7 s, then 2 s to land on 100 s
  EXPECT_EQ(csv.rows[1][csv.column("limited_by")], "dt_max");
  EXPECT_EQ(csv.value(15, "time"), 100.0);
}

TEST(Scheduler, MaxStepsStopsTheRunAndWritesTheLastSnapshot) {
  const fs::path dir = scratch_dir();
  const auto r = run_scenario(dir, kAtRest, {"--set", "timestep.dt_max=1 s", "--set", "run.max_steps=3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"reason\": \"max_steps\""), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "snapshot_0001.h5")) << "the final state is written";
}

TEST(Scheduler, AnalysisPassesRunOnTheirCadence) {
  const fs::path dir = scratch_dir();
  const std::string yaml = std::string(kAtRest) + "plugin_paths: [" + EJECTA_TEST_PLUGIN_DIR + "/test-good]\n" +
                           "analysis:\n  test-count: {at: both, every_steps: 2}\n";
  const auto r = run_scenario(dir, yaml, {"--set", "timestep.dt_max=10 s", "--set", "output.snapshot_every=~"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = parse_csv(read_text(dir / "out" / "diagnostics.csv"));
  const std::size_t calls = csv.column("test-count.calls"), step = csv.column("test-count.step");
  ASSERT_NE(calls, static_cast<std::size_t>(-1)) << read_text(dir / "out" / "diagnostics.csv");
  ASSERT_EQ(csv.rows.size(), 11u);
  // At the start (step 0), every 2 steps, and at the end: step 10 is both, and a pass runs once
  // per state (a second run would duplicate its record).
  EXPECT_EQ(csv.rows[0][step], "0");
  EXPECT_EQ(csv.rows[1][calls], "");
  EXPECT_EQ(csv.rows[2][step], "2");
  EXPECT_EQ(csv.rows[10][step], "10");
  EXPECT_EQ(std::stod(csv.rows[10][calls]), 6.0) << "start and steps 2, 4, ..., 10 (the end)";
}

TEST(Scheduler, ACriterionVotingZeroStopsTheRunNamingIt) {
  const fs::path dir = scratch_dir();
  const std::string yaml = std::string(kAtRest) + "plugin_paths: [" + EJECTA_TEST_PLUGIN_DIR + "/test-good]\n";
  const auto r = run_scenario(dir, yaml, {"--set", "timestep.test-constant.dt=0"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("timestep criterion 'test-constant' voted dt = 0 at step 0 (t = 0 s): a step must be positive"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "snapshot_0000.h5")) << "the last good snapshot is kept";
}

TEST(Scheduler, IndividualStepsReportABadVoteTheSameWay) {
  const fs::path dir = scratch_dir();
  const std::string yaml = std::string(kAtRest) + "plugin_paths: [" + EJECTA_TEST_PLUGIN_DIR + "/test-good]\n";
  auto r = run_scenario(dir, yaml, {"--set", "timestep.test-constant.dt=0", "--set", "run.timesteps=individual"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("timestep criterion 'test-constant' voted dt = 0 at step 0 (t = 0 s): a step must be positive"),
            std::string::npos)
      << r.err;
  r = run_scenario(scratch_dir(), yaml, {"--set", "timestep.test-constant.dt=1e-20", "--set", "run.timesteps=individual"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("timestep 1e-20 s from 'test-constant' at step 0 (t = 0 s) is below timestep.dt_min_fraction"),
            std::string::npos)
      << r.err;
}

TEST(Scheduler, IndividualStepsRefuseAComponentThatComputesOnlyForEveryone) {
  // A gravity that cannot compute for a subset of the particles (computes_subsets() false)
  // would give inactive particles forces twice: the run is refused before anything is written.
  const fs::path dir = scratch_dir();
  const std::string yaml = std::string(kAtRest) + "plugin_paths: [" + EJECTA_TEST_PLUGIN_DIR + "/test-good]\n" +
                           "physics:\n  gravity: {solver: test-none}\n";
  const auto ok = run_scenario(dir, yaml);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  const fs::path other = scratch_dir();
  const auto r = run_scenario(other, yaml, {"--set", "run.timesteps=individual"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("run.timesteps: individual: gravity.test-none computes rates for every particle at once"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(other / "out" / "snapshot_0000.h5"));
}

TEST(Scheduler, AStepFarBelowEndTimeIsRefused) {
  const fs::path dir = scratch_dir();
  const std::string yaml = std::string(kAtRest) + "plugin_paths: [" + EJECTA_TEST_PLUGIN_DIR + "/test-good]\n";
  const auto r = run_scenario(dir, yaml, {"--set", "timestep.test-constant.dt=1e-20"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("timestep 1e-20 s from 'test-constant' at step 0 (t = 0 s) is below timestep.dt_min_fraction x "
                       "run.end_time = 1e-10 s"),
            std::string::npos)
      << r.err;
}
