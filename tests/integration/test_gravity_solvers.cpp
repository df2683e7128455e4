// One scenario, two gravity solvers: `--set physics.gravity.solver=direct` and `=octree` run the
// cold collapse (scenarios/verification/cold_collapse.yaml); ParticleIDs match, the octree's potentials agree with the exact sum and
// the two collapses end in the same place; the manifest names the solver and its softening.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <string>

#include "ejecta/tools/verification/run_output.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;
namespace verification = ejecta::core::verification;

namespace {

fs::path run(const std::string& solver, const std::vector<std::string>& extra = {}) {
  static const fs::path base = scratch_dir();  // one per test process (scratch_dir() starts afresh)
  const fs::path out = base / solver;
  std::vector<std::string> args{"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--quiet",
                                "--out", out.string(), "--set", "physics.gravity.solver=" + solver};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

// Particle id -> index.
std::map<std::int64_t, std::size_t> by_id(const verification::Snapshot& s) {
  std::map<std::int64_t, std::size_t> m;
  for (std::size_t i = 0; i < s.size(); ++i) m[s.id[i]] = i;
  return m;
}

}  // namespace

TEST(GravitySolvers, SetSwitchesTheSolverInTheSameScenario) {
  const fs::path direct = run("direct");
  const fs::path octree = run("octree");
  const auto files_d = verification::snapshot_files(direct);
  const auto files_o = verification::snapshot_files(octree);
  ASSERT_EQ(files_d.size(), files_o.size());

  // t = 0: the same particles (ParticleIDs) and potentials that agree to the tree's accuracy.
  const auto d0 = verification::read_snapshot(files_d.front());
  const auto o0 = verification::read_snapshot(files_o.front());
  ASSERT_EQ(d0.id, o0.id);
  ASSERT_EQ(d0.potential.size(), d0.size());
  double e2 = 0;
  for (std::size_t i = 0; i < d0.size(); ++i) e2 += std::pow(o0.potential[i] / d0.potential[i] - 1, 2);
  EXPECT_LT(std::sqrt(e2 / static_cast<double>(d0.size())), 1e-4);

  // t = 0.8 t_ff: the collapses match particle by particle to a small fraction of the radius
  // (the octree's force error, ~3e-4, integrated over the run).
  const auto d1 = verification::read_snapshot(files_d.back());
  const auto o1 = verification::read_snapshot(files_o.back());
  ASSERT_EQ(d1.size(), o1.size());
  const auto id_o = by_id(o1);
  double worst = 0;
  for (std::size_t i = 0; i < d1.size(); ++i) {
    const std::size_t j = id_o.at(d1.id[i]);
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += std::pow(d1.position[k][i] - o1.position[k][j], 2);
    worst = std::max(worst, std::sqrt(d2));
  }
  EXPECT_LT(worst / 1.0e6, 1e-3) << "largest position difference " << worst << " m";

  // The manifests say which solver ran and how it softened (the octree's line names its 1/r
  // between the two where the CPU has AVX-512).
  for (const auto& [dir, text] : {std::pair{direct, std::string("gravity.direct: cubic-spline softening")},
                                  std::pair{octree, std::string("gravity.octree: Barnes-Hut tree, quadrupole, theta = 0.5")}}) {
    const auto manifest = nlohmann::json::parse(read_text(dir / "manifest.json"));
    bool found = false;
    for (const auto& a : manifest["approximations"]) {
      const std::string line = a.get<std::string>();
      found = found || (line.find(text) == 0 && line.find("cubic-spline softening") != std::string::npos);
    }
    EXPECT_TRUE(found) << manifest["approximations"].dump();
  }
}

TEST(GravitySolvers, AGravityOnlySceneLoadsNoHydroAndNoEos) {
  // "Model only what a scene requires": the cold collapse (no materials) loads a gravity solver,
  // the softening kernel, a timestep criterion and a placer, and allocates no hydro field.
  const fs::path out = run("octree", {"--set", "run.max_steps=1"});
  const auto manifest = nlohmann::json::parse(read_text(out / "manifest.json"));
  std::set<std::string> kinds, fields;
  for (const auto& c : manifest["components"]) kinds.insert(c["kind"].get<std::string>());
  for (const auto& f : manifest["fields"]) fields.insert(f["name"].get<std::string>());
  EXPECT_EQ(kinds, (std::set<std::string>{"gravity", "kernel", "placer", "timestep"})) << manifest["components"].dump();
  for (const char* absent : {"density", "internal_energy", "pressure", "smoothing_length", "material"})
    EXPECT_EQ(fields.count(absent), 0u) << absent;
  EXPECT_EQ(fields.count("potential"), 1u);
  EXPECT_EQ(fields.count("gravity_acceleration"), 1u);
}

TEST(GravitySolvers, OctreeOnlyKeysAreRefusedByDirect) {
  const auto r = run_cli({"check", source_path("scenarios/verification/cold_collapse.yaml").string(), "--set",
                          "physics.gravity.solver=direct", "--set", "physics.gravity.theta=0.7"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown key 'theta' in physics.gravity"), std::string::npos) << r.err;
  const auto ok = run_cli({"check", source_path("scenarios/verification/cold_collapse.yaml").string(), "--set",
                           "physics.gravity.solver=octree", "--set", "physics.gravity.theta=0.7"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(GravitySolvers, PlummerSofteningWorksWithDirectAndIsNamed) {
  const fs::path out = run("direct", {"--set", "physics.gravity.softening_kernel=plummer", "--set", "run.max_steps=2"});
  const auto manifest = nlohmann::json::parse(read_text(out / "manifest.json"));
  EXPECT_NE(manifest["approximations"].dump().find("plummer softening, eps = 50000 m (0.5 x node spacing)"),
            std::string::npos)
      << manifest["approximations"].dump();
}
