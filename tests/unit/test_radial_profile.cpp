// Radial density profiles (core/runtime/include/ejecta/core/radial_profile.hpp): the remapped nodes of a
// uniform sphere follow the analytic enclosed mass M(<r) (Kolmogorov-Smirnov distance), the
// density integrates to the body's mass and is the derivative of M(<r), the inverse of M(<r) is
// the inverse, the cusp's node density stays finite, and bad parameters are refused.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "../../plugins/placers/grid_placer.hpp"
#include "ejecta/core/radial_profile.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"

namespace {

using ejecta::core::DensityProfile;
using ejecta::core::ProfileKind;
using Eigen::Vector3d;
constexpr double pi = ejecta::sdk::constants::pi;
constexpr double R = 1.0e6, rho_bar = 1000.0;

struct Case {
  const char* label;
  DensityProfile profile;
};

std::vector<Case> profiles() {
  return {{"uniform", DensityProfile(ProfileKind::uniform, R, rho_bar)},
          {"power-law n=0.5", DensityProfile(ProfileKind::power_law, R, rho_bar, 0.5)},
          {"power-law n=1 (Evrard)", DensityProfile(ProfileKind::power_law, R, rho_bar, 1.0)},
          {"power-law n=2", DensityProfile(ProfileKind::power_law, R, rho_bar, 2.0)},
          {"power-law n=2.7", DensityProfile(ProfileKind::power_law, R, rho_bar, 2.7)},
          {"plummer a=0.2R", DensityProfile(ProfileKind::plummer, R, rho_bar, 1.0, 0.2 * R)},
          {"plummer a=3R", DensityProfile(ProfileKind::plummer, R, rho_bar, 1.0, 3.0 * R)}};
}

// The largest |F_nodes(r) - M(<r)/M| over the nodes' radii, F_nodes the fraction of nodes within
// r (evaluated on both sides of each step, ties together).
double ks_distance(const DensityProfile& p, const std::vector<Vector3d>& x) {
  std::vector<double> r;
  for (const auto& v : x) r.push_back(v.norm());
  std::sort(r.begin(), r.end());
  const double n = static_cast<double>(r.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < r.size();) {
    std::size_t j = i;
    while (j < r.size() && r[j] == r[i]) ++j;
    const double f = p.enclosed_mass_fraction(r[i]);
    worst = std::max({worst, std::abs(static_cast<double>(i) / n - f), std::abs(static_cast<double>(j) / n - f)});
    i = j;
  }
  return worst;
}

std::vector<Vector3d> grid_sphere(std::int64_t nodes_across) {
  ejecta::sdk::PlacementRequest req;
  req.radius = R;
  req.nodes_across = nodes_across;
  return ejecta::plugins::placers::GridPlacer().place(req).positions;
}

// Uniform random points in the sphere, from a generator whose output the standard fixes.
std::vector<Vector3d> random_sphere(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Vector3d> x;
  while (x.size() < n) {
    const Vector3d v(2 * unit() - 1, 2 * unit() - 1, 2 * unit() - 1);
    if (v.squaredNorm() <= 1.0) x.push_back(R * v);
  }
  return x;
}

TEST(RadialProfile, RemappedGridNodesFollowTheEnclosedMass) {
  // The remap is monotone in r, so it carries the uniform lattice's KS distance from (r/R)^3 over
  // to the profile unchanged: the bound is the lattice's own, which is largest near the surface
  // (the lattice holds N d^3 = 1.009 x 4/3 pi R^3 at 27 across, 10,395 nodes: measured 0.0215
  // at r0 = 0.89 R; 0.050 at 16 across, 0.0094 at 40).
  const auto uniform = grid_sphere(27);
  ASSERT_EQ(uniform.size(), 10395u);
  const double lattice_ks = ks_distance(profiles()[0].profile, uniform);
  EXPECT_LT(lattice_ks, 0.025);
  for (const auto& c : profiles()) {
    auto x = uniform;
    ejecta::core::remap_radially(c.profile, x);
    const double ks = ks_distance(c.profile, x);
    EXPECT_NEAR(ks, lattice_ks, 1e-9) << c.label;
    for (std::size_t i = 0; i < x.size(); ++i) {
      ASSERT_LE(x[i].norm(), R * (1 + 1e-12)) << c.label;
      // Directions are kept.
      if (uniform[i].norm() > 1e-6 * R) {  // not the central node (a steep remap sends it to ~1e-160 m)
        EXPECT_NEAR(x[i].normalized().dot(uniform[i].normalized()), 1.0, 1e-12) << c.label;
      }
    }
  }
}

TEST(RadialProfile, RemappedRandomNodesPassAKolmogorovSmirnovTest) {
  // 20000 uniform random points: D_N below the 1 % critical value 1.63 / sqrt(N) for each profile.
  const std::size_t n = 20000;
  const auto uniform = random_sphere(n, 7);
  for (const auto& c : profiles()) {
    auto x = uniform;
    ejecta::core::remap_radially(c.profile, x);
    EXPECT_LT(ks_distance(c.profile, x), 1.63 / std::sqrt(static_cast<double>(n))) << c.label;
  }
}

TEST(RadialProfile, RemapInvertsTheEnclosedMass) {
  for (const auto& c : profiles()) {
    const auto& p = c.profile;
    EXPECT_DOUBLE_EQ(p.enclosed_mass_fraction(R), 1.0) << c.label;
    EXPECT_EQ(p.enclosed_mass_fraction(0.0), 0.0) << c.label;
    EXPECT_NEAR(p.remap(R), R, 1e-9 * R) << c.label;
    EXPECT_EQ(p.remap(0.0), 0.0) << c.label;
    for (double x0 : {1e-3, 0.01, 0.1, 0.3, 0.5, 0.77, 0.9, 0.999}) {
      const double r = p.remap(x0 * R);
      EXPECT_NEAR(p.enclosed_mass_fraction(r), x0 * x0 * x0, 1e-12) << c.label << " x0 = " << x0;
      EXPECT_NEAR(p.radius_at_mass_fraction(x0 * x0 * x0), r, 1e-10 * R) << c.label;
      EXPECT_NEAR(p.radius_at_mass_fraction(p.enclosed_mass_fraction(x0 * R)), x0 * R, 1e-9 * R) << c.label;
    }
  }
}

// The integral of 4 pi r^2 rho(r) from 0 to r_max: composite Simpson in x with r = R x^6, which
// tames the r^-n cusp (the integrand goes as x^(17 - 6n), smooth enough for n < 2.8).
double integrated_mass(const DensityProfile& p, double r_max = R) {
  const int n = 20000;
  const double h = std::pow(r_max / R, 1.0 / 6.0) / n;
  auto f = [&](double x) {
    if (x == 0.0) return 0.0;
    const double x2 = x * x, r = R * x2 * x2 * x2;
    return 4.0 * pi * r * r * p.density(r) * 6.0 * R * x2 * x2 * x;
  };
  double sum = f(0.0) + f(n * h);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(k * h);
  return sum * h / 3.0;
}

TEST(RadialProfile, DensityIntegratesToTheBodysMass) {
  const double mass = rho_bar * 4.0 / 3.0 * pi * R * R * R;
  for (const auto& c : profiles()) {
    EXPECT_NEAR(c.profile.mass(), mass, 1e-12 * mass) << c.label;
    EXPECT_NEAR(integrated_mass(c.profile), mass, 1e-6 * mass) << c.label;
    // ... and within r it is M(<r): the density is the derivative of the enclosed mass.
    for (double x : {0.5, 0.8})
      EXPECT_NEAR(integrated_mass(c.profile, x * R), c.profile.enclosed_mass_fraction(x * R) * mass, 1e-6 * mass)
          << c.label << " r = " << x << " R";
  }
}

TEST(RadialProfile, KnownDensities) {
  // Evrard: rho = M / (2 pi R^2 r).
  const DensityProfile evrard(ProfileKind::power_law, R, rho_bar, 1.0);
  const double M = evrard.mass();
  for (double x : {0.01, 0.3, 1.0}) EXPECT_NEAR(evrard.density(x * R), M / (2 * pi * R * R * x * R), 1e-12 * M / (R * R * R * x));
  EXPECT_TRUE(std::isinf(evrard.density(0.0)));
  // Plummer: rho(R) = rho_bar a^2 / (R^2 + a^2); rho(0) = rho_bar (1 + R^2/a^2)^(3/2).
  const DensityProfile plummer(ProfileKind::plummer, R, rho_bar, 1.0, 0.5 * R);
  EXPECT_NEAR(plummer.density(R), rho_bar * 0.25 / 1.25, 1e-12 * rho_bar);
  EXPECT_NEAR(plummer.density(0.0), rho_bar * std::pow(5.0, 1.5), 1e-9 * rho_bar);
  // Uniform and n = 0 are the mean everywhere.
  EXPECT_EQ(DensityProfile(ProfileKind::power_law, R, rho_bar, 0.0).density(0.0), rho_bar);
  EXPECT_EQ(DensityProfile(ProfileKind::uniform, R, rho_bar).density(0.3 * R), rho_bar);
}

TEST(RadialProfile, NodeDensityCapsTheCuspAtTheFirstNodesSphere) {
  const DensityProfile evrard(ProfileKind::power_law, R, rho_bar, 1.0);
  const std::size_t N = 10000;
  // r_1 = R / N^(1/2) holds one node's mass; the mean density inside is rho_bar N^(1/2).
  const double cap = rho_bar * 100.0;
  EXPECT_NEAR(evrard.node_density(0.0, N), cap, 1e-9 * cap);
  EXPECT_NEAR(evrard.node_density(1e-3 * R, N), cap, 1e-9 * cap);
  // Beyond r_1 (2/3): rho(r) itself.
  for (double x : {0.01, 0.02, 0.5, 1.0}) EXPECT_DOUBLE_EQ(evrard.node_density(x * R, N), evrard.density(x * R));
  // Plummer's finite centre: its rho(0) is above the mean within r_1, so the cap (which is
  // close to it) applies only at the centre.
  const DensityProfile plummer(ProfileKind::plummer, R, rho_bar, 1.0, 0.3 * R);
  EXPECT_LE(plummer.node_density(0.0, N), plummer.density(0.0));
  EXPECT_GT(plummer.node_density(0.0, N), 0.99 * plummer.density(0.0));
  EXPECT_EQ(DensityProfile(ProfileKind::uniform, R, rho_bar).node_density(0.0, N), rho_bar);
}

TEST(RadialProfile, RefusesBadParameters) {
  EXPECT_THROW(DensityProfile(ProfileKind::power_law, R, rho_bar, 3.0), ejecta::sdk::InputError);
  EXPECT_THROW(DensityProfile(ProfileKind::power_law, R, rho_bar, -0.5), ejecta::sdk::InputError);
  EXPECT_THROW(DensityProfile(ProfileKind::plummer, R, rho_bar, 1.0, 0.0), ejecta::sdk::InputError);
  EXPECT_THROW(DensityProfile(ProfileKind::uniform, 0.0, rho_bar), ejecta::sdk::InputError);
  EXPECT_THROW(DensityProfile(ProfileKind::uniform, R, -1.0), ejecta::sdk::InputError);
  EXPECT_THROW(ejecta::core::parse_profile_kind("plumer"), ejecta::sdk::InputError);
  EXPECT_EQ(ejecta::core::parse_profile_kind("power-law"), ProfileKind::power_law);
  EXPECT_EQ(ejecta::core::profile_name(ProfileKind::plummer), "plummer");
}

}  // namespace
