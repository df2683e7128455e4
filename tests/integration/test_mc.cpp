// `ejecta mc`: the shipped bombardment scenarios run (short), write their tables and figures,
// reproduce themselves from resolved.yaml and from the same seed on another thread count, and
// the wrong kind of scenario is refused with a message that names the right command.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ejecta::test::read_text;
using ejecta::test::run_cli_in_source;
using ejecta::test::scratch_dir;
using ejecta::test::show;

TEST(BombardmentCli, LhbSaturnWritesFigureS1TablesAndReproducesFromResolvedYaml) {
  const fs::path dir = scratch_dir();
  const auto r = run_cli_in_source({"mc", "scenarios/lhb-saturn.yaml", "--runs", "60", "--set",
                                    "output.size_samples=200000", "--out", (dir / "a").string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  for (const char* f : {"mc.json", "mc_summary.csv", "mc_summary.md", "mc_counts.csv", "resolved.yaml", "sizes.csv",
                        "figure_s1.png", "impacts.png", "figure_s2.png"})
    EXPECT_TRUE(fs::exists(dir / "a" / f)) << f << "\n" << show(r);
  EXPECT_NE(r.out.find("| Mimas | 198.2 | 1149 |"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("100% 360/360 runs"), std::string::npos) << r.err;

  const json mc = json::parse(read_text(dir / "a" / "mc.json"));
  EXPECT_EQ(mc["runs"], 60);
  EXPECT_EQ(mc["outcome"]["model"], "ls12");
  ASSERT_EQ(mc["targets"].size(), 6u);
  EXPECT_EQ(mc["targets"][0]["name"], "Mimas");
  for (const auto& t : mc["targets"]) {
    // More impacts count above 1 x Q* than above 2 x and 3 x; the histogram covers every run.
    const auto& k = t["thresholds"];
    ASSERT_EQ(k.size(), 3u);
    EXPECT_GE(k[0]["probability"].get<double>(), k[1]["probability"].get<double>()) << t["name"];
    EXPECT_GE(k[1]["probability"].get<double>(), k[2]["probability"].get<double>()) << t["name"];
    std::int64_t runs = 0;
    for (const auto& n : k[0]["histogram"]) runs += n.get<std::int64_t>();
    EXPECT_EQ(runs, 60) << t["name"];
    // impactors.per_area = 1e-2 km^-2 over pi R^2.
    const double R_km = t["radius"].get<double>() / 1e3;
    EXPECT_NEAR(t["mean_impactors"].get<double>(), 1e-2 * 3.14159265358979 * R_km * R_km, 1e-6 * R_km * R_km);
  }
  // Small, fast-hit Mimas is disrupted far more often than big, slowly hit Iapetus.
  EXPECT_GT(mc["targets"][0]["thresholds"][0]["probability"].get<double>(),
            mc["targets"][5]["thresholds"][0]["probability"].get<double>() + 0.3);

  // resolved.yaml is a bombardment scenario that gives the same numbers.
  const auto again = run_cli_in_source({"mc", (dir / "a" / "resolved.yaml").string(), "--quiet", "--no-plots",
                                        "--set", "output.size_samples=0", "--out", (dir / "b").string()});
  ASSERT_EQ(again.exit_code, 0) << show(again);
  EXPECT_EQ(read_text(dir / "a" / "mc_summary.csv"), read_text(dir / "b" / "mc_summary.csv"));
  const auto check = run_cli_in_source({"check", (dir / "a" / "resolved.yaml").string()});
  EXPECT_EQ(check.exit_code, 0) << show(check);
  EXPECT_NE(check.out.find("valid"), std::string::npos);
}

TEST(BombardmentCli, TheSameSeedGivesTheSameTablesOnOneOrTwoThreads) {
  const fs::path dir = scratch_dir();
  for (const char* threads : {"1", "2"}) {
    const auto r = run_cli_in_source({"mc", "scenarios/lhb-uranus.yaml", "--runs", "50", "--no-plots", "--quiet",
                                      "--threads", threads, "--out", (dir / threads).string()});
    ASSERT_EQ(r.exit_code, 0) << show(r);
  }
  EXPECT_EQ(read_text(dir / "1" / "mc_summary.csv"), read_text(dir / "2" / "mc_summary.csv"));
  EXPECT_EQ(read_text(dir / "1" / "mc_counts.csv"), read_text(dir / "2" / "mc_counts.csv"));
  // Every flag reaches resolved.yaml (no option parsed and then ignored).
  const std::string resolved = read_text(dir / "1" / "resolved.yaml");
  EXPECT_NE(resolved.find("runs: 50"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("threads: 1"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("plots: false"), std::string::npos) << resolved;
  // Another seed, other numbers.
  const auto other = run_cli_in_source({"mc", "scenarios/lhb-uranus.yaml", "--runs", "50", "--no-plots", "--quiet",
                                        "--seed", "99", "--out", (dir / "s").string()});
  ASSERT_EQ(other.exit_code, 0) << show(other);
  EXPECT_NE(read_text(dir / "1" / "mc_counts.csv"), read_text(dir / "s" / "mc_counts.csv"));
}

TEST(BombardmentCli, JsonPrintsTheSummaryDocument) {
  const fs::path dir = scratch_dir();
  const auto r = run_cli_in_source({"mc", "scenarios/lhb-uranus.yaml", "--runs", "10", "--no-plots", "--json",
                                    "--set", "targets.Miranda.delivered_mass=1e17 kg", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json mc = json::parse(r.out);
  EXPECT_EQ(mc["targets"].size(), 5u);
  EXPECT_EQ(mc["targets"][0]["name"], "Miranda");
  // A delivered mass M gives M / ((4 pi / 3) rho <r^3>) impactors on average.
  EXPECT_EQ(mc["targets"][0]["impactors_from"], "delivered_mass");
  const double mean_mass = 4.0 / 3.0 * 3.14159265358979323846 * 1000.0 * mc["size_distribution"]["mean_cube_radius"].get<double>();
  EXPECT_NEAR(mc["targets"][0]["mean_impactors"].get<double>(), 1e17 / mean_mass, 1e-9 * 1e17 / mean_mass);
  EXPECT_EQ(mc["targets"][1]["impactors_from"], "impactors.per_area");
  EXPECT_EQ(r.err, "");  // no progress bar with --json
}

TEST(BombardmentCli, EachKindOfScenarioNamesTheCommandThatRunsIt) {
  const fs::path dir = scratch_dir();
  const auto run = run_cli_in_source({"run", "scenarios/lhb-saturn.yaml", "--out", (dir / "r").string()});
  EXPECT_EQ(run.exit_code, 2) << show(run);
  EXPECT_NE(run.err.find("scenarios/lhb-saturn.yaml: a bombardment scenario (it has a `bombardment:` section): run it "
                         "with `ejecta mc scenarios/lhb-saturn.yaml`"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir / "r"));
  const auto mc = run_cli_in_source({"mc", "scenarios/quickstart.yaml", "--out", (dir / "m").string()});
  EXPECT_EQ(mc.exit_code, 2) << show(mc);
  EXPECT_NE(mc.err.find("scenarios/quickstart.yaml: not a bombardment scenario (it has no `bombardment:` section); "
                        "run a simulation scenario with `ejecta run scenarios/quickstart.yaml`"),
            std::string::npos)
      << mc.err;
  EXPECT_FALSE(fs::exists(dir / "m"));
}

}  // namespace

TEST(BombardmentCli, ARunCountWhoseTalliesCannotFitIsRefusedBeforeAnythingIsWritten) {
  // Issue 22, item 4: every run's tally is kept; 1e11 runs of 6 moons need about 1e5 GiB. Refused
  // with the estimate (this used to grow to gigabytes before any progress), the folder not made.
  const fs::path out = ejecta::test::scratch_dir() / "mc";
  const auto r = run_cli_in_source({"mc", "scenarios/lhb-saturn.yaml", "--runs", "100000000000", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("ejecta mc: the Monte Carlo needs at least"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(6 target(s) x 100000000000 runs x"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("lower bombardment.runs (--runs)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}
