// Placement-quality metrics (core/tools/include/ejecta/tools/placement_quality.hpp) against values
// computed independently here: a simple cubic lattice (spacing, brute-force neighbour counts,
// the lattice sum of the M4 kernel written out by hand, the surface deficit of a half-space),
// uniform random points (large density scatter), and settling() on states with known v_rms and
// known radius change.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "../../plugins/kernels/kernel_catalogue.hpp"
#include "ejecta/tools/placement_quality.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"

namespace {

namespace core = ejecta::core;
namespace sdk = ejecta::sdk;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// The M4 cubic spline written out (Monaghan 1992): W = f(r/h) / (pi h^3), support 2h. Kept
// independent of sdk::KernelTable on purpose.
double m4(double r, double h) {
  const double q = r / h;
  const double f = q < 1 ? 1 - 1.5 * q * q + 0.75 * q * q * q : q < 2 ? 0.25 * (2 - q) * (2 - q) * (2 - q) : 0.0;
  return f / (kPi * h * h * h);
}

struct Body {
  std::vector<double> x, y, z, m;
  core::PlacementNodes nodes(double radius, double rho) const {
    core::PlacementNodes n;
    n.position = sdk::ConstVec3Span(x.data(), y.data(), z.data(), x.size());
    n.mass = m;
    n.uniform_density = rho;
    n.radius = radius;
    return n;
  }
  void add(double px, double py, double pz, double mass) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    m.push_back(mass);
  }
  std::size_t size() const { return x.size(); }
};

// A cell-centred simple cubic lattice of spacing d, `across` nodes along each axis, trimmed to
// the sphere of radius across * d / 2 about the origin; node mass rho d^3.
Body cubic_lattice(int across, double d, double rho) {
  Body b;
  const double radius = 0.5 * across * d;
  for (int i = 0; i < across; ++i)
    for (int j = 0; j < across; ++j)
      for (int k = 0; k < across; ++k) {
        const double px = (i - 0.5 * (across - 1)) * d, py = (j - 0.5 * (across - 1)) * d,
                     pz = (k - 0.5 * (across - 1)) * d;
        if (px * px + py * py + pz * pz <= radius * radius) b.add(px, py, pz, rho * d * d * d);
      }
  return b;
}

TEST(PlacementQuality, CubicLatticeSpacingNeighboursAndLatticeSum) {
  const int across = 24;
  const double d = 2.0, rho = 3.0, h = 1.2 * d;  // support 2.4 d: no lattice distance on the edge
  const double radius = 0.5 * across * d;
  const Body b = cubic_lattice(across, d, rho);
  std::vector<double> hs(b.size(), h);
  core::PlacementNodes nodes = b.nodes(radius, rho);
  nodes.smoothing_length = hs;
  const sdk::KernelTable kernel = ejecta::plugins::kernels::cubic_spline();
  const core::PlacementQuality q = core::measure_placement(nodes, kernel);

  ASSERT_EQ(q.nodes, static_cast<std::int64_t>(b.size()));
  EXPECT_NEAR(q.spacing_mean, d, 1e-12 * d);
  EXPECT_LT(q.spacing_cv, 1e-12);

  // Neighbour counts by brute force: every pair, |x_i - x_j| < 2h.
  std::int64_t lo = 1 << 30, hi = 0, total = 0;
  std::vector<std::int64_t> count(b.size(), 0);
  for (std::size_t i = 0; i < b.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (i == j) continue;
      const double dx = b.x[i] - b.x[j], dy = b.y[i] - b.y[j], dz = b.z[i] - b.z[j];
      if (std::sqrt(dx * dx + dy * dy + dz * dz) < 2 * h) ++count[i];
    }
    lo = std::min(lo, count[i]);
    hi = std::max(hi, count[i]);
    total += count[i];
  }
  EXPECT_EQ(q.neighbours_min, lo);
  EXPECT_EQ(q.neighbours_max, hi);
  EXPECT_DOUBLE_EQ(q.neighbours_mean, static_cast<double>(total) / static_cast<double>(b.size()));
  // An interior node sees the lattice vectors with 0 < |k|^2 <= 5 (2.4^2 = 5.76): 6 + 12 + 8 + 6 + 24.
  EXPECT_EQ(hi, 56);

  // Bulk nodes (r < 0.7 R = 8.4 d) lie more than 2h = 2.4 d inside the surface: every one has
  // the full lattice neighbourhood, so rho / rho_0 - 1 is the lattice sum of the kernel minus one
  // for each of them, with no scatter.
  double lattice_sum = 0.0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k)
        lattice_sum += d * d * d * m4(d * std::sqrt(static_cast<double>(i * i + j * j + k * k)), h);
  ASSERT_GT(q.bulk.nodes, 1000);
  EXPECT_NEAR(q.bulk.bias, lattice_sum - 1.0, 1e-12);
  EXPECT_LT(q.bulk.scatter, 1e-13);
  EXPECT_NE(lattice_sum, 1.0);  // the lattice sum is not the continuum integral (a few 1e-3 off)
  EXPECT_LT(std::fabs(lattice_sum - 1.0), 1e-2);

  // The radial profile: 20 bins over [0, 1], holding every node.
  ASSERT_EQ(q.profile.size(), 20u);
  std::int64_t in_bins = 0;
  for (const auto& bin : q.profile) {
    in_bins += bin.nodes;
    if (bin.nodes == 0) continue;
    EXPECT_GE(bin.mean_radius, bin.r_lo);  // where its nodes are (none lies beyond R here)
    EXPECT_LT(bin.mean_radius, bin.r_hi);
  }
  EXPECT_EQ(in_bins, q.nodes);
  EXPECT_NEAR(q.profile[5].mean_error, lattice_sum - 1.0, 1e-12);  // r/R in [0.25, 0.3): bulk
  EXPECT_LT(q.profile.back().mean_error, -0.1);                    // the outermost bin: kernels cut off
}

// The surface layer (R - r < h) lacks the kernel mass beyond the surface. For a flat surface at
// depth z = q h the missing fraction is F(q) = int_{z' > q h} W dV (F(0) = 1/2, F(1) = 1/30 for
// M4); nodes spread evenly in depth over [0, h) then lack the mean of F over q in [0, 1), 0.2155
// (computed below by quadrature). A sphere is convex, so a kernel near its surface loses at least
// the half-space's share (a few per cent more at R = 10 h); the lattice sum and the uneven depths
// of a trimmed lattice's outer nodes move the mean by a few 1e-3 to 1e-2. The measured deficit
// (-0.228 at R = 8.3 h, 20 nodes across; -0.2155 at R = 16.7 h, 40 across: the half-space value,
// curvature gone) must lie between the half-space value minus 0.04 and that value plus 0.01.
TEST(PlacementQuality, SurfaceDeficitOfALattice) {
  // F(q) for the M4 kernel with h = 1: the mass beyond a plane at distance a from the centre,
  // F(a) = int_a^2 dz int_z^2 2 pi r W(r) dr (midpoint rules).
  auto beyond_plane = [](double a) {
    const int n = 200;
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      const double z = a + (2 - a) * (i + 0.5) / n;
      double shell = 0.0;
      for (int k = 0; k < n; ++k) {
        const double r = z + (2 - z) * (k + 0.5) / n;
        shell += 2 * kPi * r * m4(r, 1.0) * (2 - z) / n;
      }
      total += shell * (2 - a) / n;
    }
    return total;
  };
  EXPECT_NEAR(beyond_plane(0.0), 0.5, 1e-5);
  EXPECT_NEAR(beyond_plane(1.0), 1.0 / 30.0, 1e-5);
  double planar = 0.0;
  const int depths = 50;
  for (int i = 0; i < depths; ++i) planar += beyond_plane((i + 0.5) / depths) / depths;
  EXPECT_NEAR(planar, 0.2155, 1e-3);

  const sdk::KernelTable kernel = ejecta::plugins::kernels::cubic_spline();
  for (int across : {20, 40}) {
    const double d = 1.0, h = 1.2 * d, radius = 0.5 * across * d;
    const Body b = cubic_lattice(across, d, 1.0);
    std::vector<double> hs(b.size(), h);
    core::PlacementNodes nodes = b.nodes(radius, 1.0);
    nodes.smoothing_length = hs;
    const core::PlacementQuality q = core::measure_placement(nodes, kernel);
    SCOPED_TRACE("across = " + std::to_string(across) + ", surface bias " + std::to_string(q.surface.bias));
    ASSERT_GT(q.surface.nodes, 100);
    EXPECT_LT(q.surface.bias, -planar + 0.01);
    EXPECT_GT(q.surface.bias, -planar - 0.04);
    EXPECT_GT(q.surface.scatter, 0.05);  // depth in the layer ranges over [0, h): a wide spread
  }
}

TEST(PlacementQuality, UniformRandomPointsScatterWidely) {
  const double radius = 10.0, rho = 1.0;
  const std::size_t n = 8000;
  const double m = rho * 4.0 / 3.0 * kPi * radius * radius * radius / static_cast<double>(n);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-radius, radius);
  Body b;
  while (b.size() < n) {
    const double px = u(rng), py = u(rng), pz = u(rng);
    if (px * px + py * py + pz * pz <= radius * radius) b.add(px, py, pz, m);
  }
  const sdk::KernelTable kernel = ejecta::plugins::kernels::cubic_spline();
  // h = eta (m / rho)^(1/3) derived from the expected density (no smoothing lengths given).
  const core::PlacementQuality q = core::measure_placement(b.nodes(radius, rho), kernel);
  EXPECT_NEAR(q.h_mean, kernel.eta() * std::cbrt(m / rho), 1e-12);
  EXPECT_GT(q.bulk.scatter, 0.10);
  // A Poisson set: nearest-neighbour distances spread widely (CV = sqrt(Gamma(5/3) /
  // Gamma(4/3)^2 - 1) = 0.363 in an unbounded medium, a little more with the surface nodes) and
  // the mean neighbour count is the kernel's 4/3 pi (2 eta)^3 ~ 57.9, less at the surface.
  EXPECT_GT(q.spacing_cv, 0.33);
  EXPECT_LT(q.spacing_cv, 0.42);
  EXPECT_GT(q.neighbours_mean, 0.8 * kernel.neighbours());
  EXPECT_LT(q.neighbours_mean, 1.05 * kernel.neighbours());
  // The self term m W(0, h) adds sigma / eta^3 = 1 / (pi 1.2^3) = 0.184 to a Poisson sum that is
  // unbiased otherwise: the expected bulk bias of random points. One draw's bulk mean scatters
  // about it by ~0.015 (neighbouring sums share their pairs; brute force: 0.195, 0.182, 0.187
  // for seeds 1-3, 0.215 for this one).
  EXPECT_NEAR(q.bulk.bias, 1.0 / (kPi * 1.728), 0.05);

  // Results do not depend on the thread count (per-node work in parallel, sums in node order).
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const core::PlacementQuality one = core::measure_placement(b.nodes(radius, rho), kernel);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.bulk.bias, q.bulk.bias);
  EXPECT_EQ(one.bulk.scatter, q.bulk.scatter);
  EXPECT_EQ(one.spacing_cv, q.spacing_cv);
  EXPECT_EQ(one.neighbours_std, q.neighbours_std);
}

TEST(PlacementQuality, VectorFormAndIsolatedNodes) {
  // Two far-apart pairs: no node has a neighbour within its support, so the nearest neighbour
  // comes from the widened search.
  const std::vector<Vector3d> x{{0, 0, 0}, {10, 0, 0}, {0, 30, 0}, {10, 30, 0}};
  const std::vector<double> m(4, 1.0), h(4, 1.0), rho(4, 1.0);
  const sdk::KernelTable kernel = ejecta::plugins::kernels::cubic_spline();
  const core::PlacementQuality q = core::measure_placement(x, m, h, rho, Vector3d(5, 15, 0), 20.0, kernel);
  EXPECT_EQ(q.nodes, 4);
  EXPECT_DOUBLE_EQ(q.spacing_mean, 10.0);
  EXPECT_EQ(q.neighbours_max, 0);
  // Each density is the self term alone: m W(0, h) = 1 / pi.
  EXPECT_NEAR(q.all.bias, 1.0 / kPi - 1.0, 1e-14);
}

TEST(PlacementQuality, RefusesMalformedInput) {
  const sdk::KernelTable kernel = ejecta::plugins::kernels::cubic_spline();
  const std::vector<Vector3d> x{{0, 0, 0}, {1, 0, 0}};
  const std::vector<double> m{1.0, 1.0}, short_h{1.0}, rho{1.0, 1.0}, bad_rho{1.0, -1.0};
  EXPECT_THROW(core::measure_placement(x, m, short_h, rho, Vector3d::Zero(), 1.0, kernel), sdk::InputError);
  EXPECT_THROW(core::measure_placement(x, m, {}, bad_rho, Vector3d::Zero(), 1.0, kernel), sdk::InputError);
  EXPECT_THROW(core::measure_placement(x, m, {}, rho, Vector3d::Zero(), 0.0, kernel), sdk::InputError);
  EXPECT_THROW(core::measure_placement(std::vector<Vector3d>{}, {}, {}, {}, Vector3d::Zero(), 1.0, kernel),
               sdk::InputError);
}

// --- settling() ---------------------------------------------------------------------------------

struct State {
  std::vector<double> x, y, z, vx, vy, vz, m;
  core::BodyState view() const {
    return {sdk::ConstVec3Span(x.data(), y.data(), z.data(), x.size()),
            sdk::ConstVec3Span(vx.data(), vy.data(), vz.data(), vx.size()), m};
  }
};

State random_ball(std::size_t n, double radius, double mass, std::uint64_t seed) {
  State s;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-radius, radius);
  while (s.x.size() < n) {
    const double px = u(rng), py = u(rng), pz = u(rng);
    if (px * px + py * py + pz * pz > radius * radius) continue;
    s.x.push_back(px + 3e6);
    s.y.push_back(py - 1e6);
    s.z.push_back(pz);
    s.vx.push_back(0);
    s.vy.push_back(0);
    s.vz.push_back(0);
    s.m.push_back(mass);
  }
  return s;
}

TEST(PlacementQuality, SettlingKnownVelocities) {
  const double radius = 1e6, node_mass = 1e18;
  const std::size_t n = 1000;
  const State initial = random_ball(n, radius, node_mass, 7);
  State final_state = initial;
  // A bulk motion of (100, -20, 5) m/s plus +-(30, 40, 0) m/s on alternate nodes (equal masses:
  // the centre-of-mass velocity is the bulk motion), so v_rms about it is exactly 50 m/s.
  for (std::size_t i = 0; i < n; ++i) {
    const double sgn = i % 2 == 0 ? 1.0 : -1.0;
    final_state.vx[i] = 100 + sgn * 30;
    final_state.vy[i] = -20 + sgn * 40;
    final_state.vz[i] = 5;
  }
  const core::SettlingMetrics s = core::settling(initial.view(), final_state.view(), radius);
  const double mass = node_mass * static_cast<double>(n);
  const double v_esc = std::sqrt(2 * sdk::constants::G * mass / radius);
  EXPECT_NEAR(s.mass, mass, 1e-12 * mass);
  EXPECT_NEAR(s.v_esc, v_esc, 1e-12 * v_esc);
  EXPECT_NEAR(s.v_rms, 50.0, 1e-10);
  EXPECT_NEAR(s.v_rms_over_v_esc, 50.0 / v_esc, 1e-12);
  EXPECT_EQ(s.v_rms_initial, 0.0);
  EXPECT_NEAR(s.radius_drift, 0.0, 1e-15);  // the positions did not move
  EXPECT_NEAR(s.r90_drift, 0.0, 1e-15);
}

TEST(PlacementQuality, SettlingScaledBodyGivesTheRadiusDrift) {
  const double radius = 1e6;
  State initial = random_ball(2000, radius, 1e18, 11);
  // Unequal masses, so that the centre of mass is not the mean position.
  for (std::size_t i = 0; i < initial.m.size(); ++i) initial.m[i] *= 1.0 + 0.5 * std::sin(0.1 * static_cast<double>(i));
  double mass = 0, cx = 0, cy = 0, cz = 0;
  for (std::size_t i = 0; i < initial.m.size(); ++i) {
    mass += initial.m[i];
    cx += initial.m[i] * initial.x[i];
    cy += initial.m[i] * initial.y[i];
    cz += initial.m[i] * initial.z[i];
  }
  cx /= mass, cy /= mass, cz /= mass;
  State final_state = initial;
  const double scale = 0.985;  // 1.5 % contraction about the centre of mass, then a shift
  for (std::size_t i = 0; i < initial.m.size(); ++i) {
    final_state.x[i] = cx + scale * (initial.x[i] - cx) + 5e5;
    final_state.y[i] = cy + scale * (initial.y[i] - cy);
    final_state.z[i] = cz + scale * (initial.z[i] - cz) - 2e5;
  }
  const core::SettlingMetrics s = core::settling(initial.view(), final_state.view(), radius);
  EXPECT_NEAR(s.radius_drift, scale - 1.0, 1e-12);
  EXPECT_NEAR(s.r90_drift, scale - 1.0, 1e-12);
  EXPECT_NEAR(s.rms_radius_final, scale * s.rms_radius_initial, 1e-6);
  EXPECT_EQ(s.v_rms, 0.0);
  // A uniform ball's rms radius is sqrt(3/5) R and its r90 is 0.9^(1/3) R (to sampling noise).
  EXPECT_NEAR(s.rms_radius_initial / radius, std::sqrt(0.6), 0.02);
  EXPECT_NEAR(s.r90_initial / radius, std::cbrt(0.9), 0.02);
}

TEST(PlacementQuality, SettlingRefusesMalformedStates) {
  State a = random_ball(10, 1.0, 1.0, 3);
  State b = a;
  b.m.pop_back();
  EXPECT_THROW(core::settling(a.view(), b.view(), 1.0), sdk::InputError);
  EXPECT_THROW(core::settling(a.view(), a.view(), 0.0), sdk::InputError);
  State empty;
  EXPECT_THROW(core::settling(empty.view(), a.view(), 1.0), sdk::InputError);
}

TEST(PlacementQuality, MassFractionRadius) {
  // Ten unit masses at r = 1 .. 10 on the x axis: 90 % of the mass lies within r = 9.
  std::vector<double> x, y(10, 0.0), z(10, 0.0), m(10, 1.0);
  for (int i = 1; i <= 10; ++i) x.push_back(i);
  const sdk::ConstVec3Span p(x.data(), y.data(), z.data(), 10);
  EXPECT_EQ(core::mass_fraction_radius(p, m, Vector3d::Zero(), 0.9), 9.0);
  EXPECT_EQ(core::mass_fraction_radius(p, m, Vector3d::Zero(), 1.0), 10.0);
  EXPECT_EQ(core::mass_fraction_radius(p, m, Vector3d::Zero(), 0.05), 1.0);
}

}  // namespace
