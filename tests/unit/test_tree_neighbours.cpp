// Neighbour lists from the octree (sdk::TreeNeighbours, the search hydro runs on the
// simulation's one index) against brute force, in open space and periodic boxes, and the rows
// of a subset against the full rows.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "../support/neighbour_clouds.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/tree_neighbours.hpp"

using namespace ejecta::sdk;
using namespace neighbour_clouds;

namespace {

// The rows as sets against brute force, no duplicates, and each row in tree order (ascending
// tree place), which is what the search promises instead of ascending store index.
void expect_same_sets(const NeighbourList& list, const std::vector<std::set<std::uint32_t>>& ref, const Octree& tree) {
  ASSERT_EQ(list.size(), ref.size());
  std::int64_t total = 0;
  const auto rank = tree.rank();
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const auto b = list.index.begin() + list.offset[i], e = list.index.begin() + list.offset[i + 1];
    const std::set<std::uint32_t> got(b, e);
    ASSERT_EQ(got.size(), static_cast<std::size_t>(e - b)) << "duplicates at " << i;
    EXPECT_EQ(got, ref[i]) << "particle " << i;
    EXPECT_TRUE(std::is_sorted(b, e, [&](std::uint32_t p, std::uint32_t q) { return rank[p] < rank[q]; }))
        << "row " << i << " is not in tree order";
    total += static_cast<std::int64_t>(ref[i].size());
  }
  EXPECT_EQ(list.pairs(), total);
}

void expect_exact(const Cloud& c, const Domain& d, int leaf_size) {
  const ConstVec3Span x = c.store.vec3("position");
  Octree tree;
  tree.build(x, leaf_size);
  TreeNeighbours search;
  NeighbourList list;
  {
    SCOPED_TRACE("gather");
    search.gather(tree, c.radius, {}, list, d);
    expect_same_sets(list, d.any_periodic() ? brute_periodic(x, c.radius, false, d) : brute(x, c.radius, false), tree);
  }
  {
    SCOPED_TRACE("symmetric");
    search.symmetric(tree, c.radius, {}, list, d);
    expect_same_sets(list, d.any_periodic() ? brute_periodic(x, c.radius, true, d) : brute(x, c.radius, true), tree);
  }
}

}  // namespace

TEST(TreeNeighbours, GatherAndSymmetricMatchBruteForce) {
  Cloud c = make_cloud(3000, 21);
  for (std::size_t i = 0; i < c.radius.size(); i += 97) c.radius[i] = 0.6;  // ejecta-like outliers
  c.radius[5] = 0.0;                                                        // gathers nothing
  for (int leaf : {1, 16, 64}) {
    SCOPED_TRACE("leaf size " + std::to_string(leaf));
    expect_exact(c, {}, leaf);
  }
}

TEST(TreeNeighbours, ScatteredParticlesStayExact) {
  // A dense core and a sparse halo, as after an impact: leaves of very different sizes.
  Cloud c = make_cloud(1500, 22, 0.3);
  Cloud far = make_cloud(300, 23, 20.0);
  const std::size_t n = c.radius.size();
  c.store.resize(n + 300);
  auto x = c.store.vec3("position");
  const auto y = far.store.vec3("position");
  for (std::size_t i = 0; i < 300; ++i) {
    x.set(n + i, y[i]);
    c.radius.push_back(far.radius[i] * 20);
  }
  expect_exact(c, {}, 16);
}

TEST(TreeNeighbours, PeriodicBoxesMatchBruteForce) {
  const Domain xyz = box(true, true, true, {-1.0, -0.5, 0.25}, {1.0, 0.5, 1.75});
  expect_exact(make_box_cloud(2000, 24, xyz, 0.05, 0.15), xyz, 16);
  const Domain yz = box(false, true, true, {-1.0, -0.5, 0.25}, {1.0, 0.5, 1.75});
  expect_exact(make_box_cloud(2000, 25, yz, 0.05, 0.15), yz, 16);
  // A box only a few radii wide along every axis: one leaf spans the period.
  const Domain thin = box(true, true, true, {0.0, -0.125, 1.0}, {0.35, 0.125, 1.5});
  expect_exact(make_box_cloud(800, 26, thin, 0.06, 0.12), thin, 16);
}

TEST(TreeNeighbours, RowsOfASubsetAreTheFullRowsForAnyThreadCount) {
  Cloud c = make_cloud(3000, 27);
  for (std::size_t i = 0; i < c.radius.size(); i += 89) c.radius[i] = 0.5;
  const ConstVec3Span x = c.store.vec3("position");
  Octree tree;
  tree.build(x, 16);
  TreeNeighbours search;
  NeighbourList full;
  search.symmetric(tree, c.radius, {}, full);
  const int threads = omp_get_max_threads();
  for (const auto& rows : subsets(x.n)) {
    SCOPED_TRACE(std::to_string(rows.size()) + " rows");
    for (int t : {1, std::max(2, threads)}) {
      omp_set_num_threads(t);
      NeighbourList sub;
      search.symmetric(tree, c.radius, rows, sub);
      expect_rows_match(full, rows, sub, t);
    }
  }
  // The full lists themselves, entry for entry, on one thread and on several.
  for (int t : {1, std::max(2, threads)}) {
    omp_set_num_threads(t);
    NeighbourList again;
    search.symmetric(tree, c.radius, {}, again);
    EXPECT_EQ(again.offset, full.offset);
    EXPECT_EQ(again.index, full.index);
  }
  omp_set_num_threads(threads);
}

TEST(TreeNeighbours, ARefittedTreeFindsTheMovedParticles) {
  // Built on one set of positions, refitted to moved ones (as the core's index is between
  // rebuilds): the lists are those of the new positions.
  Cloud c = make_cloud(2000, 28);
  auto x = c.store.vec3("position");
  Octree tree;
  tree.build(std::as_const(c.store).vec3("position"), 16);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> kick(0.0, 0.2);
  for (std::size_t i = 0; i < x.n; ++i) x.set(i, x[i] + Eigen::Vector3d(kick(rng), kick(rng), kick(rng)));
  tree.refit(std::as_const(c.store).vec3("position"));
  TreeNeighbours search;
  NeighbourList list;
  search.symmetric(tree, c.radius, {}, list);
  expect_same_sets(list, brute(std::as_const(c.store).vec3("position"), c.radius, true), tree);
}

TEST(TreeNeighbours, RefusesARadiusPastHalfThePeriodicBox) {
  const Domain d = box(false, true, true, {-1.0, -0.5, 0.0}, {1.0, 0.5, 4.0});
  Cloud c = make_box_cloud(100, 29, d, 0.05, 0.1);
  Octree tree;
  tree.build(c.store.vec3("position"), 16);
  c.radius[17] = 0.5;  // = L_y / 2
  TreeNeighbours search;
  NeighbourList list;
  try {
    search.gather(tree, c.radius, {}, list, d);
    ADD_FAILURE() << "a radius of half the box was accepted";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("reaches past half the periodic box along y (1.000000 m)"), std::string::npos)
        << e.what();
  }
}
