// gravity.octree against the exact reference gravity.direct (same kernel softening), on a
// uniform and a centrally condensed (Plummer) sphere; the core octree's invariants; momentum;
// the potential of a uniform sphere against the analytic one; determinism.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../../plugins/gravity-direct/direct_gravity.hpp"
#include "../../plugins/gravity-octree/octree_gravity.hpp"
#include "../../plugins/kernels/kernel_catalogue.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/particles.hpp"

namespace {

namespace sdk = ejecta::sdk;
using ejecta::plugins::gravity_direct::DirectGravity;
using ejecta::plugins::gravity_octree::OctreeGravity;
using ejecta::plugins::gravity_octree::OctreeOptions;
using Eigen::Vector3d;

using Overrides = std::vector<std::pair<std::string, sdk::ParamValue>>;

template <class Solver>
sdk::Parameters resolved(const Overrides& overrides) {
  sdk::Parameters p;
  const sdk::ParameterSchema schema = sdk::schema_of<Solver>();
  for (const auto& spec : schema.specs()) p.set(spec.name, spec.default_value);
  for (const auto& [name, value] : overrides) p.set(name, value);
  return p;
}

struct Cloud {
  std::vector<Vector3d> x;
  std::vector<double> m;
};

// N equal masses (total 1) uniformly in the unit sphere.
Cloud uniform_sphere(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Cloud c;
  while (c.x.size() < n) {
    const Vector3d p(u(rng), u(rng), u(rng));
    if (p.squaredNorm() < 1.0) c.x.push_back(p);
  }
  c.m.assign(n, 1.0 / static_cast<double>(n));
  return c;
}

// A Plummer sphere (scale radius 1, total mass 1) sampled by inverting M(<r) = r^3 / (1 + r^2)^1.5,
// truncated at r = 10 (99 % of the mass): density contrast ~1e6 between centre and edge.
Cloud plummer_sphere(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  Cloud c;
  while (c.x.size() < n) {
    const double q = u(rng);
    if (q <= 0.0) continue;
    const double r = 1.0 / std::sqrt(std::pow(q, -2.0 / 3.0) - 1.0);
    if (!(r < 10.0)) continue;
    Vector3d d(g(rng), g(rng), g(rng));
    c.x.push_back(r * d.normalized());
  }
  c.m.assign(n, 1.0 / static_cast<double>(n));
  return c;
}

struct Result {
  std::vector<Vector3d> a;
  std::vector<double> phi;
};

// Binds the cubic-spline softening, declares the solver's fields and fills the store with the
// cloud (positions optionally displaced by `shift`).
template <class Solver>
void prepare(Solver& solver, sdk::ParticleStore& store, const Cloud& c, const std::vector<Vector3d>& shift = {}) {
  sdk::GravityBindings bind;
  bind.softening_kernel = ejecta::plugins::kernels::cubic_spline();
  solver.bind(bind);
  store.declare(sdk::field::position);
  store.declare(sdk::field::mass);
  solver.declare_fields(store);
  store.resize(c.x.size());
  auto pos = store.vec3("position");
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    pos.set(i, shift.empty() ? c.x[i] : Vector3d(c.x[i] + shift[i]));
    store.real("mass")[i] = c.m[i];
  }
  solver.setup(store, sdk::SceneInfo{});
}

Result result_of(const sdk::ParticleStore& store) {
  Result r;
  for (std::size_t i = 0; i < store.size(); ++i) {
    r.a.push_back(store.vec3("gravity_acceleration")[i]);
    r.phi.push_back(store.real("potential")[i]);
  }
  return r;
}

template <class Solver>
Result solve(const Cloud& c, Overrides overrides) {
  overrides.push_back({"G", 1.0});
  Solver solver(resolved<Solver>(overrides));
  sdk::ParticleStore store;
  prepare(solver, store, c);
  solver.compute(store, sdk::StepInfo{});
  return result_of(store);
}

// rms over particles of |a - a_ref| / |a_ref|.
double rms_relative_error(const Result& a, const Result& ref) {
  double s = 0;
  for (std::size_t i = 0; i < a.a.size(); ++i) s += (a.a[i] - ref.a[i]).squaredNorm() / ref.a[i].squaredNorm();
  return std::sqrt(s / static_cast<double>(a.a.size()));
}

// Softening well below the interparticle spacing (N = 2000 in the unit sphere: ~0.13), so the
// comparison measures the tree, not the softening (both solvers soften identically anyway).
const Overrides kSoft{{"softening", 0.01}};

Overrides with(Overrides o, const Overrides& more) {
  o.insert(o.end(), more.begin(), more.end());
  return o;
}

}  // namespace

TEST(Octree, NodesPartitionTheParticlesDepthFirst) {
  const Cloud c = plummer_sphere(3000, 1);
  sdk::ParticleStore store;
  store.declare(sdk::field::position);
  store.resize(c.x.size());
  for (std::size_t i = 0; i < c.x.size(); ++i) store.vec3("position").set(i, c.x[i]);
  sdk::Octree tree;
  tree.build(std::as_const(store).vec3("position"), 8);
  ASSERT_EQ(tree.size(), c.x.size());
  // order and rank are inverse permutations
  for (std::size_t k = 0; k < tree.size(); ++k) EXPECT_EQ(tree.rank()[tree.order()[k]], k);
  EXPECT_EQ(tree.count(0), c.x.size());
  EXPECT_EQ(tree.next(0), tree.nodes());
  for (std::size_t n = 0; n < tree.nodes(); ++n) {
    if (tree.is_leaf(n)) {
      EXPECT_LE(tree.count(n), 8u);
    } else {  // children tile the parent's particle range, in order, and sit inside its cell
      std::uint32_t expect = tree.first(n), total = 0;
      for (std::uint32_t ch = static_cast<std::uint32_t>(n) + 1; ch < tree.next(n); ch = tree.next(ch)) {
        EXPECT_EQ(tree.first(ch), expect);
        expect += tree.count(ch);
        total += tree.count(ch);
        EXPECT_EQ(tree.level(ch), tree.level(n) + 1);
        EXPECT_DOUBLE_EQ(tree.cell_side(ch), 0.5 * tree.cell_side(n));
      }
      EXPECT_EQ(total, tree.count(n));
    }
    // every particle lies in its node's box and (at build) in its cell
    for (std::uint32_t p = tree.first(n); p < tree.first(n) + tree.count(n); ++p) {
      const double q[3] = {tree.x()[p], tree.y()[p], tree.z()[p]};
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(q[k], tree.box_lo(n)[k]);
        EXPECT_LE(q[k], tree.box_hi(n)[k]);
        EXPECT_LE(std::abs(q[k] - tree.cell_centre(n)[k]), 0.5 * tree.cell_side(n) * (1 + 1e-9));
      }
    }
  }
  // groups cover every particle once
  std::size_t covered = 0;
  for (const auto& g : tree.groups(32)) {
    EXPECT_EQ(g.first, covered);
    EXPECT_LE(g.count, 32u);
    std::uint32_t in_nodes = 0;
    for (std::uint32_t nd = g.first_node;; nd = tree.next(nd)) {
      EXPECT_EQ(tree.level(nd), tree.level(g.first_node));  // siblings
      in_nodes += tree.count(nd);
      if (nd == g.last_node) break;
    }
    EXPECT_EQ(in_nodes, g.count);
    covered += g.count;
  }
  EXPECT_EQ(covered, tree.size());
}

TEST(Octree, CoincidentParticlesStopAtTheKeyResolution) {
  sdk::ParticleStore store;
  store.declare(sdk::field::position);
  store.resize(40);
  for (std::size_t i = 0; i < 40; ++i) store.vec3("position").set(i, Vector3d(1, 2, i < 20 ? 3 : 4));
  sdk::Octree tree;
  tree.build(std::as_const(store).vec3("position"), 4);
  std::size_t leaves = 0;
  for (std::size_t n = 0; n < tree.nodes(); ++n) leaves += tree.is_leaf(n);
  EXPECT_EQ(leaves, 2u);  // one leaf per stack of 20, at the deepest level
}

TEST(OctreeGravity, ForceErrorAgainstDirectIsSmallAndFallsWithTheta) {
  // Issue 4: rms relative force error below 1e-3 at theta = 0.5 and below 5e-3 at theta = 0.7
  // with quadrupoles, decreasing monotonically with theta, on >= 1000 particles of a uniform
  // and of a Plummer sphere. (docs/benchmarks.md has the same table for N = 1e5, 2e5.)
  for (const bool condensed : {false, true}) {
    const Cloud c = condensed ? plummer_sphere(2000, 7) : uniform_sphere(2000, 7);
    const Result ref = solve<DirectGravity>(c, kSoft);
    double previous = 0.0;
    for (const double theta : {0.3, 0.5, 0.7, 1.0}) {
      const double err = rms_relative_error(solve<OctreeGravity>(c, with(kSoft, {{"theta", theta}})), ref);
      SCOPED_TRACE((condensed ? "plummer theta " : "uniform theta ") + std::to_string(theta) + ": " +
                   std::to_string(err));
      std::printf("  %s sphere, N = 2000, theta = %.1f: rms relative force error %.3g\n",
                  condensed ? "Plummer" : "uniform", theta, err);
      EXPECT_GT(err, previous);  // monotone: a larger angle is less accurate
      if (theta == 0.5) EXPECT_LT(err, 1e-3);
      if (theta == 0.7) EXPECT_LT(err, 5e-3);
      previous = err;
    }
    // Monopoles alone are clearly worse at the same angle.
    const double mono = rms_relative_error(
        solve<OctreeGravity>(c, with(kSoft, {{"theta", 0.5}, {"quadrupole", false}})), ref);
    const double quad = rms_relative_error(solve<OctreeGravity>(c, with(kSoft, {{"theta", 0.5}})), ref);
    std::printf("  monopoles only at theta = 0.5: %.3g\n", mono);
    EXPECT_GT(mono, 1.5 * quad) << mono << " vs " << quad;
  }
}

TEST(OctreeGravity, OpeningEverythingReproducesDirectToRoundOff) {
  // At a tiny angle no node of a 500-particle sphere is accepted: the tree sums the same pairs
  // through the same loop, only in another order (with 1/r computed exactly, as the direct sum
  // does).
  const Cloud c = uniform_sphere(500, 3);
  const Overrides soft{{"softening", 0.2}};  // many pairs inside the support: the kernel law
  const Result ref = solve<DirectGravity>(c, soft);
  const Result tree = solve<OctreeGravity>(c, with(soft, {{"theta", 1e-3}, {"inverse_sqrt", std::string("exact")}}));
  EXPECT_LT(rms_relative_error(tree, ref), 1e-13);
  for (std::size_t i = 0; i < c.x.size(); ++i) EXPECT_NEAR(tree.phi[i], ref.phi[i], 1e-13 * std::abs(ref.phi[i]));
}

TEST(OctreeGravity, TheFastInverseSqrtIsWithinItsBoundOfTheExactOne) {
  // inverse_sqrt: fast (the default) takes 1/r from the AVX-512 estimate and one Newton step:
  // relative error < 1.5 * 2^-28 per 1/r, so < ~2e-8 on a pair force (1/r^3) and on every sum
  // of same-signed terms (the potential). On a CPU without AVX-512 the two are the same code.
  const Cloud c = uniform_sphere(3000, 5);
  const Overrides o{{"softening", 0.02}, {"theta", 0.4}};
  const Result exact = solve<OctreeGravity>(c, with(o, {{"inverse_sqrt", std::string("exact")}}));
  const Result fast = solve<OctreeGravity>(c, o);
  double worst_phi = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    worst_phi = std::max(worst_phi, std::abs(fast.phi[i] - exact.phi[i]) / std::abs(exact.phi[i]));
  const double rms = rms_relative_error(fast, exact);
  std::printf("  fast against exact 1/r: rms force %.3g, worst potential %.3g\n", rms, worst_phi);
  EXPECT_LT(rms, 1e-8);
  EXPECT_LT(worst_phi, 1e-8);
  if (OctreeGravity(OctreeOptions{}).fast_inverse_sqrt()) {
    // The estimate ran: its error (always from below, ~1e-9 of phi) is above round-off.
    EXPECT_GT(worst_phi, 1e-12);
  } else {
    EXPECT_EQ(worst_phi, 0.0);
  }
}

TEST(OctreeGravity, PotentialMatchesDirectAndTheUniformSphere) {
  // The potential inside a uniform sphere of mass M, radius R: -G M (3 R^2 - r^2) / (2 R^3).
  // A random sample deviates from it by shot noise (~1/sqrt(N) locally); the direct sum
  // shows the same deviation, so the tree is held to the direct sum's distance plus 1e-3.
  const Cloud c = uniform_sphere(4000, 11);
  const Result ref = solve<DirectGravity>(c, kSoft);
  const Result tree = solve<OctreeGravity>(c, with(kSoft, {{"theta", 0.5}}));
  double d_ref = 0, d_tree = 0, d_pair = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    const double r2 = c.x[i].squaredNorm();
    const double exact = -(3.0 - r2) / 2.0;
    d_ref += std::pow(ref.phi[i] / exact - 1, 2);
    d_tree += std::pow(tree.phi[i] / exact - 1, 2);
    d_pair += std::pow(tree.phi[i] / ref.phi[i] - 1, 2);
  }
  const double n = static_cast<double>(c.x.size());
  d_ref = std::sqrt(d_ref / n);
  d_tree = std::sqrt(d_tree / n);
  d_pair = std::sqrt(d_pair / n);
  EXPECT_LT(d_ref, 0.02);  // the sample is a uniform sphere to ~1 %
  EXPECT_LT(d_tree, d_ref + 1e-3);
  EXPECT_LT(d_pair, 1e-4);  // potentials converge faster than forces
}

TEST(OctreeGravity, MomentumImbalanceIsRecordedAndSmall) {
  // Barnes-Hut forces are not pairwise antisymmetric: |sum m a| / sum m |a| measures the
  // imbalance (issue 4: below 1e-4). The direct sum conserves momentum to round-off.
  for (const bool condensed : {false, true}) {
    const Cloud c = condensed ? plummer_sphere(3000, 5) : uniform_sphere(3000, 5);
    auto imbalance = [&](const Result& r) {
      Vector3d p = Vector3d::Zero();
      double s = 0;
      for (std::size_t i = 0; i < c.x.size(); ++i) {
        p += c.m[i] * r.a[i];
        s += c.m[i] * r.a[i].norm();
      }
      return p.norm() / s;
    };
    const double direct = imbalance(solve<DirectGravity>(c, kSoft));
    const double tree = imbalance(solve<OctreeGravity>(c, with(kSoft, {{"theta", 0.5}})));
    RecordProperty(condensed ? "plummer_momentum_imbalance" : "uniform_momentum_imbalance", std::to_string(tree));
    std::printf("  %s: momentum imbalance direct %.3g, octree %.3g\n", condensed ? "Plummer" : "uniform", direct, tree);
    EXPECT_LT(direct, 1e-14);
    EXPECT_LT(tree, 1e-4) << (condensed ? "plummer" : "uniform");
  }
}

TEST(OctreeGravity, RelativeCriterionAndRefitStayAccurate) {
  const Cloud c = plummer_sphere(2000, 9);
  const Result ref = solve<DirectGravity>(c, kSoft);
  // Relative criterion: the first compute is geometric; the second uses |a_old|.
  {
    OctreeGravity solver(resolved<OctreeGravity>(with(kSoft, {{"G", 1.0}, {"criterion", std::string("relative")}})));
    sdk::ParticleStore store;
    prepare(solver, store, c);
    solver.compute(store, {});
    solver.compute(store, {});
    EXPECT_LT(rms_relative_error(result_of(store), ref), 2e-3);
  }
  // Refit: a tree built on shifted positions, then moved back and refitted (as the core's one
  // index is between rebuilds) and handed in as StepInfo::tree: the same accuracy as a rebuild.
  {
    OctreeGravity solver(resolved<OctreeGravity>(with(kSoft, {{"G", 1.0}})));
    sdk::ParticleStore store;
    std::mt19937_64 rng(1);
    std::normal_distribution<double> jitter(0.0, 0.02);
    std::vector<Vector3d> shift;
    for (std::size_t i = 0; i < c.x.size(); ++i) shift.emplace_back(jitter(rng), jitter(rng), jitter(rng));
    prepare(solver, store, c, shift);
    sdk::Octree tree;
    tree.build(std::as_const(store).vec3("position"), 16);
    sdk::StepInfo step;
    step.tree = &tree;
    solver.compute(store, step);
    EXPECT_TRUE(solver.last_stats().rebuilt);
    EXPECT_TRUE(solver.last_stats().shared);
    for (std::size_t i = 0; i < c.x.size(); ++i) store.vec3("position").set(i, c.x[i]);
    tree.refit(std::as_const(store).vec3("position"));
    step.step = 1;
    const std::uint64_t builds = sdk::Octree::builds();
    solver.compute(store, step);
    EXPECT_FALSE(solver.last_stats().rebuilt);
    EXPECT_EQ(sdk::Octree::builds(), builds);  // the solver built no tree of its own
    EXPECT_LT(rms_relative_error(result_of(store), ref), 1e-3);
  }
  // Without a tree given it builds its own, and rebuild_every (options, outside a run) refits.
  {
    OctreeOptions o = OctreeGravity::declarations().read(resolved<OctreeGravity>(with(kSoft, {{"G", 1.0}})));
    o.rebuild_every = 10;
    OctreeGravity solver(o);
    sdk::ParticleStore store;
    prepare(solver, store, c);
    solver.compute(store, {});
    EXPECT_TRUE(solver.last_stats().rebuilt);
    EXPECT_FALSE(solver.last_stats().shared);
    sdk::StepInfo next;
    next.step = 1;  // not a multiple of rebuild_every: a refit
    solver.compute(store, next);
    EXPECT_FALSE(solver.last_stats().rebuilt);
    EXPECT_LT(rms_relative_error(result_of(store), ref), 1e-3);
  }
}

TEST(OctreeGravity, ResultsDoNotDependOnTheThreadCount) {
  const Cloud c = plummer_sphere(3000, 2);
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const Result one = solve<OctreeGravity>(c, kSoft);
  omp_set_num_threads(2);
  const Result two = solve<OctreeGravity>(c, kSoft);
  omp_set_num_threads(before);
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    ASSERT_EQ(std::memcmp(one.a[i].data(), two.a[i].data(), 3 * sizeof(double)), 0) << i;
    ASSERT_EQ(one.phi[i], two.phi[i]) << i;
  }
}

TEST(OctreeGravity, RefusesPlummerSoftening) {
  OctreeGravity solver(resolved<OctreeGravity>({}));
  try {
    solver.bind(sdk::GravityBindings{});
    FAIL() << "expected sdk::InputError";
  } catch (const sdk::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gravity.octree: Plummer softening has no compact support"), std::string::npos) << what;
    EXPECT_NE(what.find("softening_kernel"), std::string::npos) << what;
  }
}

TEST(DirectGravity, KernelSofteningMatchesTheTableForOnePair) {
  // Inside the support the pair law is the kernel's softened force and potential (exact
  // polynomials, sdk/kernel.hpp); beyond it Newton's.
  const auto table = ejecta::plugins::kernels::cubic_spline();
  for (const double r : {0.0, 0.3, 1.0, 1.7, 2.0, 2.5}) {
    Cloud c;
    c.x = {Vector3d(0.1, 0.2, 0.3), Vector3d(0.1 + r, 0.2, 0.3)};
    c.m = {2.0, 3.0};
    const Result res = solve<DirectGravity>(c, {{"softening", 1.0}});
    const double f = r > 0 ? table.softened_force(r, 1.0) : 0.0;
    EXPECT_NEAR(res.a[0].x(), 3.0 * f, 1e-14) << r;
    EXPECT_NEAR(res.a[1].x(), -2.0 * f, 1e-14) << r;
    EXPECT_NEAR(res.phi[0], 3.0 * table.softened_potential(r, 1.0), 1e-14) << r;
    if (r >= 2.0) EXPECT_NEAR(res.phi[0], -3.0 / r, 1e-14) << r;
  }
}
