// Analysis passes in runs: each pass's files (<output>/analysis/<pass>.json, .csv, tables) and
// diagnostics columns, the bound flag in the last snapshot, the steady-value stop, the records
// across a restart, and `ejecta analyze` on a run's snapshot agreeing with the run.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <nlohmann/json.hpp>

#include "csv.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;
using nlohmann::json;
namespace verification = ejecta::core::verification;

namespace {

// A cold self-gravitating ball collapsing under its own weight (gravity only, direct sum):
// everything stays bound, so the bound fraction is 1 throughout.
const char* kBall = R"(schema_version: 1
bodies:
  ball: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 8}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.3 t_ff, checkpoint_every: 10}
analysis:
  bound-mass: {at: both, every_steps: 5}
  conservation: {every_steps: 5}
  clumps: {at: end}
  radial-profile: {at: end, bins: 8}
output:
  snapshot_every: 0.1 t_ff
)";

fs::path write_ball(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "ball.yaml") << kBall;
  return dir / "ball.yaml";
}

CommandResult run(const fs::path& scenario, const fs::path& out, std::vector<std::string> sets = {}) {
  std::vector<std::string> args{"run", scenario.string(), "--quiet", "--out", out.string(), "--threads", "1"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  return run_cli(args);
}

json read_json(const fs::path& p) { return json::parse(read_text(p)); }

}  // namespace

TEST(AnalysisInRuns, EachPassWritesItsFilesAndDiagnosticsColumns) {
  const fs::path dir = scratch_dir(), out = dir / "out";
  const auto r = run(write_ball(dir), out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"bound-mass.json", "bound-mass.csv", "conservation.json", "conservation.csv", "clumps.json",
                        "clumps.fragments.0000.csv", "radial-profile.json", "radial-profile.profile.0000.csv"})
    EXPECT_TRUE(fs::exists(out / "analysis" / f)) << f;

  const json bm = read_json(out / "analysis" / "bound-mass.json");
  EXPECT_EQ(bm["pass"], "bound-mass");
  EXPECT_EQ(bm["units"]["bound_mass"], "kg");
  const auto& records = bm["records"];
  ASSERT_GE(records.size(), 3u);
  EXPECT_EQ(records[0]["step"], 0) << "at: both runs it on the initial state";
  for (const auto& rec : records) {
    EXPECT_DOUBLE_EQ(rec["bound_fraction"].get<double>(), 1.0) << rec.dump();
    EXPECT_GT(rec["bound_mass"].get<double>(), 0.0);
  }
  // The ball is the target: the fraction of the target equals the fraction of the total.
  EXPECT_NEAR(records.back()["bound_fraction_of_target"].get<double>(), 1.0, 1e-12);

  // Every record is also a diagnostics row's columns.
  const auto diag = verification::read_diagnostics(out / "diagnostics.csv");
  const auto frac = diag.column("bound-mass.bound_fraction");
  std::size_t filled = 0;
  for (double f : frac) filled += std::isfinite(f) ? 1 : 0;
  EXPECT_EQ(filled, records.size());
  EXPECT_NO_THROW(diag.column("conservation.energy_drift"));

  // The last snapshot carries the bound flags of the analysis at the end.
  const auto snaps = verification::snapshot_files(out);
  const auto last = verification::read_snapshot(snaps.back());
  ASSERT_EQ(last.bound.size(), last.size()) << "BoundFlags in the last snapshot";
  for (auto b : last.bound) ASSERT_EQ(b, 1);
  EXPECT_TRUE(last.has_scene);
  EXPECT_EQ(last.scene.target_body, 0);

  const json cons = read_json(out / "analysis" / "conservation.json");
  EXPECT_LT(std::abs(cons["records"].back()["energy_drift"].get<double>()), 1e-3);
  const json clumps = read_json(out / "analysis" / "clumps.json");
  EXPECT_EQ(clumps["records"][0]["clumps"], 1.0) << "one ball, one clump";
  EXPECT_EQ(clumps["records"][0]["tables"]["fragments"], "clumps.fragments.0000.csv");
}

TEST(AnalysisInRuns, AnalyzeOnTheLastSnapshotAgreesWithTheRun) {
  const fs::path dir = scratch_dir(), out = dir / "out";
  ASSERT_EQ(run(write_ball(dir), out).exit_code, 0);
  const auto snaps = verification::snapshot_files(out);
  const auto a = run_cli({"analyze", snaps.back().string(), "--pass", "bound-mass", "--pass", "conservation", "--json",
                          "--threads", "1"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const json got = json::parse(a.out);
  const json run_bm = read_json(out / "analysis" / "bound-mass.json")["records"].back();
  const json run_cons = read_json(out / "analysis" / "conservation.json")["records"].back();
  EXPECT_EQ(got["passes"]["bound-mass"]["bound_mass"], run_bm["bound_mass"]);
  EXPECT_EQ(got["passes"]["bound-mass"]["step"], run_bm["step"]);
  // Conservation measures from the run's first snapshot, as the run did from its start; the
  // snapshot's positions are written with a shift, so agreement is to round-off, not bitwise.
  EXPECT_NEAR(got["passes"]["conservation"]["energy_drift"].get<double>(), run_cons["energy_drift"].get<double>(), 1e-9);
}

TEST(AnalysisInRuns, AnalyzeRefusesBadInputWithAClearMessage) {
  const fs::path dir = scratch_dir();
  auto r = run_cli({"analyze", (dir / "missing.h5").string(), "--pass", "bound-mass"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  const fs::path out = dir / "out";
  ASSERT_EQ(run(write_ball(dir), out).exit_code, 0);
  const std::string snap = (out / "snapshot_0000.h5").string();
  r = run_cli({"analyze", snap, "--pass", "bound-mas"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown analysis 'bound-mas'; did you mean 'bound-mass'?"), std::string::npos) << r.err;
  r = run_cli({"analyze", snap, "--pass", "bound-mass", "--set", "bound-mass.theta=2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bound-mass.theta = 2 is out of range: expected 0 <= theta <= 1"), std::string::npos) << r.err;
  r = run_cli({"analyze", snap, "--pass", "bound-mass", "--set", "clumps.linking_factor=2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'clumps' is not one of the passes given (bound-mass); add --pass clumps"), std::string::npos) << r.err;
}

TEST(AnalysisInRuns, AnalyzeRefusesParticleDataNoRunWritesNamingTheFirstOffender) {
  // Issue 22, item 6: a snapshot edited (or made elsewhere) with a NaN position, a negative
  // mass, no particles, or a Header count that disagrees with its datasets.
  if (run_command("/usr/bin/python3 -c 'import h5py'").exit_code != 0) GTEST_SKIP() << "no h5py";
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "out";
  ASSERT_EQ(run(write_ball(dir), out).exit_code, 0);
  const fs::path snap = out / "snapshot_0000.h5";
  struct Case {
    const char* edit;
    const char* expected;
  };
  const Case cases[] = {
      {"c = f['PartType1/Coordinates']; x = c[()]; x[3, 1] = float('nan'); c[...] = x",
       "particle 3 (id 4) has a non-finite position (-875000, nan, -125000)"},
      {"v = f['PartType1/Velocities']; x = v[()]; x[5, 0] = float('inf'); v[...] = x",
       "particle 5 (id 6) has a non-finite velocity (inf, 0, 0)"},
      {"m = f['PartType1/Masses']; x = m[()]; x[7] = -x[7]; m[...] = x", "particle 7 (id 8) has mass -"},
      {"h = f['Header']; n = h.attrs['NumPart_ThisFile']; n[1] += 1; h.attrs['NumPart_ThisFile'] = n",
       "its Header says NumPart_ThisFile = 281 particles of PartType1, but /PartType1/Masses holds 280"},
      {"g = f['PartType1']\nfor k in list(g.keys()):\n    s = g[k].shape; d = g[k].dtype; del g[k]; "
       "g.create_dataset(k, (0,) + s[1:], dtype=d)\nh = f['Header']; n = h.attrs['NumPart_ThisFile']; n[1] = 0; "
       "h.attrs['NumPart_ThisFile'] = n",
       "holds no particles: there is nothing to analyse"}};
  for (const Case& c : cases) {
    const fs::path copy = dir / "edited.h5";
    fs::copy_file(snap, copy, fs::copy_options::overwrite_existing);
    const auto py = run_command("/usr/bin/python3 -c " + shell_quote("import h5py\nf = h5py.File('" + copy.string() +
                                                                       "', 'r+')\n" + c.edit + "\nf.close()"));
    ASSERT_EQ(py.exit_code, 0) << c.edit << "\n" << py.err;
    const auto r = run_cli({"analyze", copy.string(), "--pass", "bound-mass"});
    EXPECT_EQ(r.exit_code, 2) << c.edit << "\n" << show(r);
    EXPECT_NE(r.err.find("snapshot '" + copy.string() + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.edit << "\n" << r.err;
  }
}

TEST(AnalysisInRuns, StopsWhenTheValueIsSteady) {
  const fs::path dir = scratch_dir(), out = dir / "out";
  const auto r = run(write_ball(dir), out,
                     {"run.end_time=10 t_ff", "analysis.bound-mass.stop_when_steady=bound_fraction",
                      "analysis.bound-mass.steady_over=0.05 t_ff"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = read_json(out / "manifest.json");
  const std::string reason = m["end"]["reason"];
  EXPECT_EQ(reason.rfind("steady: bound-mass.bound_fraction = 1 changed by 0 < 0.001 over the last ", 0), 0) << reason;
  const auto diag = verification::read_diagnostics(out / "diagnostics.csv");
  const double t_end = diag.column("time").back();
  EXPECT_LT(t_end, 5000.0) << "stopped long before 10 t_ff = 21,000 s";
  // The end-of-run passes ran on the state that stopped it, once.
  const json bm = read_json(out / "analysis" / "bound-mass.json")["records"];
  EXPECT_NE(bm[bm.size() - 1]["step"], bm[bm.size() - 2]["step"]);
  EXPECT_TRUE(fs::exists(out / "analysis" / "clumps.json"));
}

TEST(AnalysisInRuns, RecordsAndReferencesSurviveARestart) {
  const fs::path dir = scratch_dir(), a = dir / "a", b = dir / "b";
  const fs::path scenario = write_ball(dir);
  ASSERT_EQ(run(scenario, a).exit_code, 0);  // 19 steps
  ASSERT_EQ(run(scenario, b, {"run.max_steps=10"}).exit_code, 0);
  const fs::path checkpoint = b / "checkpoint_00000010.h5";
  ASSERT_TRUE(fs::exists(checkpoint));
  const auto r = run_cli({"run", scenario.string(), "--quiet", "--out", b.string(), "--threads", "1", "--restart",
                          checkpoint.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* pass : {"bound-mass", "conservation"}) {
    const json ra = read_json(a / "analysis" / (std::string(pass) + ".json"));
    const json rb = read_json(b / "analysis" / (std::string(pass) + ".json"));
    EXPECT_EQ(ra["records"], rb["records"]) << pass << ": the continued run's records are the uninterrupted run's";
  }
}

TEST(AnalysisInRuns, DiagnosticsRowsCarryOnlyValuesOfTheirOwnStep) {
  // Rows every 3 steps, the pass every 5: a pass's values go on the row of their own step
  // (steps 0 and 15) and nowhere else; the others are in analysis/bound-mass.csv only.
  const fs::path dir = scratch_dir(), out = dir / "out";
  ASSERT_EQ(run(write_ball(dir), out, {"output.diagnostics_every=3"}).exit_code, 0);
  const auto diag = verification::read_diagnostics(out / "diagnostics.csv");
  const auto steps = diag.column("step");
  const auto frac = diag.column("bound-mass.bound_fraction");
  const json records = read_json(out / "analysis" / "bound-mass.json")["records"];
  std::set<std::int64_t> analysed;
  for (const auto& r : records) analysed.insert(r["step"].get<std::int64_t>());
  std::size_t filled = 0;
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (std::isfinite(frac[k])) {
      ++filled;
      EXPECT_TRUE(analysed.count(static_cast<std::int64_t>(steps[k]))) << "row of step " << steps[k];
    }
  EXPECT_GE(filled, 2u) << "steps 0 and 15 have both a row and a pass";
  EXPECT_LT(filled, records.size()) << "steps 5 and 10 have a pass and no row";
}
