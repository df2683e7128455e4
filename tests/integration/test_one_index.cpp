// One spatial index (DESIGN.md): hydro's neighbour search, octree gravity and the analysis
// passes all use the simulation's octree, which is built once per step (the manifest counts
// every tree the process built), and the store is re-sorted into the octree's Morton order.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "ejecta/sdk/octree.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace ejecta;
namespace verification = ejecta::core::verification;
using namespace ejecta::test;

namespace {

// The quickstart (SPH, octree gravity, bound-mass) at 8 nodes across, with the clumps and
// bound-mass passes run after every step.
CommandResult run_small_impact(const fs::path& out, std::vector<std::string> extra) {
  std::vector<std::string> args{"run", std::string(EJECTA_SOURCE_DIR) + "/scenarios/quickstart.yaml", "--quiet",
                                "--out", out.string(), "--set", "bodies.target.nodes_across=8",
                                "--set", "analysis.clumps.every_steps=1", "--set", "analysis.bound-mass.every_steps=1"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args);
}

json manifest(const fs::path& out) { return json::parse(read_text(out / "manifest.json")); }

// Fraction of tree places k holding particle k: 1 for a store in the tree's Morton order.
double in_tree_order(const verification::Snapshot& s) {
  sdk::Octree tree;
  tree.build({s.position[0].data(), s.position[1].data(), s.position[2].data(), s.size()}, 16);
  std::size_t same = 0;
  for (std::size_t k = 0; k < s.size(); ++k) same += tree.order()[k] == k;
  return static_cast<double>(same) / static_cast<double>(s.size());
}

}  // namespace

TEST(OneIndex, HydroGravityAndThePassesShareOneTreeBuiltOncePerStep) {
  const fs::path out = scratch_dir() / "out";
  const auto r = run_small_impact(out, {"--set", "run.max_steps=6", "--set", "run.morton_resort=false"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = manifest(out);
  ASSERT_EQ(m["steps"], 6) << m.dump(2);
  const json& index = m["spatial_index"];
  // The rates at t = 0 and at each of the 6 steps: one build each. Gravity, hydro (density and
  // forces), clumps and bound-mass build nothing of their own: no other tree in the process.
  EXPECT_EQ(index["builds"], 7) << index.dump();
  EXPECT_EQ(index["trees_built_by_process"], index["builds"]) << index.dump();
  EXPECT_EQ(index["store_resorts"], 0) << index.dump();
  // The passes see the index refitted to the positions after the kicks: once at their start
  // and once after every step, both passes sharing it.
  EXPECT_EQ(index["refits"], 7) << index.dump();
  // And the passes did run, on that index.
  EXPECT_TRUE(fs::exists(out / "analysis" / "clumps.json"));
  EXPECT_TRUE(fs::exists(out / "analysis" / "bound-mass.json"));
}

TEST(OneIndex, TheIndexIsRefittedBetweenRebuildsWhenAsked) {
  const fs::path out = scratch_dir() / "out";
  const auto r = run_small_impact(out, {"--set", "run.max_steps=6", "--set", "run.morton_resort=false", "--set",
                                        "run.tree_rebuild_every=3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json index = manifest(out)["spatial_index"];
  // Built at t = 0 (step 0) and at steps 3 and 6; refitted at steps 1, 2, 4 and 5.
  EXPECT_EQ(index["builds"], 3) << index.dump();
  EXPECT_EQ(index["trees_built_by_process"], 3) << index.dump();
  // The manifest names the refits as an approximation in effect.
  const json approximations = manifest(out)["approximations"];
  EXPECT_NE(std::find(approximations.begin(), approximations.end(),
                      "spatial index: rebuilt every 3 steps (refitted in between)"),
            approximations.end())
      << approximations.dump();
}

TEST(OneIndex, TheStoreIsInMortonOrderAfterAResort) {
  // The placers give lattice order, far from Morton order: the first step re-sorts the store.
  const fs::path sorted = scratch_dir() / "sorted";
  const auto r = run_small_impact(sorted, {"--set", "run.max_steps=1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(manifest(sorted)["spatial_index"]["store_resorts"], 1);
  const auto files = verification::snapshot_files(sorted);
  ASSERT_GE(files.size(), 2u);
  const verification::Snapshot before = verification::read_snapshot(files.front());
  const verification::Snapshot after = verification::read_snapshot(files.back());
  ASSERT_EQ(after.step, 1);
  // Re-sorted at the start of step 1, then drifted once: still in Morton order almost
  // everywhere (the lattice order of t = 0 is not), and the same particles, by ParticleIDs.
  EXPECT_LT(in_tree_order(before), 0.5);
  EXPECT_GT(in_tree_order(after), 0.95);
  std::vector<std::int64_t> ids_before = before.id, ids_after = after.id;
  EXPECT_NE(ids_before, ids_after) << "the store was not permuted";
  std::sort(ids_before.begin(), ids_before.end());
  std::sort(ids_after.begin(), ids_after.end());
  EXPECT_EQ(ids_before, ids_after);

  // Without morton_resort the store keeps its order.
  const fs::path unsorted = scratch_dir() / "unsorted";
  ASSERT_EQ(run_small_impact(unsorted, {"--set", "run.max_steps=1", "--set", "run.morton_resort=false"}).exit_code, 0);
  const auto plain = verification::read_snapshot(verification::snapshot_files(unsorted).back());
  EXPECT_EQ(plain.id, before.id);
  EXPECT_LT(in_tree_order(plain), 0.5);
}
