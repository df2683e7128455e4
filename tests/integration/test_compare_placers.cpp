// `ejecta compare-placers`: builds a small ice sphere with each placer, runs it briefly and
// compares the placements (core/cli/src/compare_placers_command.cpp). The files it writes, the
// ordering of the measured qualities (a lattice's density scatter is far below random points'),
// a multi-body scenario cut down to one body (an impactor keeping its matched node count), the
// user scenario scenarios/placer-comparison.yaml, and the refusals: an unknown placer or body
// exits 2 with a did-you-mean and writes nothing. A missing matplotlib only warns.
//
// Every command runs from the source folder with EJECTA_PLUGIN_PATH emptied (as test_cli.cpp).
// The sphere has ~700 nodes (11 across; hcp packs ~1000 into the same sphere), runs 0.2 t_grav
// on one thread (OpenMP barriers on a busy 2-core machine cost more than a second thread gains
// at this size): 1-2 s for all four placers; the whole file takes about 4 s.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using ejecta::test::CommandResult;
using ejecta::test::read_text;
using ejecta::test::run_command;
using ejecta::test::scratch_dir;
using ejecta::test::shell_quote;
using ejecta::test::show;

namespace {

CommandResult ejecta(const std::vector<std::string>& args, const std::string& env = "") {
  return ejecta::test::run_cli_in_source(args, env);
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

// A cold ice sphere (Tillotson ice, Benz & Asphaug 1999) with self-gravity and SPH, 11 nodes across.
const char* kIceSphere = R"(schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  ball:
    material: ice
    radius: 1000 km
    placer: grid
    nodes_across: 11
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run:
  end_time: 1 t_grav
)";

// Two gravity-only bodies; `moon` is the lighter one.
const char* kTwoBodies = R"(schema_version: 1
bodies:
  target: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 10}
  moon: {radius: 300 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6, position: [5000 km, 0, 0]}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff}
)";

// An impact: the impactor takes its node count from the node-mass match with the target.
const char* kImpact = R"(schema_version: 1
bodies:
  target: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 16}
  impactor: {radius: 300 km, density: 1000 kg/m^3, placer: random}
impact: {target: target, impactor: impactor, speed: 3 km/s}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff}
)";

const json* row(const json& j, const std::string& placer) {
  for (const auto& r : j.at("placers"))
    if (r.at("placer") == placer) return &r;
  return nullptr;
}

TEST(ComparePlacers, FourPlacersOnASmallIceSphere) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = dir / "ice.yaml", out = dir / "out";
  write_file(scenario, kIceSphere);
  const std::vector<std::string> placers{"grid", "random", "hcp", "shells"};
  const CommandResult r = ejecta({"compare-placers", scenario.string(), "--out", out.string(), "--placers",
                                  "grid,random,hcp,shells", "--gravity-times", "0.2", "--threads", "1", "--no-plot"});
  ASSERT_EQ(r.exit_code, 0) << show(r);

  for (const char* f : {"placers.md", "placers.csv", "placers.json", "compare-placers.log"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "placers.png"));  // --no-plot
  for (const auto& p : placers) {
    EXPECT_TRUE(fs::exists(out / p / "resolved.yaml")) << p;
    EXPECT_TRUE(fs::exists(out / p / "manifest.json")) << p;
    EXPECT_TRUE(fs::exists(out / p / "snapshot_0000.h5")) << p;
    EXPECT_TRUE(fs::exists(out / p / "snapshot_0001.h5")) << p;
    // The run was built by that placer and ran 0.2 t_grav = 0.2 / sqrt(G rho_ice).
    const std::string resolved = read_text(out / p / "resolved.yaml");
    EXPECT_NE(resolved.find("placer: " + p), std::string::npos) << resolved;
  }

  const json j = json::parse(read_text(out / "placers.json"));
  EXPECT_EQ(j.at("body"), "ball");
  EXPECT_EQ(j.at("kernel"), "cubic-spline");
  ASSERT_EQ(j.at("placers").size(), placers.size());
  for (std::size_t k = 0; k < placers.size(); ++k) EXPECT_EQ(j["placers"][k].at("placer"), placers[k]);
  const double t_grav = j.at("t_grav").get<double>();
  EXPECT_NEAR(t_grav, 1.0 / std::sqrt(6.6743e-11 * 917.0), 1.0);  // ice: rho_0 = 917 kg/m^3

  for (const auto& p : placers) {
    SCOPED_TRACE(p);
    const json& x = *row(j, p);
    EXPECT_EQ(x.at("status"), "ok");
    EXPECT_GT(x.at("nodes").get<int>(), 500);
    EXPECT_LT(x.at("nodes").get<int>(), 1200);
    EXPECT_GT(x.at("steps").get<int>(), 10);
    EXPECT_NEAR(x.at("t_end").get<double>(), 0.2 * t_grav, 1e-6 * t_grav);
    EXPECT_EQ(x.at("profile").at("mean_error").size(), 20u);
    // A brief, nearly static run: a cold uniform sphere only starts to compress.
    const double v = x.at("settling").at("v_rms_over_v_esc").get<double>();
    const double drift = x.at("settling").at("radius_drift").get<double>();
    EXPECT_GT(v, 0.0);
    EXPECT_LT(v, 0.1);
    EXPECT_LT(std::fabs(drift), 0.05);
    // Outermost kernels reach past the surface: the summation density falls short there.
    EXPECT_LT(x.at("surface").at("bias").get<double>(), -0.03);
  }
  const auto scatter = [&](const std::string& p) { return row(j, p)->at("bulk").at("scatter").get<double>(); };
  const auto cv = [&](const std::string& p) { return row(j, p)->at("spacing_cv").get<double>(); };
  EXPECT_GT(scatter("random"), 10 * scatter("grid"));
  EXPECT_GT(scatter("random"), 10 * scatter("hcp"));
  EXPECT_GT(scatter("random"), scatter("shells"));
  EXPECT_GT(scatter("random"), 0.1);
  EXPECT_LT(cv("grid"), 1e-10);  // lattices: every nearest neighbour at the spacing
  EXPECT_LT(cv("hcp"), 1e-10);
  EXPECT_GT(cv("random"), 0.3);

  // The Markdown table has the command line and one row per placer, without wall times; the
  // CSV has them all.
  const std::string md = read_text(out / "placers.md");
  EXPECT_NE(md.find("ejecta compare-placers"), std::string::npos) << md;
  EXPECT_NE(md.find("--gravity-times 0.2"), std::string::npos) << md;
  EXPECT_EQ(md.find("wall [s] |"), std::string::npos) << md;
  for (const auto& p : placers) EXPECT_NE(md.find("| " + p + " |"), std::string::npos) << md;
  const std::string csv = read_text(out / "placers.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_EQ(csv.rfind("placer,status,nodes,spacing_mean_m", 0), 0u) << csv;
  // The table on stdout.
  for (const auto& p : placers) EXPECT_NE(r.out.find("\n" + p + " "), std::string::npos) << r.out;
}

TEST(ComparePlacers, UnknownPlacerOrBodyIsRefusedBeforeAnythingIsWritten) {
  const fs::path dir = scratch_dir();
  const fs::path ice = dir / "ice.yaml", two = dir / "two.yaml";
  write_file(ice, kIceSphere);
  write_file(two, kTwoBodies);

  const fs::path out1 = dir / "out1";
  const CommandResult bad_placer = ejecta({"compare-placers", ice.string(), "--out", out1.string(), "--placers",
                                           "grid,randon", "--no-plot"});
  EXPECT_EQ(bad_placer.exit_code, 2) << show(bad_placer);
  EXPECT_NE(bad_placer.err.find("unknown placer 'randon'"), std::string::npos) << show(bad_placer);
  EXPECT_NE(bad_placer.err.find("did you mean 'random'?"), std::string::npos) << show(bad_placer);
  EXPECT_FALSE(fs::exists(out1));  // not even the grid run

  const fs::path out2 = dir / "out2";
  const CommandResult bad_body =
      ejecta({"compare-placers", two.string(), "--out", out2.string(), "--body", "mon", "--placers", "grid"});
  EXPECT_EQ(bad_body.exit_code, 2) << show(bad_body);
  EXPECT_NE(bad_body.err.find("unknown body 'mon'"), std::string::npos) << show(bad_body);
  EXPECT_NE(bad_body.err.find("did you mean 'moon'?"), std::string::npos) << show(bad_body);
  EXPECT_FALSE(fs::exists(out2));

  // A scenario error is reported against the file, as `ejecta run` would.
  const fs::path out3 = dir / "out3";
  const CommandResult bad_set = ejecta({"compare-placers", ice.string(), "--out", out3.string(), "--set",
                                        "bodies.ball.nodes_acros=8", "--placers", "grid"});
  EXPECT_EQ(bad_set.exit_code, 2) << show(bad_set);
  EXPECT_NE(bad_set.err.find("did you mean 'nodes_across'?"), std::string::npos) << show(bad_set);
  EXPECT_FALSE(fs::exists(out3));
}

TEST(ComparePlacers, OneBodyOfSeveralWithoutEvolution) {
  const fs::path dir = scratch_dir();
  const fs::path two = dir / "two.yaml";
  write_file(two, kTwoBodies);

  // Default: the most massive body. --gravity-times 0: the placements alone (no step), so the
  // settling columns are empty (null in JSON).
  const fs::path out = dir / "target";
  const CommandResult r =
      ejecta({"compare-placers", two.string(), "--out", out.string(), "--placers", "grid", "--gravity-times", "0",
              "--threads", "1", "--no-plot"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = json::parse(read_text(out / "placers.json"));
  EXPECT_EQ(j.at("body"), "target");
  const json& g = *row(j, "grid");
  EXPECT_EQ(g.at("steps"), 0);
  EXPECT_TRUE(g.at("settling").at("v_rms_over_v_esc").is_null()) << g.dump();
  // The grid placer puts 10 nodes across 2 R: 4/3 pi 5^3 ~ 524 (exactly 515 nodes lie within R).
  EXPECT_GT(g.at("nodes").get<int>(), 450);
  EXPECT_LT(g.at("nodes").get<int>(), 600);
  // Gravity only: the expected density is the body's (uniform) density; h = eta (m / rho)^(1/3).
  EXPECT_NE(j.at("expected_density").get<std::string>().find("profile density"), std::string::npos);
  EXPECT_NE(j.at("smoothing_lengths").get<std::string>().find("eta"), std::string::npos);
  EXPECT_LT(g.at("spacing_cv").get<double>(), 1e-10);
  // Only the chosen body was built (the other body's nodes would double the count).
  const std::string resolved = read_text(out / "grid" / "resolved.yaml");
  EXPECT_EQ(resolved.find("moon"), std::string::npos) << resolved;

  // --body picks another; a missing matplotlib is a warning, not a failure (tables written).
  const fs::path out_moon = dir / "moon";
  const CommandResult m = ejecta({"compare-placers", two.string(), "--out", out_moon.string(), "--body", "moon",
                                  "--placers", "grid", "--gravity-times", "0", "--threads", "1"},
                                 "EJECTA_PLOT_PYTHON=/nonexistent/python3");
  ASSERT_EQ(m.exit_code, 0) << show(m);
  EXPECT_NE(m.err.find("no plot"), std::string::npos) << show(m);
  EXPECT_FALSE(fs::exists(out_moon / "placers.png"));
  const json jm = json::parse(read_text(out_moon / "placers.json"));
  EXPECT_EQ(jm.at("body"), "moon");
  EXPECT_NEAR(jm.at("radius").get<double>(), 3e5, 1e-6);
  EXPECT_LT(row(jm, "grid")->at("nodes").get<int>(), 200);  // 6 across: ~113
  EXPECT_TRUE(fs::exists(out_moon / "placers.md"));
}

// The impactor alone (the impact block dropped) keeps the node count its node-mass match gives
// it in the full scene: 59 nodes (the random placer places exactly that many).
TEST(ComparePlacers, ImpactorAloneKeepsItsMatchedNodeCount) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = dir / "impact.yaml", out = dir / "out";
  write_file(scenario, kImpact);
  const CommandResult r = ejecta({"compare-placers", scenario.string(), "--out", out.string(), "--body", "impactor",
                                  "--placers", "random,grid", "--gravity-times", "0", "--threads", "1", "--no-plot"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = json::parse(read_text(out / "placers.json"));
  EXPECT_EQ(j.at("body"), "impactor");
  const int matched = row(j, "random")->at("nodes").get<int>();
  EXPECT_GT(matched, 40);
  EXPECT_LT(matched, 80);
  EXPECT_NEAR(row(j, "grid")->at("nodes").get<int>(), matched, 0.1 * matched);
  const std::string resolved = read_text(out / "random" / "resolved.yaml");
  EXPECT_NE(resolved.find("count: " + std::to_string(matched)), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("impact:"), std::string::npos) << resolved;
}

// The user scenario (scenarios/placer-comparison.yaml) loads and measures: every placer builds
// about 4,000 nodes (`count`) of the hydrostatic ice sphere; placements only (0 gravity times).
TEST(ComparePlacers, UserScenarioPlacementsOnly) {
  const fs::path out = scratch_dir() / "out";
  const CommandResult r = ejecta({"compare-placers", "scenarios/placer-comparison.yaml", "--out", out.string(),
                                  "--gravity-times", "0", "--threads", "1", "--no-plot"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = json::parse(read_text(out / "placers.json"));
  EXPECT_EQ(j.at("body"), "target");
  ASSERT_GE(j.at("placers").size(), 4u);  // grid, hcp, shells, random (and any other placer found)
  for (const char* p : {"grid", "hcp", "shells", "random"}) {
    SCOPED_TRACE(p);
    const json* x = row(j, p);
    ASSERT_NE(x, nullptr);
    EXPECT_NEAR(x->at("nodes").get<double>(), 4000.0, 0.03 * 4000.0);
  }
  EXPECT_EQ(j["placers"][0].at("placer"), "grid");  // the table's order: grid, hcp, shells, random
  EXPECT_GT(row(j, "random")->at("bulk").at("scatter").get<double>(), 0.1);
  EXPECT_LT(row(j, "hcp")->at("bulk").at("scatter").get<double>(), 1e-3);
}

}  // namespace

TEST(ComparePlacers, ASignalEndsTheRunningPlacerAtAStepAndTabulatesWhatFinished) {
  // Issue 22, item 3: SIGTERM during the first placer's run: that run ends at a step with a
  // checkpoint (its placement still measured, its settling not), the others do not start, the
  // tables are written, and the exit is 128 + 15.
  const fs::path dir = scratch_dir();
  const fs::path scenario = dir / "ball.yaml", out = dir / "out";
  write_file(scenario, kIceSphere);
  const pid_t pid =
      ejecta::test::spawn_cli({"compare-placers", scenario.string(), "--out", out.string(), "--placers", "grid,hcp",
                               "--threads", "1", "--no-plot", "--gravity-times", "50", "--set", "timestep.dt_max=0.5 s"});
  ASSERT_GT(pid, 0);
  const auto running = [&] {
    std::error_code ec;
    return fs::exists(out / "grid" / "manifest.json", ec) &&
           read_text(out / "grid" / "manifest.json").find("\"status\": \"running\"") != std::string::npos;
  };
  for (int k = 0; k < 6000 && !running() && ::waitpid(pid, nullptr, WNOHANG) == 0; ++k) ::usleep(10000);
  ASSERT_TRUE(running()) << "the first placer's run did not get going";
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const json j = json::parse(read_text(out / "placers.json"));
  const json* grid = row(j, "grid");
  const json* hcp = row(j, "hcp");
  ASSERT_TRUE(grid && hcp) << j.dump(1);
  EXPECT_NE(grid->at("status").get<std::string>().find("interrupted by SIGTERM"), std::string::npos) << grid->dump();
  EXPECT_EQ(hcp->at("status"), "not run: interrupted by SIGTERM");
  EXPECT_NE(read_text(out / "grid" / "manifest.json").find("\"status\": \"interrupted\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "placers.md"));
}
