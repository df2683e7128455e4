// Neighbour search against brute force, and Morton ordering.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/neighbours.hpp"
#include "../support/neighbour_clouds.hpp"

using namespace ejecta::sdk;

using namespace neighbour_clouds;

namespace {
void expect_same(const NeighbourList& list, const std::vector<std::set<std::uint32_t>>& ref) {
  ASSERT_EQ(list.size(), ref.size());
  std::int64_t total = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    std::set<std::uint32_t> got(list.index.begin() + list.offset[i], list.index.begin() + list.offset[i + 1]);
    ASSERT_EQ(got.size(), static_cast<std::size_t>(list.offset[i + 1] - list.offset[i])) << "duplicates at " << i;
    EXPECT_EQ(got, ref[i]) << "particle " << i;
    EXPECT_TRUE(std::is_sorted(list.index.begin() + list.offset[i], list.index.begin() + list.offset[i + 1]));
    total += static_cast<std::int64_t>(ref[i].size());
  }
  EXPECT_EQ(list.pairs(), total);
}

// ---- periodic boxes ----------------------------------------------------------------------------

// gather() and symmetric() against brute force; also checks that some pairs do cross the box
// faces (the test would prove little otherwise).
void expect_periodic_search_exact(const Cloud& c, double cell, const Domain& d) {
  const ConstVec3Span x = c.store.vec3("position");
  NeighbourSearch grid;
  grid.build(x, cell, d);
  NeighbourList list;
  {
    SCOPED_TRACE("gather");
    grid.gather(x, c.radius, list);
    expect_same(list, brute_periodic(x, c.radius, false, d));
  }
  {
    SCOPED_TRACE("symmetric");
    grid.symmetric(x, c.radius, list);
    const auto ref = brute_periodic(x, c.radius, true, d);
    expect_same(list, ref);
    std::int64_t across = 0;
    for (std::size_t i = 0; i < ref.size(); ++i)
      for (auto j : ref[i]) {
        EXPECT_TRUE(ref[j].count(static_cast<std::uint32_t>(i)));
        for (int k = 0; k < 3; ++k)
          if (d.periodic[k] && std::abs(x[j][k] - x[i][k]) > 0.5 * d.length(k)) {
            ++across;
            break;
          }
      }
    EXPECT_GT(across, 0) << "no pair meets across a periodic face";
  }
  // The open case must not see those pairs: periodicity changed the answer.
  NeighbourSearch open;
  open.build(x, cell);
  NeighbourList open_list;
  open.symmetric(x, c.radius, open_list);
  EXPECT_LT(open_list.pairs(), list.pairs());
}
}  // namespace

TEST(NeighbourSearch, GatherMatchesBruteForce) {
  Cloud c = make_cloud(1500, 1);
  NeighbourSearch grid;
  grid.build(c.store.vec3("position"), 0.15);
  NeighbourList list;
  grid.gather(c.store.vec3("position"), c.radius, list);
  expect_same(list, brute(c.store.vec3("position"), c.radius, false));
}

TEST(NeighbourSearch, SymmetricMatchesBruteForceAndIsSymmetric) {
  Cloud c = make_cloud(1500, 2);
  NeighbourSearch grid;
  grid.build(c.store.vec3("position"), 0.15);
  NeighbourList list;
  grid.symmetric(c.store.vec3("position"), c.radius, list);
  const auto ref = brute(c.store.vec3("position"), c.radius, true);
  expect_same(list, ref);
  for (std::size_t i = 0; i < ref.size(); ++i)
    for (auto j : ref[i]) EXPECT_TRUE(ref[j].count(static_cast<std::uint32_t>(i)));
}

TEST(NeighbourSearch, ScatteredParticlesCoarsenTheGridButStayExact) {
  Cloud c = make_cloud(400, 3);
  auto x = c.store.vec3("position");
  x.set(0, {1e4, -1e4, 3e3});  // one particle escaped far away
  NeighbourSearch grid;
  grid.build(x, 0.15);
  EXPECT_LE(grid.cells(), 4u * 400u + 64u) << "the grid stays small";
  EXPECT_GE(grid.cell_size(), 0.15);
  NeighbourList list;
  grid.gather(x, c.radius, list);
  expect_same(list, brute(x, c.radius, false));
}

TEST(NeighbourSearch, ListsDoNotDependOnTheThreadCount) {
  Cloud c = make_cloud(3000, 4);
  NeighbourSearch grid;
  grid.build(c.store.vec3("position"), 0.15);
  NeighbourList a, b;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  grid.symmetric(c.store.vec3("position"), c.radius, a);
  omp_set_num_threads(std::max(2, threads));
  grid.symmetric(c.store.vec3("position"), c.radius, b);
  omp_set_num_threads(threads);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.index, b.index);
}

TEST(NeighbourSearch, SymmetricRadiiWiderThanTheCellsStayExact) {
  Cloud c = make_cloud(100, 5, 0.2);  // dense enough that the grid keeps 0.1 cells
  NeighbourSearch grid;
  grid.build(c.store.vec3("position"), 0.1);
  NeighbourList list;
  grid.symmetric(c.store.vec3("position"), c.radius, list);
  expect_same(list, brute(c.store.vec3("position"), c.radius, true));
  EXPECT_THROW(grid.build(c.store.vec3("position"), 0.0), RuntimeError);
}

// Individual time steps: the rows of a subset are exactly those of the full symmetric lists,
// also where a few radii are far wider than the cells (the reach of an inactive particle must
// still find the active one), for a sparse subset (searched row by row) and a dense one (the
// full lists, copied out), with any thread count.
TEST(NeighbourSearch, SymmetricRowsOfASubsetMatchTheFullLists) {
  Cloud c = make_cloud(3000, 6);
  for (std::size_t i = 0; i < c.radius.size(); i += 97) c.radius[i] = 0.6;  // ejecta-like outliers
  const auto x = c.store.vec3("position");
  NeighbourSearch grid;
  grid.build(x, 0.1);
  NeighbourList full;
  grid.symmetric(x, c.radius, full);
  for (const auto& rows : subsets(x.n)) {
    SCOPED_TRACE(std::to_string(rows.size()) + " rows");
    const int threads = omp_get_max_threads();
    for (int t : {1, std::max(2, threads)}) {
      omp_set_num_threads(t);
      NeighbourList sub;
      grid.symmetric(x, c.radius, rows, sub);
      expect_rows_match(full, rows, sub, t);
    }
    omp_set_num_threads(threads);
  }
}

TEST(NeighbourSearchPeriodic, BoxPeriodicInXyzMatchesBruteForce) {
  // Not centred on the origin, and not a cube.
  const Domain d = box(true, true, true, {-1.0, -0.5, 0.25}, {1.0, 0.5, 1.75});
  Cloud c = make_box_cloud(2000, 11, d, 0.05, 0.15);
  expect_periodic_search_exact(c, 0.15, d);
}

TEST(NeighbourSearchPeriodic, BoxPeriodicInYzOnlyMatchesBruteForce) {
  const Domain d = box(false, true, true, {-1.0, -0.5, 0.25}, {1.0, 0.5, 1.75});
  Cloud c = make_box_cloud(2000, 12, d, 0.05, 0.15);
  expect_periodic_search_exact(c, 0.15, d);
  // Along the open axis x, the two faces stay apart: particles 0 (x = lower) and 1 (x just
  // below upper) are 2 m apart along x, so never neighbours whatever y and z.
  NeighbourSearch grid;
  grid.build(c.store.vec3("position"), 0.15, d);
  NeighbourList list;
  grid.symmetric(c.store.vec3("position"), c.radius, list);
  for (std::int64_t s = list.offset[0]; s < list.offset[1]; ++s) EXPECT_NE(list.index[s], 1u);
}

TEST(NeighbourSearchPeriodic, OneOrTwoOrThreeCellsAlongAnAxisGiveEachNeighbourOnce) {
  // Cells of 0.15: x 0.35 long holds 2 cells (0.175 wide), y 0.25 long holds 1, z 0.5 long 3;
  // a search 2 r < L wide then spans the whole period of x, y or z (or all but one cell), the
  // cases where a wrapped range could visit one cell twice or miss one. Radii < L_y / 2.
  const Domain d = box(true, true, true, {0.0, -0.125, 1.0}, {0.35, 0.125, 1.5});
  Cloud c = make_box_cloud(800, 13, d, 0.06, 0.12);
  {
    NeighbourSearch grid;
    grid.build(c.store.vec3("position"), 0.15, d);
    EXPECT_EQ(grid.cells(), 2u * 1u * 3u);
  }
  expect_periodic_search_exact(c, 0.15, d);
  // The same box periodic along x only, and along y only.
  for (int axis : {0, 1}) {
    SCOPED_TRACE(std::string("periodic along ") + "xyz"[axis] + " only");
    Domain one = d;
    for (int k = 0; k < 3; ++k) one.periodic[k] = k == axis;
    expect_periodic_search_exact(c, 0.15, one);
  }
}

TEST(NeighbourSearchPeriodic, RefusesARadiusPastHalfTheBox) {
  const Domain d = box(false, true, true, {-1.0, -0.5, 0.0}, {1.0, 0.5, 4.0});
  Cloud c = make_box_cloud(100, 14, d, 0.05, 0.1);
  const ConstVec3Span x = c.store.vec3("position");
  NeighbourSearch grid;
  grid.build(x, 0.6, d);
  NeighbourList list;
  c.radius[17] = 0.5;  // = L_y / 2: two images of a neighbour could both be in reach
  try {
    grid.gather(x, c.radius, list);
    ADD_FAILURE() << "a radius of half the box was accepted";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("reaches past half the periodic box along y (1.000000 m)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(grid.symmetric(x, c.radius, list), RuntimeError);
  // Just below half the box is accepted and exact.
  c.radius[17] = 0.499;
  grid.gather(x, c.radius, list);
  expect_same(list, brute_periodic(x, c.radius, false, d));
  // Along the open axis x (2 m) and the long periodic z (4 m) a radius of 0.6 is fine: only y
  // limits it.
  c.radius[17] = 0.6;
  EXPECT_THROW(grid.gather(x, c.radius, list), RuntimeError);
  Domain xz = d;
  xz.periodic[1] = false;
  xz.periodic[0] = true;
  xz.upper[0] = 3.0;  // L_x = 4
  NeighbourSearch grid_xz;
  Cloud wide = make_box_cloud(100, 15, xz, 0.05, 0.1);
  wide.radius[17] = 0.6;
  grid_xz.build(wide.store.vec3("position"), 0.6, xz);
  grid_xz.gather(wide.store.vec3("position"), wide.radius, list);
  expect_same(list, brute_periodic(wide.store.vec3("position"), wide.radius, false, xz));
}

TEST(MortonOrder, IsAPermutationThatKeepsNeighboursClose) {
  Cloud c = make_cloud(4096, 6);
  auto x = c.store.vec3("position");
  const auto order = morton_order(x);
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);
  // Mean distance between consecutive particles: random order ~ 1.3 (for a cube of side 2),
  // Morton order about the mean spacing (2 / 4096^(1/3) = 0.125) times a small factor.
  double random_gap = 0, morton_gap = 0;
  for (std::size_t i = 1; i < order.size(); ++i) {
    random_gap += (x[i] - x[i - 1]).norm();
    morton_gap += (x[order[i]] - x[order[i - 1]]).norm();
  }
  random_gap /= double(order.size() - 1);
  morton_gap /= double(order.size() - 1);
  EXPECT_GT(random_gap, 1.0);
  EXPECT_LT(morton_gap, 0.3) << "random " << random_gap;
}

TEST(MortonOrder, KeysInterleaveTheAxes) {
  ParticleStore s;
  s.declare(field::position);
  s.resize(2);
  s.vec3("position").set(0, {0, 0, 0});
  s.vec3("position").set(1, {1, 1, 1});
  const auto keys = morton_keys(s.vec3("position"));
  EXPECT_EQ(keys[0], 0u);
  EXPECT_EQ(keys[1], (std::uint64_t{1} << 63) - 1) << "all 63 bits set at the far corner";
}
