// placer.shells: concentric shells d apart, golden-spiral nodes, one random rotation per
// shell. Spacing statistics, counts, shell radii and sizes, the rotations (rigid, different per
// shell, uniformly distributed, reproducible from the seed), the box refusal and the refusals
// of a malformed request.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../../plugins/placers/shells_placer.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "placer_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
using namespace ejecta::test::placer;
using ejecta::plugins::placers::ShellsPlacer;
using Eigen::Vector3d;

ShellsPlacer unrotated() { return ShellsPlacer(sdk::Parameters({{"rotate", false}})); }

// Nearest-neighbour distance of every node (O(N^2), fine for a few 1000).
std::vector<double> nearest_neighbour(const sdk::Placement& p) {
  const auto& x = p.positions;
  std::vector<double> out(x.size(), 1e300);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double r = (x[j] - x[i]).norm();
      out[i] = std::min(out[i], r);
      out[j] = std::min(out[j], r);
    }
  return out;
}

// The shells in placement order (centre out): [begin, end) ranges of nodes of one radius.
struct Shell {
  std::size_t begin, end;
  double radius;
};
std::vector<Shell> shells_of(const sdk::Placement& p) {
  std::vector<Shell> out;
  // Shells are d apart; the centre-of-mass shift moves them off-centre by < 1e-3 d.
  const double tol = 0.1 * p.spacing;
  for (std::size_t i = 0; i < p.positions.size(); ++i) {
    const double r = p.positions[i].norm();
    if (out.empty() || std::abs(r - out.back().radius) > tol) out.push_back({i, i, r});
    out.back().end = i + 1;
  }
  return out;
}

std::string error_of(const sdk::PlacementRequest& r) {
  try {
    (void)ShellsPlacer().place(r);
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ShellsPlacer, NeighboursAreNearlyOneSpacingApart) {
  // Measured over nodes_across 2..21 and counts 5..3000 with two seeds: the closest pair is
  // 0.72 d (on the golden spirals, whose neighbours are nearer than the mean here and there),
  // the innermost tetrahedron's edge is 0.82 d; the mean nearest-neighbour distance is 0.94 to
  // 0.95 d from 500 nodes up (within a shell the spiral's neighbours are a little closer than
  // d; across shells they are at least d apart). 0.65 d leaves room without letting a
  // collision (two nodes at one place, or shells not d apart) pass.
  for (const auto& r : {across(1.0e5, 16), across(1.0e5, 17, 7), counted(1.0e5, 782), counted(1.0e5, 2000, 3)}) {
    const sdk::Placement p = ShellsPlacer().place(r);
    const std::vector<double> nn = nearest_neighbour(p);
    double lo = 1e300, mean = 0.0;
    for (const double v : nn) {
      lo = std::min(lo, v);
      mean += v;
    }
    mean /= static_cast<double>(nn.size());
    EXPECT_GT(lo, 0.65 * p.spacing) << p.positions.size();
    EXPECT_NEAR(mean, p.spacing, 0.1 * p.spacing) << p.positions.size();
  }
}

TEST(ShellsPlacer, CountsAreExact) {
  // One node per d^3: count = N gives exactly N; nodes_across = n gives round(pi n^3 / 6).
  const double R = 2.5e5;
  for (std::int64_t N : {1, 2, 3, 4, 5, 500, 782, 2000, 3001}) {
    const sdk::Placement p = ShellsPlacer().place(counted(R, N));
    EXPECT_EQ(p.positions.size(), static_cast<std::size_t>(N)) << N;
    EXPECT_NEAR(p.spacing, R * std::cbrt(4.0 * sdk::constants::pi / 3.0 / static_cast<double>(N)), 1e-12 * R) << N;
  }
  EXPECT_EQ(ShellsPlacer().place(across(R, 16)).positions.size(), 2145u);
  EXPECT_EQ(ShellsPlacer().place(across(R, 17)).positions.size(), 2572u);
  // The seed's 60 across: pi 60^3 / 6 = 113,097.3 (shells hold one node per d^3, the HCP
  // lattice sqrt(2) per d^3: 159,876).
  const sdk::Placement big = ShellsPlacer().place(across(R, 60));
  EXPECT_EQ(big.positions.size(), 113097u);
  EXPECT_EQ(big.spacing, R / 30.0);
}

TEST(ShellsPlacer, ShellsAreOneSpacingApartAndFillTheSphere) {
  const double R = 1.0e5;
  for (std::int64_t n : {16, 17}) {
    const sdk::Placement p = ShellsPlacer().place(across(R, n));
    const double d = p.spacing;
    const std::vector<Shell> shells = shells_of(p);
    // Even n: shells at (j + 1/2) d, the innermost a tetrahedron; odd n: a node at the
    // centre, shells at j d. The outermost is half a spacing inside the surface.
    const bool odd = n % 2 == 1;
    ASSERT_EQ(shells.size(), static_cast<std::size_t>(n / 2 + (odd ? 1 : 0))) << n;
    if (odd) {
      EXPECT_EQ(shells[0].end - shells[0].begin, 1u);
      EXPECT_LT(shells[0].radius, 1e-3 * d);
    }
    for (std::size_t k = odd ? 1 : 0; k < shells.size(); ++k) {
      const double expected = (static_cast<double>(k) + (odd ? 0.0 : 0.5)) * d;
      for (std::size_t i = shells[k].begin; i < shells[k].end; ++i)
        ASSERT_NEAR(p.positions[i].norm(), expected, 1e-3 * d) << n << " shell " << k;
      // A shell stands for the layer [r - d/2, r + d/2]: (4 pi r^2 + pi/3 d^2) / d^2 nodes,
      // rounded so that the total is the sphere's volume over d^3.
      const double worth = 4.0 * sdk::constants::pi * std::pow(shells[k].radius / d, 2) + sdk::constants::pi / 3.0;
      EXPECT_NEAR(static_cast<double>(shells[k].end - shells[k].begin), worth, 1.0) << n << " shell " << k;
    }
    EXPECT_NEAR(shells.back().radius, R - 0.5 * d, 1e-3 * d) << n;
    EXPECT_LT(centre(p).norm(), 1e-12 * R) << n;
  }
  // Under 4.19 nodes (R < d) there is no whole shell: the ball is the central group, 2 to 4
  // nodes at half its radius (a triangle for 3).
  const sdk::Placement small = ShellsPlacer().place(counted(R, 3));
  ASSERT_EQ(small.positions.size(), 3u);
  for (const auto& x : small.positions) EXPECT_NEAR(x.norm(), 0.5 * R, 1e-9 * R);
  EXPECT_NEAR((small.positions[0] - small.positions[1]).norm(), std::sqrt(3.0) * 0.5 * R, 1e-9 * R);
}

TEST(ShellsPlacer, EachShellHasItsOwnRotation) {
  const double R = 1.0e5;
  const sdk::Placement plain = unrotated().place(across(R, 20));
  const sdk::Placement turned = ShellsPlacer().place(across(R, 20));
  const std::vector<Shell> a = shells_of(plain), b = shells_of(turned);
  ASSERT_EQ(a.size(), 10u);
  ASSERT_EQ(b.size(), a.size());
  std::vector<Vector3d> first;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].begin, b[k].begin);
    ASSERT_EQ(a[k].end, b[k].end);
    // Unrotated, every spiral starts near its pole on +z (the innermost shell, 4 nodes, is a
    // tetrahedron instead).
    const Vector3d pole = plain.positions[a[k].begin] / a[k].radius;
    if (a[k].end - a[k].begin > 4) EXPECT_GT(pole.z(), 0.9) << "shell " << k;
    // Rotated: the same shell turned rigidly (every distance within the shell kept) ...
    for (std::size_t i = a[k].begin; i < a[k].end; ++i)
      for (std::size_t j = i + 1; j < a[k].end; ++j)
        ASSERT_NEAR((turned.positions[i] - turned.positions[j]).norm(), (plain.positions[i] - plain.positions[j]).norm(),
                    1e-9 * R);
    first.push_back(turned.positions[b[k].begin] / b[k].radius);
  }
  // ... but each by its own rotation: no two shells start in the same direction (within 5
  // degrees), and the first nodes are not all near the pole.
  for (std::size_t k = 0; k < first.size(); ++k)
    for (std::size_t l = k + 1; l < first.size(); ++l)
      EXPECT_LT(first[k].dot(first[l]), std::cos(5.0 * sdk::constants::pi / 180.0)) << k << " " << l;
  int near_pole = 0;
  for (const auto& u : first) near_pole += u.z() > 0.9 ? 1 : 0;
  EXPECT_LT(near_pole, 5);
}

TEST(ShellsPlacer, RotationsAreUniformlyDistributed) {
  // Where a rotation takes a fixed direction (the spiral's pole) is uniform on the sphere for
  // a uniformly random rotation: mean 0, mean z^2 = 1/3 (uniform Euler angles would give 1/2
  // for some axis). 200 seeds x 5 shells = 1000 directions: sigma 0.018 for a mean
  // component, 0.0094 for mean z^2.
  Vector3d mean = Vector3d::Zero();
  Vector3d mean2 = Vector3d::Zero();
  int n = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const sdk::Placement p = ShellsPlacer().place(across(1.0, 10, seed));
    for (const Shell& s : shells_of(p)) {
      const Vector3d u = p.positions[s.begin] / s.radius;
      mean += u;
      mean2 += u.cwiseProduct(u);
      ++n;
    }
  }
  ASSERT_EQ(n, 1000);
  mean /= n;
  mean2 /= n;
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(std::abs(mean[k]), 4.0 * 0.018) << k;
    EXPECT_NEAR(mean2[k], 1.0 / 3.0, 4.0 * 0.0094) << k;
  }
}

TEST(ShellsPlacer, TheSeedDecidesTheRotations) {
  const double R = 2.0e5;
  const sdk::Placement a = ShellsPlacer().place(counted(R, 2000, 11));
  const sdk::Placement b = ShellsPlacer().place(counted(R, 2000, 11));
  const sdk::Placement c = ShellsPlacer().place(counted(R, 2000, 12));
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.positions.size(), c.positions.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    ASSERT_EQ(a.positions[i], b.positions[i]);
    same += (a.positions[i] - c.positions[i]).norm() < 1e-6 * R ? 1 : 0;
  }
  EXPECT_LT(same, 10u) << "another seed turns the shells differently";
  // Without rotations the seed plays no part.
  const sdk::Placement d = unrotated().place(counted(R, 2000, 11));
  const sdk::Placement e = unrotated().place(counted(R, 2000, 12));
  for (std::size_t i = 0; i < d.positions.size(); ++i) ASSERT_EQ(d.positions[i], e.positions[i]);
}

TEST(ShellsPlacer, RefusesABoxAndAMalformedRequest) {
  sdk::PlacementRequest cube;
  cube.shape = sdk::BodyShape::box;
  cube.size = Vector3d(1.0, 1.0, 1.0);
  cube.nodes_across = 10;
  EXPECT_EQ(error_of(cube), "placer.shells: shells fill spheres; use grid or hcp for a box");
  sdk::PlacementRequest both = across(1.0, 10);
  both.count = 100;
  EXPECT_EQ(error_of(both),
            "placer.shells: give exactly one of `count` or `nodes_across` (> 0); got count = 100, "
            "nodes_across = 10");
  EXPECT_EQ(error_of(counted(1.0, -3)),
            "placer.shells: give exactly one of `count` or `nodes_across` (> 0); got count = -3, "
            "nodes_across = 0");
  EXPECT_EQ(error_of(counted(0.0, 100)), "placer.shells: the body's radius must be a finite length > 0, got 0 m");
  EXPECT_EQ(error_of(across(1.0, 20000)), "placer.shells: nodes_across = 20000 would place more than 1e9 nodes");
  EXPECT_EQ(error_of(counted(1.0, 2000000000)), "placer.shells: count = 2000000000 is more than 1e9 nodes");
}

TEST(ShellsPlacer, DeclaresRotate) {
  const sdk::ParameterSchema s = ShellsPlacer::declarations().schema();
  ASSERT_EQ(s.specs().size(), 1u);
  const sdk::ParamSpec* rotate = s.find("rotate");
  ASSERT_NE(rotate, nullptr);
  EXPECT_EQ(rotate->type, sdk::ParamType::boolean);
  EXPECT_EQ(std::get<bool>(rotate->default_value), true);
}
