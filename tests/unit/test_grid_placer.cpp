// placer.grid: a simple cubic lattice trimmed to a sphere. Count, containment, centre of mass,
// spacing, determinism, and the refusals of a malformed request. Box bodies: a cell-centred
// lattice filling the box, so that boxes side by side (or a box and its periodic image) tile
// without overlap or gap.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "../../plugins/placers/grid_placer.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "placer_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
using namespace ejecta::test::placer;
using ejecta::plugins::placers::GridPlacer;
using Eigen::Vector3d;

sdk::PlacementRequest box_across(const Vector3d& size, std::int64_t n) {
  sdk::PlacementRequest r;
  r.shape = sdk::BodyShape::box;
  r.size = size;
  r.nodes_across = n;
  return r;
}
sdk::PlacementRequest box_counted(const Vector3d& size, std::int64_t n) {
  sdk::PlacementRequest r;
  r.shape = sdk::BodyShape::box;
  r.size = size;
  r.count = n;
  return r;
}

// The distinct values of coordinate k, ascending (positions on a lattice repeat them exactly).
std::vector<double> coordinates(const sdk::Placement& p, int k) {
  std::set<double> v;
  for (const auto& x : p.positions) v.insert(x[k]);
  return {v.begin(), v.end()};
}

// Checks that coordinate k takes n values, -L/2 + (i + 1/2) L/n: the cell-centred lattice.
void expect_cell_centred(const sdk::Placement& p, int k, double L, std::int64_t n) {
  const std::vector<double> c = coordinates(p, k);
  ASSERT_EQ(c.size(), static_cast<std::size_t>(n)) << "axis " << k;
  const double d = L / static_cast<double>(n);
  EXPECT_NEAR(c.front(), -0.5 * L + 0.5 * d, 1e-12 * L) << "axis " << k;
  EXPECT_NEAR(c.back(), 0.5 * L - 0.5 * d, 1e-12 * L) << "axis " << k;
  for (std::size_t i = 1; i < c.size(); ++i) EXPECT_NEAR(c[i] - c[i - 1], d, 1e-12 * L) << "axis " << k;
}

std::string error_of(const sdk::PlacementRequest& r) {
  try {
    (void)GridPlacer().place(r);
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(GridPlacer, TwentyNodesAcross) {
  const double R = 5.0e5;
  const sdk::Placement p = GridPlacer().place(across(R, 20));
  const auto n = static_cast<double>(p.positions.size());
  // 4/3 pi 10^3 = 4188.8 cells of the sphere's volume; the lattice's count is exact and fixed.
  EXPECT_EQ(p.positions.size(), 4224u);
  EXPECT_NEAR(n, 4.0 / 3.0 * sdk::constants::pi * 1000.0, 0.02 * n);
  EXPECT_EQ(p.spacing, 2.0 * R / 20.0);
  EXPECT_LE(max_radius(p), R);
  EXPECT_LT(centre(p).norm(), 1e-9 * R);
  // Even n: the origin lies at a cell centre, so the nearest nodes are at sqrt(3) d / 2.
  double r_min = 1e300;
  for (const auto& x : p.positions) r_min = std::min(r_min, x.norm());
  EXPECT_NEAR(r_min, std::sqrt(3.0) * 0.5 * p.spacing, 1e-12 * R);
  // n nodes along an axis through cell centres: the widest row spans (n-1) d.
  double x_max = 0.0;
  for (const auto& x : p.positions) x_max = std::max(x_max, x.x());
  EXPECT_NEAR(x_max, 9.5 * p.spacing, 1e-12 * R);
}

TEST(GridPlacer, OddNodesAcrossPutsANodeAtTheCentre) {
  const double R = 1.0;
  const sdk::Placement p = GridPlacer().place(across(R, 11));
  bool centre_node = false;
  for (const auto& x : p.positions) centre_node = centre_node || x.norm() < 1e-12;
  EXPECT_TRUE(centre_node);
  EXPECT_LE(max_radius(p), R);
  const sdk::Placement one = GridPlacer().place(across(R, 1));
  ASSERT_EQ(one.positions.size(), 1u);
  EXPECT_EQ(one.positions[0], Vector3d::Zero());
  EXPECT_EQ(one.spacing, 2.0);
}

TEST(GridPlacer, NearestNeighbourDistanceIsTheSpacing) {
  for (std::int64_t n : {20, 15}) {
    const sdk::Placement p = GridPlacer().place(across(7.0e4, n));
    const auto [lo, hi] = nearest_neighbour_range(p);
    EXPECT_NEAR(lo, p.spacing, 1e-12 * p.spacing) << n;
    EXPECT_NEAR(hi, p.spacing, 1e-12 * p.spacing) << n;
  }
}

TEST(GridPlacer, IsDeterministic) {
  const sdk::Placement a = GridPlacer().place(across(3.0e5, 20));
  const sdk::Placement b = GridPlacer().place(across(3.0e5, 20));
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) ASSERT_EQ(a.positions[i], b.positions[i]);
  const sdk::Placement c = GridPlacer().place(counted(3.0e5, 3000));
  const sdk::Placement d = GridPlacer().place(counted(3.0e5, 3000));
  ASSERT_EQ(c.positions.size(), d.positions.size());
  EXPECT_EQ(c.spacing, d.spacing);
  for (std::size_t i = 0; i < c.positions.size(); ++i) ASSERT_EQ(c.positions[i], d.positions[i]);
}

TEST(GridPlacer, CountRequestComesClose) {
  const double R = 2.5e5;
  for (std::int64_t N : {100, 2000, 5000, 160000}) {
    const sdk::Placement p = GridPlacer().place(counted(R, N));
    const auto n = static_cast<double>(p.positions.size());
    // At 100 nodes the lattice's shells are coarse (the nearest counts are 88, 93 and 123).
    const double tolerance = N < 1000 ? 0.1 : 0.03;
    EXPECT_NEAR(n, static_cast<double>(N), tolerance * static_cast<double>(N)) << N;
    const double d0 = std::cbrt(4.0 * sdk::constants::pi * R * R * R / 3.0 / static_cast<double>(N));
    EXPECT_NEAR(p.spacing, d0, 0.05 * d0) << N;
    EXPECT_LE(max_radius(p), R) << N;
    EXPECT_LT(centre(p).norm(), 1e-9 * R) << N;
  }
  // Large counts come much closer than the tolerance above.
  const sdk::Placement big = GridPlacer().place(counted(R, 160000));
  EXPECT_NEAR(static_cast<double>(big.positions.size()), 160000.0, 160.0);
  const sdk::Placement p = GridPlacer().place(counted(R, 2000));
  const auto [lo, hi] = nearest_neighbour_range(p);
  EXPECT_NEAR(lo, p.spacing, 1e-12 * p.spacing);
  EXPECT_NEAR(hi, p.spacing, 1e-12 * p.spacing);
  EXPECT_EQ(GridPlacer().place(counted(R, 1)).positions.size(), 1u);
}

TEST(GridPlacer, RefusesAMalformedRequest) {
  sdk::PlacementRequest both = across(1.0, 10);
  both.count = 100;
  EXPECT_EQ(error_of(both),
            "placer.grid: give exactly one of `count` or `nodes_across` (> 0); got count = 100, "
            "nodes_across = 10");
  EXPECT_EQ(error_of(counted(1.0, 0)),
            "placer.grid: give exactly one of `count` or `nodes_across` (> 0); got count = 0, "
            "nodes_across = 0");
  EXPECT_NE(error_of(counted(1.0, -5)).find("count = -5"), std::string::npos);
  EXPECT_EQ(error_of(counted(0.0, 100)),
            "placer.grid: the body's radius must be a finite length > 0, got 0 m");
  EXPECT_EQ(error_of(counted(NAN, 100)),
            "placer.grid: the body's radius must be a finite length > 0, got nan m");
  EXPECT_NE(error_of(across(1.0, 100000)).find("more than 1e9 nodes"), std::string::npos);
}

TEST(GridPlacer, HasNoParameters) { EXPECT_TRUE(GridPlacer::schema().specs().empty()); }

TEST(GridPlacerBox, NodesAcrossGivesNxNyNzNodes) {
  // d = L_x / nodes_across = 0.25 m: 8 x 4 x 2 nodes.
  const Vector3d L(2.0, 1.0, 0.5);
  const sdk::Placement p = GridPlacer().place(box_across(L, 8));
  EXPECT_EQ(p.positions.size(), 8u * 4u * 2u);
  EXPECT_NEAR(p.spacing, 0.25, 1e-15);
  expect_cell_centred(p, 0, 2.0, 8);
  expect_cell_centred(p, 1, 1.0, 4);
  expect_cell_centred(p, 2, 0.5, 2);
  // Every node once, all inside the box, centre of mass at the origin.
  std::set<std::tuple<double, double, double>> unique;
  for (const auto& x : p.positions) {
    unique.emplace(x.x(), x.y(), x.z());
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(x[k]), 0.5 * L[k]);
  }
  EXPECT_EQ(unique.size(), p.positions.size());
  EXPECT_LT(centre(p).norm(), 1e-14);
  const auto [lo, hi] = nearest_neighbour_range(p);
  EXPECT_NEAR(lo, 0.25, 1e-12);
  EXPECT_NEAR(hi, 0.25, 1e-12);
  // A single node across: the one node at the centre of each edge's only cell.
  const sdk::Placement one = GridPlacer().place(box_across(Vector3d(1.0, 1.0, 1.0), 1));
  ASSERT_EQ(one.positions.size(), 1u);
  EXPECT_EQ(one.positions[0], Vector3d::Zero());
}

TEST(GridPlacerBox, CountGivesNxNyNzNodes) {
  // count N: d = (V / N)^(1/3). V = 1 m^3, N = 64 -> d = 0.25 m, the same 8 x 4 x 2.
  const Vector3d L(2.0, 1.0, 0.5);
  const sdk::Placement p = GridPlacer().place(box_counted(L, 64));
  EXPECT_EQ(p.positions.size(), 64u);
  expect_cell_centred(p, 0, 2.0, 8);
  expect_cell_centred(p, 1, 1.0, 4);
  expect_cell_centred(p, 2, 0.5, 2);
  // A count that the box cannot hold exactly: V = 2 m^3, N = 500 -> d = 0.1587 m; the edges
  // hold round(2 / d) = 13, round(1 / d) = 6 and 6 nodes: 468 nodes, each edge cell-centred.
  const Vector3d M(2.0, 1.0, 1.0);
  const sdk::Placement q = GridPlacer().place(box_counted(M, 500));
  EXPECT_EQ(q.positions.size(), 13u * 6u * 6u);
  expect_cell_centred(q, 0, 2.0, 13);
  expect_cell_centred(q, 1, 1.0, 6);
  expect_cell_centred(q, 2, 1.0, 6);
  EXPECT_NEAR(q.spacing, std::cbrt(2.0 / 468.0), 1e-15);
}

TEST(GridPlacerBox, AnEdgeThatIsNotAMultipleOfTheSpacingStillFillsTheBox) {
  // d = 0.1 m along x; y = 0.33 m holds round(3.3) = 3 nodes 0.11 m apart, still reaching
  // -L/2 + d_y/2 and L/2 - d_y/2.
  const sdk::Placement p = GridPlacer().place(box_across(Vector3d(1.0, 0.33, 1.0), 10));
  EXPECT_EQ(p.positions.size(), 10u * 3u * 10u);
  expect_cell_centred(p, 0, 1.0, 10);
  expect_cell_centred(p, 1, 0.33, 3);
  expect_cell_centred(p, 2, 1.0, 10);
}

TEST(GridPlacerBox, TwoBoxesSideBySideTileWithoutOverlap) {
  // Two 1 m cubes, one centred at x = -0.5 and one at x = +0.5, each with 6 nodes across: the
  // union is exactly the 2 x 1 x 1 m box with 12 nodes along x: no node twice, no gap at the
  // shared face x = 0, the spacing unbroken across it.
  const sdk::Placement a = GridPlacer().place(box_across(Vector3d(1.0, 1.0, 1.0), 6));
  const sdk::Placement whole = GridPlacer().place(box_across(Vector3d(2.0, 1.0, 1.0), 12));
  sdk::Placement both;
  for (const auto& x : a.positions) both.positions.push_back(x - Vector3d(0.5, 0, 0));
  for (const auto& x : a.positions) both.positions.push_back(x + Vector3d(0.5, 0, 0));
  ASSERT_EQ(both.positions.size(), whole.positions.size());
  const double tol = 1e-12;
  const auto key = [tol](const Vector3d& x) {
    return std::make_tuple(std::llround(x.x() / tol), std::llround(x.y() / tol), std::llround(x.z() / tol));
  };
  std::set<std::tuple<long long, long long, long long>> expected, got;
  for (const auto& x : whole.positions) expected.insert(key(x));
  for (const auto& x : both.positions) got.insert(key(x));
  EXPECT_EQ(got.size(), both.positions.size()) << "a node placed twice";
  EXPECT_EQ(got, expected);
  const auto [lo, hi] = nearest_neighbour_range(both);
  EXPECT_NEAR(lo, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(hi, 1.0 / 6.0, 1e-12);
  // The same holds for a box and its periodic image: the last node and the first node of the
  // next image are one spacing apart along each axis.
  for (int k = 0; k < 3; ++k) {
    const std::vector<double> c = coordinates(a, k);
    EXPECT_NEAR(c.front() + 1.0 - c.back(), 1.0 / 6.0, 1e-12) << "axis " << k;
  }
}

TEST(GridPlacerBox, RefusesNonPositiveEdges) {
  EXPECT_EQ(error_of(box_across(Vector3d(1.0, 0.0, 1.0), 10)),
            "placer.grid: every edge of a box body must be a finite length > 0, got size[1] = 0 m");
  EXPECT_EQ(error_of(box_counted(Vector3d(-2.0, 1.0, 1.0), 100)),
            "placer.grid: every edge of a box body must be a finite length > 0, got size[0] = -2 m");
  EXPECT_EQ(error_of(box_counted(Vector3d(1.0, 1.0, NAN), 100)),
            "placer.grid: every edge of a box body must be a finite length > 0, got size[2] = nan m");
  // An unset size (all zero) is the first edge's error; the radius plays no part in a box.
  EXPECT_NE(error_of(box_counted(Vector3d::Zero(), 100)).find("size[0] = 0 m"), std::string::npos);
  sdk::PlacementRequest with_radius = box_across(Vector3d(1.0, 1.0, 1.0), 4);
  EXPECT_EQ(error_of(with_radius), "(no error)");
  // Exactly one of count or nodes_across, as for spheres.
  sdk::PlacementRequest both = box_across(Vector3d(1.0, 1.0, 1.0), 4);
  both.count = 64;
  EXPECT_NE(error_of(both).find("give exactly one of `count` or `nodes_across`"), std::string::npos);
  EXPECT_NE(error_of(box_across(Vector3d(1.0, 1.0, 1.0), 2000)).find("more than 1e9 nodes"), std::string::npos);
}
