// The analysis passes on constructed states with known answers: the tree potential against the
// direct sum, bound-mass (escaping particles, a cluster at high bulk speed, the iterated
// variant), clumps on separated and bridged clusters, conservation drifts, and the radial
// profile of a uniform sphere.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "../../plugins/analysis/bound_mass.hpp"
#include "../../plugins/analysis/clumps.hpp"
#include "../../plugins/analysis/conservation.hpp"
#include "../../plugins/analysis/radial_profile.hpp"
#include "../../plugins/analysis/tree_potential.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/parameters.hpp"

namespace {

namespace an = ejecta::plugins::analysis;
namespace sdk = ejecta::sdk;
namespace field = sdk::field;
using Eigen::Vector3d;

constexpr double G = sdk::constants::G;

struct Particle {
  Vector3d x, v;
  double m;
  int body = 0;
};

sdk::ParticleStore make_store(const std::vector<Particle>& ps) {
  sdk::ParticleStore s;
  s.declare(field::position);
  s.declare(field::velocity);
  s.declare(field::mass);
  s.declare(field::body);
  s.resize(ps.size());
  auto x = s.vec3(field::position.name);
  auto v = s.vec3(field::velocity.name);
  auto m = s.real(field::mass.name);
  auto b = s.integer(field::body.name);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    x.set(i, ps[i].x);
    v.set(i, ps[i].v);
    m[i] = ps[i].m;
    b[i] = ps[i].body;
  }
  return s;
}

// Nodes of a simple cubic lattice of spacing d inside a sphere of radius R about `centre`.
std::vector<Vector3d> lattice_sphere(double radius, double d, const Vector3d& centre = Vector3d::Zero()) {
  std::vector<Vector3d> out;
  const int k = static_cast<int>(radius / d) + 1;
  for (int i = -k; i <= k; ++i)
    for (int j = -k; j <= k; ++j)
      for (int l = -k; l <= k; ++l) {
        const Vector3d p((i + 0.5) * d, (j + 0.5) * d, (l + 0.5) * d);
        if (p.norm() < radius) out.push_back(centre + p);
      }
  return out;
}

// n points spread evenly over a sphere (golden spiral).
std::vector<Vector3d> spiral(int n, double radius) {
  std::vector<Vector3d> out;
  const double golden = sdk::constants::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z);
    out.emplace_back(radius * r * std::cos(golden * i), radius * r * std::sin(golden * i), radius * z);
  }
  return out;
}

sdk::Parameters params_of(const sdk::ParameterSchema& schema, std::vector<std::pair<std::string, sdk::ParamValue>> set) {
  sdk::Parameters p;
  for (const auto& s : schema.specs()) p.set(s.name, s.default_value);
  for (auto& [k, v] : set) p.set(k, v);
  return p;
}

double value(const sdk::AnalysisResult& r, const std::string& name) {
  for (const auto& v : r.values)
    if (v.name == name) return v.value;
  ADD_FAILURE() << "no value " << name;
  return std::nan("");
}

sdk::AnalysisContext context_with_target(double target_mass, int target_body = 0) {
  sdk::AnalysisContext c;
  c.scene.target_body = target_body;
  c.scene.target_mass = target_mass;
  return c;
}

// The cluster of the bound-mass tests: 1e20 kg in a 100 km lattice ball, at rest.
struct Cluster {
  std::vector<Particle> particles;
  double mass = 0, radius = 100e3;
};
Cluster cold_cluster(const Vector3d& bulk_velocity = Vector3d::Zero()) {
  Cluster c;
  const auto nodes = lattice_sphere(c.radius, 20e3);
  const double m = 1e20 / static_cast<double>(nodes.size());
  for (const auto& x : nodes) c.particles.push_back({x, bulk_velocity, m});
  c.mass = m * static_cast<double>(nodes.size());
  return c;
}

}  // namespace

TEST(TreePotential, MatchesTheDirectSumExactlyAtThetaZeroAndClosely) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, 1e5);
  std::uniform_real_distribution<double> mass(1e17, 3e17);
  const std::size_t n = 1500;
  std::vector<Particle> ps;
  for (std::size_t i = 0; i < n; ++i) ps.push_back({{gauss(rng), gauss(rng), gauss(rng)}, Vector3d::Zero(), mass(rng)});
  const auto store = make_store(ps);
  const double eps = 2e3;
  std::vector<double> e(n, eps);
  std::vector<double> exact(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j) exact[i] -= G * ps[j].m / std::sqrt((ps[i].x - ps[j].x).squaredNorm() + eps * eps);

  an::PotentialRequest req{store.vec3(field::position.name), store.real(field::mass.name), e, {}, 0.0, G};
  const auto direct = an::tree_potential(req);
  for (std::size_t i = 0; i < n; ++i) ASSERT_NEAR(direct[i], exact[i], 1e-12 * std::abs(exact[i])) << i;

  req.theta = 0.5;
  const auto tree = an::tree_potential(req);
  double rms = 0;
  for (std::size_t i = 0; i < n; ++i) rms += std::pow((tree[i] - exact[i]) / exact[i], 2);
  rms = std::sqrt(rms / n);
  EXPECT_LT(rms, 2e-3) << "monopole Barnes-Hut at theta = 0.5";
  EXPECT_GT(rms, 0.0) << "theta = 0.5 must actually approximate";

  // A subset of sources: the potential of the first half alone.
  std::vector<std::uint32_t> half(n / 2);
  std::iota(half.begin(), half.end(), 0u);
  req.theta = 0.0;
  req.sources = half;
  const auto part = an::tree_potential(req);
  double expect = 0;
  for (std::size_t j = 0; j < n / 2; ++j)
    if (j != n - 1) expect -= G * ps[j].m / std::sqrt((ps[n - 1].x - ps[j].x).squaredNorm() + eps * eps);
  EXPECT_NEAR(part[n - 1], expect, 1e-12 * std::abs(expect));
}

TEST(BoundMass, CountsABoundClusterAndNotTheParticlesOnEscapeOrbits) {
  Cluster c = cold_cluster();
  const std::size_t n_cluster = c.particles.size();
  // Outside the cluster the potential is -G M / r: 3 v_esc outward escapes, 0.5 v_esc stays.
  const double r = 3 * c.radius, v_esc = std::sqrt(2 * G * c.mass / r);
  const double test_mass = 1e-6 * c.mass;  // too light to change the well
  for (const auto& p : spiral(20, r)) c.particles.push_back({p, 3.0 * v_esc * p.normalized(), test_mass});
  for (const auto& p : spiral(10, r)) c.particles.push_back({p, 0.5 * v_esc * p.normalized().cross(Vector3d::UnitZ()).normalized(), test_mass});
  auto store = make_store(c.particles);
  const double total = c.mass + 30 * test_mass;

  an::BoundMass pass(params_of(an::BoundMass::declarations().schema(), {}));
  pass.declare_fields(store);
  const auto r0 = pass.analyse(store, context_with_target(c.mass));
  EXPECT_NEAR(value(r0, "bound_mass"), c.mass + 10 * test_mass, 1e-9 * c.mass);
  EXPECT_NEAR(value(r0, "bound_fraction"), (c.mass + 10 * test_mass) / total, 1e-12);
  EXPECT_NEAR(value(r0, "bound_fraction_of_target"), 1.0 + 10 * test_mass / c.mass, 1e-12);
  EXPECT_EQ(value(r0, "iterations"), 0.0);
  const auto flags = store.integer("bound");
  for (std::size_t i = 0; i < n_cluster; ++i) ASSERT_EQ(flags[i], 1) << i;
  for (std::size_t i = n_cluster; i < n_cluster + 20; ++i) EXPECT_EQ(flags[i], 0) << "escaping particle " << i;
  for (std::size_t i = n_cluster + 20; i < n_cluster + 30; ++i) EXPECT_EQ(flags[i], 1) << "slow particle " << i;
}

TEST(BoundMass, FindsTheClusterAtHighBulkSpeedInTheFrameOfTheLowestPotential) {
  const Cluster at_rest = cold_cluster();
  const double v_esc = std::sqrt(2 * G * at_rest.mass / at_rest.radius);
  const Cluster moving = cold_cluster({100 * v_esc, -30 * v_esc, 5 * v_esc});
  auto store = make_store(moving.particles);
  an::BoundMass pass(params_of(an::BoundMass::declarations().schema(), {}));
  pass.declare_fields(store);
  const auto r = pass.analyse(store, context_with_target(moving.mass));
  EXPECT_NEAR(value(r, "bound_fraction"), 1.0, 1e-12) << "every particle is bound in the cluster's frame";
  // In the frame the particles were given (the lab), every one of them would read as unbound:
  // the frame is what makes the answer.
  const auto phi = an::tree_potential({store.vec3(field::position.name), store.real(field::mass.name), {}, {}, 0.0, G});
  for (std::size_t i = 0; i < phi.size(); ++i) ASSERT_GT(0.5 * moving.particles[i].v.squaredNorm() + phi[i], 0.0);
}

TEST(BoundMass, IteratedVariantDropsWhatOnlyEscapingMassHeldBack) {
  // A cold cluster; a shell of equal mass at 1.5 R flying out at 10 v_esc (unbound by any
  // method); a light shell at the same radius moving out at a speed bound only while the fast
  // shell's mass counts: 1/2 v^2 = 1.5 G M / r, between G M / r and 2 G M / r.
  Cluster c = cold_cluster();
  const double r = 1.5 * c.radius, v_esc = std::sqrt(2 * G * c.mass / r);
  const int shell = 400;
  for (const auto& p : spiral(shell, r)) c.particles.push_back({p, 10 * v_esc * p.normalized(), c.mass / shell});
  const double light = 1e-6 * c.mass;
  const double v_marginal = std::sqrt(3.0 * G * c.mass / r);
  for (const auto& p : spiral(50, r * 1.001)) c.particles.push_back({p, v_marginal * p.normalized(), light});
  auto store = make_store(c.particles);

  an::BoundMass seed(params_of(an::BoundMass::declarations().schema(), {}));
  seed.declare_fields(store);
  const auto rs = seed.analyse(store, context_with_target(c.mass));
  EXPECT_NEAR(value(rs, "bound_mass"), c.mass + 50 * light, 1e-9 * c.mass)
      << "the seed's method counts the marginal shell: the fast shell deepens the well";

  an::BoundMass iterated(params_of(an::BoundMass::declarations().schema(), {{"method", std::string("iterated")}}));
  const auto ri = iterated.analyse(store, context_with_target(c.mass));
  EXPECT_NEAR(value(ri, "bound_mass"), c.mass, 1e-9 * c.mass) << "without the escaping shell the marginal one is unbound";
  EXPECT_EQ(value(ri, "iterations"), 2.0) << "one recomputation drops the marginal shell, one confirms";
  EXPECT_EQ(value(ri, "converged"), 1.0);
  EXPECT_NEAR(value(ri, "seed_bound_fraction"), value(rs, "bound_fraction"), 1e-15);
}

TEST(BoundMass, TargetFractionCountsOnlyTheTargetsOwnBoundMass) {
  Cluster c = cold_cluster();
  // Half of the cluster's nodes are labelled as impactor material (body 1): bound either way.
  double target = 0;
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    c.particles[i].body = i % 2;
    if (i % 2 == 0) target += c.particles[i].m;
  }
  auto store = make_store(c.particles);
  an::BoundMass pass(params_of(an::BoundMass::declarations().schema(), {}));
  pass.declare_fields(store);
  const auto r = pass.analyse(store, context_with_target(target, 0));
  EXPECT_NEAR(value(r, "bound_fraction_of_target"), c.mass / target, 1e-12);
  EXPECT_NEAR(value(r, "target_bound_fraction"), 1.0, 1e-12);
}

TEST(Clumps, SeparatesClustersAndRanksThemByMass) {
  const double d = 1e3;
  std::vector<Particle> ps;
  auto add_ball = [&](double radius, const Vector3d& at, double m) {
    for (const auto& x : lattice_sphere(radius, d, at)) ps.push_back({x, Vector3d(1, 2, 3), m});
  };
  add_ball(4.2e3, {0, 0, 0}, 1.0);      // 4 d radius
  add_ball(3.2e3, {50e3, 0, 0}, 2.0);   // fewer, heavier nodes
  add_ball(2.2e3, {0, 50e3, 0}, 1.0);
  const std::size_t in_balls = ps.size();
  for (int k = 0; k < 5; ++k) ps.push_back({{-40e3 - 10e3 * k, -40e3, 0}, Vector3d::Zero(), 0.5});  // lone debris
  auto store = make_store(ps);
  std::vector<double> ball_mass(3, 0);
  {
    const auto a = lattice_sphere(4.2e3, d).size(), b = lattice_sphere(3.2e3, d).size(), c = lattice_sphere(2.2e3, d).size();
    ball_mass = {1.0 * a, 2.0 * b, 1.0 * c};
  }
  an::Clumps pass(params_of(an::Clumps::declarations().schema(), {{"linking_length", 1.5 * d}}));
  pass.declare_fields(store);
  const auto r = pass.analyse(store, {});
  EXPECT_EQ(value(r, "clumps"), 8.0);
  std::vector<double> sorted = ball_mass;
  std::sort(sorted.rbegin(), sorted.rend());
  EXPECT_EQ(value(r, "largest_mass"), sorted[0]);
  EXPECT_EQ(value(r, "second_mass"), sorted[1]);
  double total = 0;
  for (const auto& p : ps) total += p.m;
  EXPECT_NEAR(value(r, "largest_fraction"), sorted[0] / total, 1e-15);
  ASSERT_EQ(r.tables.size(), 1u);
  ASSERT_EQ(r.tables[0].rows.size(), 8u);
  EXPECT_NEAR(r.tables[0].rows.back()[4], 1.0, 1e-12) << "the cumulative fraction ends at 1";
  EXPECT_NEAR(r.tables[0].rows[0][8], 1.0, 1e-12) << "clump velocity (vx)";
  // Every node of one ball carries the same rank, and debris the ranks after the balls.
  const auto ids = store.integer("clump");
  for (std::size_t i = 0; i < in_balls; ++i) ASSERT_LT(ids[i], 3);
  for (std::size_t i = in_balls; i < ps.size(); ++i) EXPECT_GE(ids[i], 3);

  an::Clumps big_only(params_of(an::Clumps::declarations().schema(), {{"linking_length", 1.5 * d}, {"min_members", std::int64_t{2}}}));
  const auto r2 = big_only.analyse(store, {});
  EXPECT_EQ(value(r2, "clumps"), 3.0);
  for (std::size_t i = in_balls; i < ps.size(); ++i) EXPECT_EQ(ids[i], -1) << "debris below min_members";
}

TEST(Clumps, AChainOfLinksJoinsTwoClustersAndAGapSplitsThem) {
  const double d = 1e3;
  std::vector<Particle> ps;
  for (const auto& x : lattice_sphere(3.2e3, d)) ps.push_back({x, Vector3d::Zero(), 1.0});
  for (const auto& x : lattice_sphere(3.2e3, d, {30e3, 0, 0})) ps.push_back({x, Vector3d::Zero(), 1.0});
  auto chain = ps;
  for (double xk = 3.0e3; xk < 27.5e3; xk += 1.2e3) chain.push_back({{xk, 0.5e3, 0.5e3}, Vector3d::Zero(), 1.0});
  auto joined = make_store(chain);
  an::Clumps pass(params_of(an::Clumps::declarations().schema(), {{"linking_length", 1.5 * d}}));
  pass.declare_fields(joined);
  EXPECT_EQ(value(pass.analyse(joined, {}), "clumps"), 1.0);

  auto apart = make_store(ps);
  pass.declare_fields(apart);
  const auto r = pass.analyse(apart, {});
  EXPECT_EQ(value(r, "clumps"), 2.0);
  EXPECT_EQ(value(r, "largest_mass"), value(r, "second_mass"));
}

TEST(Clumps, DefaultLinkingLengthIsAFactorOfTheSceneSpacing) {
  std::vector<Particle> ps{{{0, 0, 0}, Vector3d::Zero(), 1.0}, {{1.4, 0, 0}, Vector3d::Zero(), 1.0},
                           {{3.0, 0, 0}, Vector3d::Zero(), 1.0}};
  auto store = make_store(ps);
  an::Clumps pass(params_of(an::Clumps::declarations().schema(), {}));  // linking_factor 1.5
  pass.declare_fields(store);
  sdk::AnalysisContext c;
  c.scene.spacing = 1.0;
  const auto r = pass.analyse(store, c);
  EXPECT_EQ(value(r, "linking_length"), 1.5);
  EXPECT_EQ(value(r, "clumps"), 2.0) << "1.4 links, 1.6 does not";
  c.scene.spacing = 0.0;
  EXPECT_THROW(pass.analyse(store, c), sdk::InputError) << "no spacing and no linking_length";
}

TEST(Conservation, MeasuresDriftsSinceTheStartAndWarnsAboveTheThreshold) {
  std::vector<Particle> ps{{{1, 0, 0}, {0, 2, 0}, 3.0}, {{-1, 0, 0}, {0, -2, 0}, 3.0}};
  auto store = make_store(ps);
  an::Conservation pass(params_of(an::Conservation::declarations().schema(), {{"warn_above", 1e-3}}));
  pass.begin(store, {});
  auto r = pass.analyse(store, {});
  EXPECT_EQ(value(r, "energy_drift"), 0.0);
  EXPECT_EQ(value(r, "momentum_drift"), 0.0);
  EXPECT_EQ(value(r, "e_kin"), 12.0);
  EXPECT_TRUE(r.warnings.empty());

  // Speed one particle up: K from 12 to 12 + 1.5 (3/2 (3^2 - 2^2) / ... ) exactly.
  auto v = store.vec3(field::velocity.name);
  v.set(0, {0, 3, 0});
  r = pass.analyse(store, {});
  const double k1 = 0.5 * 3 * 9 + 0.5 * 3 * 4;
  EXPECT_NEAR(value(r, "energy_drift"), (k1 - 12.0) / 12.0, 1e-15);
  EXPECT_NEAR(value(r, "momentum_drift"), 3.0 / 12.0, 1e-15) << "|dP| = 3 over sum m|v| = 12";
  EXPECT_NEAR(value(r, "angular_momentum_drift"), 3.0 / 12.0, 1e-15);
  EXPECT_EQ(r.warnings.size(), 3u);

  // The reference survives a checkpoint.
  an::Conservation resumed(params_of(an::Conservation::declarations().schema(), {{"warn_above", 1e-3}}));
  resumed.restore(pass.save());
  EXPECT_NEAR(value(resumed.analyse(store, {}), "energy_drift"), (k1 - 12.0) / 12.0, 1e-15);
}

TEST(RadialProfilePass, UniformSphereHasFlatDensityAndTheHalfMassRadiusOfOne) {
  const double radius = 100e3, d = 5e3, rho = 1000.0;
  std::vector<Particle> ps;
  const double m = rho * d * d * d;
  for (const auto& x : lattice_sphere(radius, d)) ps.push_back({x, Vector3d::Zero(), m});
  auto store = make_store(ps);
  an::RadialProfile pass(params_of(an::RadialProfile::declarations().schema(), {{"bins", std::int64_t{10}}, {"max_radius", radius}}));
  const auto r = pass.analyse(store, {});
  EXPECT_NEAR(value(r, "half_mass_radius"), radius * std::cbrt(0.5), 0.02 * radius);
  ASSERT_EQ(r.tables.size(), 1u);
  const auto& t = r.tables[0];
  ASSERT_EQ(t.rows.size(), 10u);
  for (std::size_t b = 3; b < 9; ++b) EXPECT_NEAR(t.rows[b][4], rho, 0.06 * rho) << "shell " << b;
  double mass = 0;
  for (const auto& row : t.rows) mass += row[3];
  EXPECT_NEAR(mass, m * static_cast<double>(ps.size()), 1e-6 * mass) << "every bound node is in a shell";
}
