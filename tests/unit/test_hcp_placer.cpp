// placer.hcp: a hexagonal close packing (ABAB) trimmed to a sphere. The neighbour shells that
// tell HCP from FCC, the seed's 60-across count, count requests, containment, centre of mass,
// the lattice origin, determinism, box bodies and the refusals of a malformed request.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../../plugins/placers/hcp_placer.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "placer_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
using namespace ejecta::test::placer;
using ejecta::plugins::placers::HcpPlacer;
using Eigen::Vector3d;

std::string error_of(const sdk::PlacementRequest& r) {
  try {
    (void)HcpPlacer().place(r);
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(HcpPlacer, InteriorNodesHaveTheHcpNeighbourShells) {
  // 16 across: 3012 nodes, 744 of them more than 3 d inside the surface, whose neighbours
  // within 2 d are all present. HCP: 12 at d, 6 at sqrt(2) d, 2 at sqrt(8/3) d, 18 at sqrt(3) d,
  // 12 at sqrt(11/3) d, 6 at 2 d. FCC would give 12, 6, 0, 24, 0, 12: the 2 at sqrt(8/3) d
  // (the node straight above and below, two layers away) are the ABAB stacking.
  const double R = 3.0e5;
  const sdk::Placement p = HcpPlacer().place(across(R, 16));
  ASSERT_EQ(p.positions.size(), 3012u);
  const double d = p.spacing;
  EXPECT_EQ(d, 2.0 * R / 16.0);
  const double shells[] = {1.0, std::sqrt(2.0), std::sqrt(8.0 / 3.0), std::sqrt(3.0), std::sqrt(11.0 / 3.0), 2.0};
  const int expected[] = {12, 6, 2, 18, 12, 6};
  std::size_t interior = 0;
  for (const auto& xi : p.positions) {
    if (xi.norm() >= R - 3.0 * d) continue;
    ++interior;
    int found[6] = {0, 0, 0, 0, 0, 0};
    int other = 0;  // distances within 2 d that are none of the shells
    for (const auto& xj : p.positions) {
      if (&xj == &xi) continue;
      const double r = (xj - xi).norm() / d;
      if (r > 2.0 * (1.0 + 1e-9)) continue;
      bool matched = false;
      for (int s = 0; s < 6; ++s)
        if (std::abs(r / shells[s] - 1.0) < 1e-9) {
          ++found[s];
          matched = true;
        }
      if (!matched) ++other;
    }
    for (int s = 0; s < 6; ++s) ASSERT_EQ(found[s], expected[s]) << "shell " << s << " of the node at " << xi.transpose();
    ASSERT_EQ(other, 0) << "a neighbour off the HCP shells (closer than d or in between) at " << xi.transpose();
  }
  EXPECT_EQ(interior, 744u);
}

TEST(HcpPlacer, SixtyNodesAcrossIsTheSeedsTarget) {
  // The seed's target: "160,000 nodes (60 nodes across)". One node per d^3 / sqrt(2):
  // sqrt(2) pi 60^3 / 6 = 159,944; the lattice about an octahedral hole holds 159,876.
  const double R = 6.0e5;
  const sdk::Placement p = HcpPlacer().place(across(R, 60));
  EXPECT_EQ(p.positions.size(), 159876u);
  EXPECT_NEAR(static_cast<double>(p.positions.size()), 160000.0, 0.05 * 160000.0);
  EXPECT_EQ(p.spacing, R / 30.0);
  EXPECT_LT(max_radius(p), R);
  EXPECT_LT(centre(p).norm(), 1e-12 * R);
}

TEST(HcpPlacer, NodesAcrossPutsAnOctahedralHoleAtTheCentre) {
  // No node at the centre: the six nearest form an octahedron at d / sqrt(2); the set is
  // symmetric under x -> -x (a centre of inversion), so its centre of mass is the origin.
  const double R = 1.0e5;
  for (std::int64_t n : {10, 11, 20}) {
    const sdk::Placement p = HcpPlacer().place(across(R, n));
    const double d = p.spacing;
    std::vector<double> r;
    for (const auto& x : p.positions) r.push_back(x.norm());
    std::sort(r.begin(), r.end());
    for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(r[k], d / std::sqrt(2.0), 1e-12 * R) << n;
    EXPECT_GT(r[6], 1.1 * d / std::sqrt(2.0)) << n;
    EXPECT_LT(r.back(), R) << n;
    EXPECT_LT(centre(p).norm(), 1e-12 * R) << n;
    // The mirror image of every node is a node: the walk is symmetric, so pair i with N-1-i.
    const auto N = p.positions.size();
    for (std::size_t i = 0; i < N; ++i)
      ASSERT_LT((p.positions[i] + p.positions[N - 1 - i]).norm(), 1e-9 * R) << n << " node " << i;
  }
  // Small bodies: 2 across is that octahedron; 1 across is the single node at the centre.
  EXPECT_EQ(HcpPlacer().place(across(R, 2)).positions.size(), 6u);
  const sdk::Placement one = HcpPlacer().place(across(R, 1));
  ASSERT_EQ(one.positions.size(), 1u);
  EXPECT_EQ(one.positions[0], Vector3d::Zero());
  EXPECT_EQ(one.spacing, 2.0 * R);
}

TEST(HcpPlacer, CountRequestComesClose) {
  // Exact counts (deterministic); the closest of five symmetric lattice origins. See the
  // header for the accuracy over ranges of N.
  const double R = 2.5e5;
  const std::pair<std::int64_t, std::size_t> cases[] = {{500, 501}, {2000, 2004}, {3000, 3002}, {10000, 10002}, {160000, 160006}};
  for (const auto& [N, got] : cases) {
    const sdk::Placement p = HcpPlacer().place(counted(R, N));
    EXPECT_EQ(p.positions.size(), got) << N;
    EXPECT_NEAR(static_cast<double>(p.positions.size()), static_cast<double>(N), 0.0025 * static_cast<double>(N)) << N;
    const double d0 = std::cbrt(std::sqrt(2.0) * 4.0 * sdk::constants::pi * R * R * R / 3.0 / static_cast<double>(N));
    EXPECT_NEAR(p.spacing, d0, 0.02 * d0) << N;
    EXPECT_LT(max_radius(p), R) << N;
    EXPECT_LT(centre(p).norm(), 1e-12 * R) << N;
  }
  // The spacing is the nearest-neighbour distance for every node.
  const sdk::Placement p = HcpPlacer().place(counted(R, 2000));
  const auto [lo, hi] = nearest_neighbour_range(p);
  EXPECT_NEAR(lo, p.spacing, 1e-12 * p.spacing);
  EXPECT_NEAR(hi, p.spacing, 1e-12 * p.spacing);
  // Small counts are met exactly, down to one node.
  for (std::int64_t N : {1, 2, 5, 100}) EXPECT_EQ(HcpPlacer().place(counted(R, N)).positions.size(), static_cast<std::size_t>(N));
}

TEST(HcpPlacer, NoNodeSitsOnTheSurface) {
  // The spacing is put in the middle of the range that gives the count: the outermost node
  // is well inside the surface, and a slightly smaller sphere holds the same nodes.
  const double R = 1.0;
  for (std::int64_t N : {500, 2000, 10000}) {
    const sdk::Placement p = HcpPlacer().place(counted(R, N));
    EXPECT_LT(max_radius(p), R * (1.0 - 1e-6)) << N;
  }
}

TEST(HcpPlacer, IsDeterministic) {
  for (const auto& r : {across(3.0e5, 20), counted(3.0e5, 3000)}) {
    const sdk::Placement a = HcpPlacer().place(r);
    const sdk::Placement b = HcpPlacer().place(r);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    EXPECT_EQ(a.spacing, b.spacing);
    for (std::size_t i = 0; i < a.positions.size(); ++i) ASSERT_EQ(a.positions[i], b.positions[i]);
  }
}

TEST(HcpPlacer, RefusesAMalformedRequest) {
  sdk::PlacementRequest both = across(1.0, 10);
  both.count = 100;
  EXPECT_EQ(error_of(both),
            "placer.hcp: give exactly one of `count` or `nodes_across` (> 0); got count = 100, "
            "nodes_across = 10");
  EXPECT_EQ(error_of(counted(1.0, 0)),
            "placer.hcp: give exactly one of `count` or `nodes_across` (> 0); got count = 0, "
            "nodes_across = 0");
  EXPECT_EQ(error_of(counted(-1.0, 100)), "placer.hcp: the body's radius must be a finite length > 0, got -1 m");
  EXPECT_EQ(error_of(counted(INFINITY, 100)), "placer.hcp: the body's radius must be a finite length > 0, got inf m");
  EXPECT_EQ(error_of(across(1.0, 2000)), "placer.hcp: nodes_across = 2000 would place more than 1e9 nodes");
  EXPECT_EQ(error_of(counted(1.0, 2000000000)), "placer.hcp: count = 2000000000 is more than 1e9 nodes");
  EXPECT_EQ(error_of(box(Vector3d(1.0, 0.0, 1.0), 10)),
            "placer.hcp: every edge of a box body must be a finite length > 0, got size[1] = 0 m");
  EXPECT_EQ(error_of(box(Vector3d(1.0, 1.0, 1.0), 2000)), "placer.hcp: the box would hold more than 1e9 nodes");
  // A slab thinner than the layers about its mid-plane (at +-sqrt(1/6) d) holds nothing.
  EXPECT_EQ(error_of(box(Vector3d(1.0, 1.0, 0.05), 10)),
            "placer.hcp: the box (1 x 1 x 0.05 m) holds no node at spacing 0.1 m (an edge of about one "
            "spacing or less)");
}

TEST(HcpPlacer, HasNoParameters) { EXPECT_TRUE(HcpPlacer::schema().specs().empty()); }

TEST(HcpPlacerBox, FillsTheBoxWithTheLattice) {
  const Vector3d L(1.0, 1.0, 1.0);
  const sdk::Placement p = HcpPlacer().place(box(L, 10));
  EXPECT_EQ(p.spacing, 0.1);
  // sqrt(2) V / d^3 = 1414 nodes in the bulk; the faces lose about half a spacing each.
  EXPECT_EQ(p.positions.size(), 1368u);
  for (const auto& x : p.positions)
    for (int k = 0; k < 3; ++k) ASSERT_LT(std::abs(x[k]), 0.5 * L[k]);
  EXPECT_LT(centre(p).norm(), 1e-14);
  const auto [lo, hi] = nearest_neighbour_range(p);
  EXPECT_NEAR(lo, 0.1, 1e-12);
  EXPECT_NEAR(hi, 0.1, 1e-12);
  // The box is filled out to within a spacing of every face.
  for (int k = 0; k < 3; ++k) {
    double top = 0.0;
    for (const auto& x : p.positions) top = std::max(top, x[k]);
    EXPECT_GT(top, 0.5 * L[k] - 0.1) << "axis " << k;
  }
}

TEST(HcpPlacerBox, CountComesClose) {
  // Whole rows and layers at a time: within a few per cent.
  const Vector3d L(2.0, 1.0, 0.5);
  for (const auto& [N, got] : {std::pair<std::int64_t, std::size_t>{500, 496}, {1000, 990}}) {
    const sdk::Placement p = HcpPlacer().place(box(L, 0, N));
    EXPECT_EQ(p.positions.size(), got) << N;
    EXPECT_NEAR(static_cast<double>(p.positions.size()), static_cast<double>(N), 0.03 * static_cast<double>(N));
    for (const auto& x : p.positions)
      for (int k = 0; k < 3; ++k) ASSERT_LT(std::abs(x[k]), 0.5 * L[k]);
    const auto [lo, hi] = nearest_neighbour_range(p);
    EXPECT_NEAR(lo, p.spacing, 1e-12);
  }
}
