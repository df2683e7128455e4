// placer.random: uniform random nodes in a sphere or box. Exact counts, containment, centre of
// mass, uniform density, reproducibility from the seed (pinned to exact values, so that another
// standard library or machine giving other nodes fails here), and the refusals of a malformed
// request.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../../plugins/placers/random_placer.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "placer_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
using namespace ejecta::test::placer;
using ejecta::plugins::placers::RandomPlacer;
using Eigen::Vector3d;

std::string error_of(const sdk::PlacementRequest& r) {
  try {
    (void)RandomPlacer().place(r);
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(RandomPlacer, PlacesExactlyTheCountInsideTheSphere) {
  const double R = 4.0e5;
  for (std::int64_t N : {1, 2, 3, 100, 2000, 20000}) {
    const sdk::Placement p = RandomPlacer().place(counted(R, N));
    ASSERT_EQ(p.positions.size(), static_cast<std::size_t>(N));
    for (const auto& x : p.positions) ASSERT_LT(x.norm(), R) << N;
    EXPECT_LT(centre(p).norm(), 1e-12 * R) << N;
    EXPECT_NEAR(p.spacing, std::cbrt(4.0 / 3.0 * sdk::constants::pi * R * R * R / static_cast<double>(N)), 1e-12 * R);
  }
  // nodes_across = n: the lattice count round(pi n^3 / 6); 60 across: 113,097.
  EXPECT_EQ(RandomPlacer().place(across(R, 20)).positions.size(), 4189u);
  const sdk::Placement big = RandomPlacer().place(across(R, 60));
  EXPECT_EQ(big.positions.size(), 113097u);
  EXPECT_NEAR(big.spacing, std::cbrt(4.0 / 3.0 * sdk::constants::pi / 113097.0) * R, 1e-12 * R);
  for (const auto& x : big.positions) ASSERT_LT(x.norm(), R);
  EXPECT_LT(centre(big).norm(), 1e-12 * R);
}

TEST(RandomPlacer, DensityIsUniform) {
  // For uniform nodes, the fraction inside R/2 is 1/8 and the fraction in the outer shell
  // 0.9 R < r < R is 1 - 0.9^3 = 0.271 (re-centring must not thin out the surface), each within
  // 3 sigma = 3 sqrt(p (1 - p) / N); each octant holds 1/8.
  const double R = 1.0;
  constexpr std::int64_t N = 20000;
  for (std::uint64_t seed : {0u, 1u, 2u}) {
    const sdk::Placement p = RandomPlacer().place(counted(R, N, seed));
    std::int64_t inner = 0, outer = 0, octant[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (const auto& x : p.positions) {
      const double r = x.norm();
      inner += r < 0.5 * R ? 1 : 0;
      outer += r > 0.9 * R ? 1 : 0;
      ++octant[(x.x() > 0 ? 1 : 0) + (x.y() > 0 ? 2 : 0) + (x.z() > 0 ? 4 : 0)];
    }
    const auto within_3_sigma = [](std::int64_t k, double prob) {
      const double sigma = std::sqrt(prob * (1.0 - prob) / static_cast<double>(N));
      return std::abs(static_cast<double>(k) / static_cast<double>(N) - prob) < 3.0 * sigma;
    };
    EXPECT_TRUE(within_3_sigma(inner, 1.0 / 8.0)) << "seed " << seed << ": " << inner << " inside R/2";
    EXPECT_TRUE(within_3_sigma(outer, 1.0 - 0.729)) << "seed " << seed << ": " << outer << " beyond 0.9 R";
    for (int o = 0; o < 8; ++o) EXPECT_TRUE(within_3_sigma(octant[o], 1.0 / 8.0)) << "seed " << seed << " octant " << o;
  }
}

TEST(RandomPlacer, TheSeedDecidesTheNodes) {
  const double R = 1.0e6;
  const sdk::Placement a = RandomPlacer().place(counted(R, 1000, 42));
  const sdk::Placement b = RandomPlacer().place(counted(R, 1000, 42));
  const sdk::Placement c = RandomPlacer().place(counted(R, 1000, 43));
  for (std::size_t i = 0; i < a.positions.size(); ++i) ASSERT_EQ(a.positions[i], b.positions[i]);
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.positions.size(); ++i) same += a.positions[i] == c.positions[i] ? 1 : 0;
  EXPECT_EQ(same, 0u);
  // The same on every machine and standard library: integer draws of std::mt19937_64 (fixed
  // by the standard) and exactly rounded arithmetic. These are the values on x86-64 with
  // libstdc++, from GCC 12 at -O2 and at -O3 -march=native (with FMA) and from Clang at -O2
  // -march=native.
  EXPECT_EQ(a.positions[0], Vector3d(0x1.e4d5d91fb558ep+18, 0x1.037c10ffce88ep+18, 0x1.e8305bc4518f3p+18));
  EXPECT_EQ(a.positions[999], Vector3d(0x1.8bf2238bb6428p+18, 0x1.a10e60bad693ep+18, 0x1.0d5a670b2e57fp+18));
}

TEST(RandomPlacerBox, FillsTheBoxUniformly) {
  const Vector3d L(2.0, 1.0, 0.5);
  // nodes_across = n: d = L_x / n, round(V / d^3) nodes: 8 x 4 x 2.
  const sdk::Placement p = RandomPlacer().place(box(L, 8, 0));
  EXPECT_EQ(p.positions.size(), 64u);
  EXPECT_NEAR(p.spacing, 0.25, 1e-15);
  const sdk::Placement q = RandomPlacer().place(box(L, 0, 20000, 5));
  ASSERT_EQ(q.positions.size(), 20000u);
  std::int64_t left = 0;
  for (const auto& x : q.positions) {
    for (int k = 0; k < 3; ++k) ASSERT_LT(std::abs(x[k]), 0.5 * L[k]);
    left += x.x() < -0.5 ? 1 : 0;  // the first quarter of the long edge
  }
  EXPECT_LT(centre(q).norm(), 1e-14);
  EXPECT_NEAR(static_cast<double>(left) / 20000.0, 0.25, 3.0 * std::sqrt(0.25 * 0.75 / 20000.0));
  EXPECT_NEAR(q.spacing, std::cbrt(1.0 / 20000.0), 1e-15);
}

TEST(RandomPlacer, RefusesAMalformedRequest) {
  sdk::PlacementRequest both = across(1.0, 10);
  both.count = 100;
  EXPECT_EQ(error_of(both),
            "placer.random: give exactly one of `count` or `nodes_across` (> 0); got count = 100, "
            "nodes_across = 10");
  EXPECT_EQ(error_of(counted(1.0, 0)),
            "placer.random: give exactly one of `count` or `nodes_across` (> 0); got count = 0, "
            "nodes_across = 0");
  EXPECT_EQ(error_of(counted(NAN, 10)), "placer.random: the body's radius must be a finite length > 0, got nan m");
  EXPECT_EQ(error_of(box(Vector3d(1.0, 1.0, -1.0), 0, 10)),
            "placer.random: every edge of a box body must be a finite length > 0, got size[2] = -1 m");
  EXPECT_EQ(error_of(across(1.0, 20000)), "placer.random: nodes_across = 20000 would place more than 1e9 nodes");
  EXPECT_EQ(error_of(counted(1.0, 2000000000)), "placer.random: count = 2000000000 is more than 1e9 nodes");
}

TEST(RandomPlacer, HasNoParameters) { EXPECT_TRUE(RandomPlacer::schema().specs().empty()); }
