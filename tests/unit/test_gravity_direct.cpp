// gravity.direct: the exact softened pairwise sum, exercised directly (not through the loader).
// The analytic references: the Plummer pair law, Newton's third law, and the potential inside a
// uniform sphere.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "../../plugins/gravity-direct/direct_gravity.hpp"
#include "../../plugins/placers/grid_placer.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "test_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
using ejecta::plugins::gravity_direct::DirectGravity;
using Eigen::Vector3d;
constexpr double G = sdk::constants::G;

// The resolved parameters as the scenario loader would hand them over: every declared name,
// defaults filled in, then the overrides.
sdk::Parameters resolved(const std::vector<std::pair<std::string, sdk::ParamValue>>& overrides = {}) {
  sdk::Parameters p;
  const sdk::ParameterSchema schema = DirectGravity::schema();  // outlives the loop
  for (const auto& spec : schema.specs()) p.set(spec.name, spec.default_value);
  for (const auto& [name, value] : overrides) p.set(name, value);
  return p;
}

// A store holding the given particles, with every field the solver declares.
void fill(sdk::ParticleStore& store, DirectGravity& gravity, const std::vector<Vector3d>& x,
          const std::vector<double>& m) {
  gravity.declare_fields(store);
  store.resize(x.size());
  const sdk::Vec3Span pos = store.vec3("position");
  const auto mass = store.real("mass");
  for (std::size_t i = 0; i < x.size(); ++i) {
    pos.set(i, x[i]);
    mass[i] = m[i];
  }
}

Vector3d acceleration(const sdk::ParticleStore& store, std::size_t i) {
  return store.vec3("acceleration")[i];
}

void zero_acceleration(sdk::ParticleStore& store) {
  const sdk::Vec3Span a = store.vec3("acceleration");
  for (std::size_t i = 0; i < a.size(); ++i) a.set(i, Vector3d::Zero());
}

std::vector<double> copy_field(const sdk::ParticleStore& store, const char* name) {
  std::vector<double> out;
  const int c = sdk::components(store.spec(name).type);
  for (int k = 0; k < c; ++k) {
    const auto s = store.component(name, k);
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(DirectGravity, SchemaDeclaresDefaultsAndRanges) {
  const sdk::ParameterSchema s = DirectGravity::schema();
  ASSERT_NE(s.find("G"), nullptr);
  EXPECT_EQ(std::get<double>(s.find("G")->default_value), G);
  EXPECT_TRUE(s.find("G")->min_exclusive);
  ASSERT_NE(s.find("softening"), nullptr);
  EXPECT_TRUE(s.find("softening")->optional());
  EXPECT_EQ(s.find("softening")->dimension, sdk::dim::length);
  ASSERT_NE(s.find("softening_factor"), nullptr);
  // Its default depends on the law and the scene (1 x h, 1 or 0.5 x spacing): see softening.hpp.
  EXPECT_TRUE(s.find("softening_factor")->optional());
  // The law is the core key physics.gravity.softening_kernel, handed over by bind().
  EXPECT_EQ(s.find("softening_kernel"), nullptr);
}

TEST(DirectGravity, TwoParticlesMatchThePlummerLaw) {
  const double eps = 2.0e4;
  DirectGravity gravity(resolved({{"softening", eps}}));
  sdk::ParticleStore store;
  const Vector3d x1(1.0e5, -2.0e5, 3.0e4);
  const Vector3d x2 = x1 + 1.3e5 * Vector3d(3.0, 4.0, 12.0) / 13.0;
  const double m1 = 3.0e20, m2 = 5.0e21;
  fill(store, gravity, {x1, x2}, {m1, m2});
  gravity.setup(store, sdk::SceneInfo{});
  gravity.compute(store, sdk::StepInfo{});

  const Vector3d d = x2 - x1;
  const double s2 = d.squaredNorm() + eps * eps;
  const Vector3d a1 = G * m2 * d / (s2 * std::sqrt(s2));
  const Vector3d a2 = -G * m1 * d / (s2 * std::sqrt(s2));
  const double phi1 = -G * m2 / std::sqrt(s2), phi2 = -G * m1 / std::sqrt(s2);
  const auto pot = store.real("potential");
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(acceleration(store, 0)[k], a1[k], 1e-14 * a1.norm()) << k;
    EXPECT_NEAR(acceleration(store, 1)[k], a2[k], 1e-14 * a2.norm()) << k;
  }
  EXPECT_NEAR(pot[0], phi1, 1e-14 * std::abs(phi1));
  EXPECT_NEAR(pot[1], phi2, 1e-14 * std::abs(phi2));
  // The gravity part is also written on its own; with "acceleration" zeroed they agree.
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_EQ(store.vec3("gravity_acceleration")[i], acceleration(store, i));
  EXPECT_EQ(gravity.softening_length(), eps);
  EXPECT_EQ(gravity.last_pair_count(), 2);
}

TEST(DirectGravity, AddsIntoAccelerationAndOverwritesPotential) {
  DirectGravity gravity(resolved({{"softening", 1.0e3}}));
  sdk::ParticleStore store;
  fill(store, gravity, {Vector3d(0, 0, 0), Vector3d(1e4, 0, 0), Vector3d(0, 2e4, 0)},
       {1e18, 2e18, 3e18});
  gravity.setup(store, sdk::SceneInfo{});
  const sdk::Vec3Span a = store.vec3("acceleration");
  for (std::size_t i = 0; i < 3; ++i) a.set(i, Vector3d(1.0, -2.0, 3.0));
  store.real("potential")[1] = 123.0;  // stale value from an earlier step
  gravity.compute(store, sdk::StepInfo{});
  const sdk::Vec3Span g = store.vec3("gravity_acceleration");
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.x[i], 1.0 + g.x[i]);
    EXPECT_EQ(a.y[i], -2.0 + g.y[i]);
    EXPECT_EQ(a.z[i], 3.0 + g.z[i]);
  }
  EXPECT_LT(store.real("potential")[1], 0.0);
}

TEST(DirectGravity, ALoneParticleFeelsNothing) {
  // The self term is excluded from both the force and the potential.
  DirectGravity gravity(resolved({{"softening", 1.0}}));
  sdk::ParticleStore store;
  fill(store, gravity, {Vector3d(5, 6, 7)}, {1e20});
  gravity.setup(store, sdk::SceneInfo{});
  gravity.compute(store, sdk::StepInfo{});
  EXPECT_EQ(acceleration(store, 0), Vector3d::Zero());
  EXPECT_EQ(store.real("potential")[0], 0.0);
  EXPECT_EQ(gravity.last_pair_count(), 0);
}

TEST(DirectGravity, SofteningDefaultsToAFractionOfTheSpacing) {
  sdk::SceneInfo scene;
  scene.spacing = 1000.0;
  {
    DirectGravity gravity(resolved());
    sdk::ParticleStore store;
    fill(store, gravity, {Vector3d::Zero()}, {1.0});
    EXPECT_EQ(gravity.softening_length(), 0.0);  // not resolved before setup()
    gravity.setup(store, scene);
    EXPECT_EQ(gravity.softening_length(), 500.0);
    EXPECT_EQ(gravity.approximations(), "plummer softening, eps = 500 m (0.5 x node spacing)")
        << gravity.approximations();
  }
  {
    DirectGravity gravity(resolved({{"softening_factor", 0.25}}));
    sdk::ParticleStore store;
    fill(store, gravity, {Vector3d::Zero()}, {1.0});
    gravity.setup(store, scene);
    EXPECT_EQ(gravity.softening_length(), 250.0);
  }
  {  // an explicit softening wins over the factor
    DirectGravity gravity(resolved({{"softening", 42.0}, {"softening_factor", 0.25}}));
    sdk::ParticleStore store;
    fill(store, gravity, {Vector3d::Zero()}, {1.0});
    gravity.setup(store, scene);
    EXPECT_EQ(gravity.softening_length(), 42.0);
  }
}

TEST(DirectGravity, NoSofteningAndNoSpacingIsAnInputError) {
  DirectGravity gravity(resolved());
  sdk::ParticleStore store;
  fill(store, gravity, {Vector3d::Zero()}, {1.0});
  try {
    gravity.setup(store, sdk::SceneInfo{});
    FAIL() << "expected sdk::InputError";
  } catch (const sdk::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gravity.direct: no softening length"), std::string::npos) << what;
    EXPECT_NE(what.find("spacing = 0 m"), std::string::npos) << what;
  }
}

TEST(DirectGravity, TheDeclaredRangesRefuseBadParameters) {
  // Refused where the parameters are read (the solver does not check them again).
  const sdk::ParameterSchema schema = DirectGravity::schema();
  for (const char* bad : {"{G: 0}", "{G: .inf}", "{softening_factor: -1}", "{softening_factor: .inf}", "{softening: -1}",
                          "{softening: .inf}"})
    EXPECT_NE(ejecta::test::loader_refusal(schema, bad).find("is out of range"), std::string::npos) << bad;
  EXPECT_EQ(ejecta::test::loader_refusal(schema, "{softening: 0, G: 1}"), "");
  DirectGravity gravity(resolved({{"softening", 1.0}}));
  sdk::ParticleStore store;
  EXPECT_THROW(gravity.compute(store, sdk::StepInfo{}), sdk::RuntimeError);  // before setup()
}

TEST(DirectGravity, GParameterScalesEverything) {
  const std::vector<Vector3d> x{Vector3d(0, 0, 0), Vector3d(3, 1, 0), Vector3d(-1, 2, 5)};
  const std::vector<double> m{1.0, 2.0, 0.5};
  DirectGravity si(resolved({{"softening", 0.1}}));
  DirectGravity unit(resolved({{"softening", 0.1}, {"G", 1.0}}));
  sdk::ParticleStore a, b;
  fill(a, si, x, m);
  fill(b, unit, x, m);
  si.setup(a, {});
  unit.setup(b, {});
  si.compute(a, {});
  unit.compute(b, {});
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(acceleration(a, i)[k], G * acceleration(b, i)[k], 1e-15 * G * acceleration(b, i).norm());
    EXPECT_NEAR(a.real("potential")[i], G * b.real("potential")[i], 1e-15 * G * std::abs(b.real("potential")[i]));
  }
}

TEST(DirectGravity, TotalMomentumIsConservedToRoundOff) {
  // Each pair force is evaluated twice, once from each side, from bitwise-identical r^2: the
  // sum of m a cancels to round-off.
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0e6, 1.0e6), um(0.5e20, 1.5e20);
  std::vector<Vector3d> x(500);
  std::vector<double> m(500);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = Vector3d(u(rng), u(rng), u(rng));
    m[i] = um(rng);
  }
  DirectGravity gravity(resolved({{"softening", 1.0e4}}));
  sdk::ParticleStore store;
  fill(store, gravity, x, m);
  gravity.setup(store, {});
  gravity.compute(store, {});
  Vector3d total = Vector3d::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    total += m[i] * acceleration(store, i);
    scale += m[i] * acceleration(store, i).norm();
  }
  EXPECT_LT(total.norm() / scale, 1e-13) << "sum m a = " << total.transpose();
  EXPECT_EQ(gravity.last_pair_count(), std::int64_t{500} * 499);
}

TEST(DirectGravity, PotentialOfAUniformSphere) {
  // 2176 grid nodes (16 across) of equal mass stand in for a uniform sphere; inside it
  //   phi(r) = -G M (3 R^2 - r^2) / (2 R^3),
  // with R the radius of the sphere of the nodes' volume N d^3 (each node stands for one cell).
  // A lattice is not a continuum, and the difference is known: the potential at a site of a
  // simple cubic lattice, less that of the smeared-out mass, is +2.837297 G m / d (the sc
  // lattice constant; Coldwell-Horsfall & Maradudin 1960), which is 1.05 % of G M / R here.
  // Plummer softening makes it shallower still, by about 2 pi G rho eps^2 ln(R / eps) (the
  // softening deficit integrated over the body): ~3.4 G m / d more at eps = d / 2. So:
  //  - nearly unsoftened (eps = d / 100): the mean offset over r < R/2 (away from the jagged
  //    surface) matches 2.8373 G m / d within 2 % (measured 0.6 %), and phi matches the
  //    analytic value within 1 % (measured 0.76 %);
  //  - at the default eps = d / 2: within 2.5 % (measured 1.65 %);
  //  - in both, the shape (phi - analytic, less the mean offset) stays within 1 % of the
  //    analytic rise from r = 0 to R/2, G M (R/2)^2 / (2 R^3) (measured 0.4 %): the radial
  //    profile is right, the shell theorem holds for the lattice.
  sdk::PlacementRequest req;
  req.radius = 1.0e6;
  req.nodes_across = 16;
  const sdk::Placement placed = ejecta::plugins::placers::GridPlacer().place(req);
  const std::size_t n = placed.positions.size();
  ASSERT_EQ(n, 2176u);
  const double M = 1.0e21, m = M / static_cast<double>(n), d = placed.spacing;
  const double R = std::cbrt(3.0 * static_cast<double>(n) / (4.0 * sdk::constants::pi)) * d;
  const auto analytic = [&](double r) { return -G * M * (3.0 * R * R - r * r) / (2.0 * R * R * R); };
  const double shape_range = G * M * (0.5 * R) * (0.5 * R) / (2.0 * R * R * R);
  std::vector<std::size_t> inner;  // r < R/2
  for (std::size_t i = 0; i < n; ++i)
    if (placed.positions[i].norm() < 0.5 * R) inner.push_back(i);
  ASSERT_GT(inner.size(), 200u);

  for (const double factor : {0.01, 0.5}) {
    DirectGravity gravity(resolved({{"softening_factor", factor}}));
    sdk::ParticleStore store;
    fill(store, gravity, placed.positions, std::vector<double>(n, m));
    sdk::SceneInfo scene;
    scene.spacing = d;
    gravity.setup(store, scene);
    gravity.compute(store, {});
    const auto phi = store.real("potential");

    double offset = 0.0;  // mean of phi - analytic over the inner nodes
    for (std::size_t i : inner) offset += phi[i] - analytic(placed.positions[i].norm());
    offset /= static_cast<double>(inner.size());
    double worst_abs = 0.0, worst_shape = 0.0;
    for (std::size_t i : inner) {
      const double r = placed.positions[i].norm();
      worst_abs = std::max(worst_abs, std::abs(phi[i] / analytic(r) - 1.0));
      worst_shape = std::max(worst_shape, std::abs(phi[i] - analytic(r) - offset) / shape_range);
    }
    if (factor < 0.1) {
      EXPECT_NEAR(offset / (G * m / d), 2.837297, 0.02 * 2.837297);
      EXPECT_LT(worst_abs, 0.01);
    } else {
      EXPECT_GT(offset / (G * m / d), 2.837297);  // softening only makes it shallower
      EXPECT_LT(worst_abs, 0.025);
    }
    EXPECT_LT(worst_shape, 0.01) << "eps = " << factor << " d";
  }
}

TEST(DirectGravity, ResultsAreBitwiseDeterministic) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vector3d> x(777);
  std::vector<double> m(777);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = Vector3d(u(rng), u(rng), u(rng));
    m[i] = 1.0 + 0.5 * u(rng);
  }
  DirectGravity gravity(resolved({{"softening", 0.01}, {"G", 1.0}}));
  sdk::ParticleStore store;
  fill(store, gravity, x, m);
  gravity.setup(store, {});

  const int threads = omp_get_max_threads();
  gravity.compute(store, {});
  const auto a1 = copy_field(store, "acceleration");
  const auto p1 = copy_field(store, "potential");
  zero_acceleration(store);
  gravity.compute(store, {});
  EXPECT_TRUE(bitwise_equal(a1, copy_field(store, "acceleration")));
  EXPECT_TRUE(bitwise_equal(p1, copy_field(store, "potential")));
  // Each target sums its sources in a fixed order, so the thread count does not matter either.
  for (int t : {1, 3}) {
    omp_set_num_threads(t);
    zero_acceleration(store);
    gravity.compute(store, {});
    EXPECT_TRUE(bitwise_equal(a1, copy_field(store, "acceleration"))) << t << " threads";
    EXPECT_TRUE(bitwise_equal(p1, copy_field(store, "potential"))) << t << " threads";
  }
  omp_set_num_threads(threads);
}

TEST(DirectGravity, FollowsTheStoreWhenItIsResized) {
  DirectGravity gravity(resolved({{"softening", 0.0}, {"G", 1.0}}));
  sdk::ParticleStore store;
  fill(store, gravity, {Vector3d(0, 0, 0), Vector3d(1, 0, 0)}, {1.0, 1.0});
  gravity.setup(store, {});
  store.resize(3);  // a particle added after setup(): spans must be re-resolved
  store.vec3("position").set(2, Vector3d(0, 2, 0));
  store.real("mass")[2] = 4.0;
  gravity.compute(store, {});
  EXPECT_EQ(gravity.last_pair_count(), 6);
  // Unsoftened: a_0 = (1, 0, 0) / 1 + 4 (0, 2, 0) / 8 = (1, 1, 0).
  EXPECT_NEAR(acceleration(store, 0).x(), 1.0, 1e-15);
  EXPECT_NEAR(acceleration(store, 0).y(), 1.0, 1e-15);
  EXPECT_NEAR(store.real("potential")[0], -(1.0 + 2.0), 1e-15);
}
