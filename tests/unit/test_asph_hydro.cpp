// hydro.asph: the isotropic reduction to hydro.sph, the ideal H of a stretched lattice,
// solid-body rotation (no spurious anisotropy; an anisotropic H turns with the flow), and the
// pairwise antisymmetry that conserves momentum and energy with random anisotropic H.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "../../plugins/eos-ideal-gas/ideal_gas_eos.hpp"
#include "../../plugins/hydro-asph/asph_hydro.hpp"
#include "../../plugins/hydro-sph/sph_hydro.hpp"
#include "../../plugins/kernels/kernel_catalogue.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/fields.hpp"

namespace {

using namespace ejecta;
namespace field = sdk::field;
using plugins::asph::AsphHydro;
using plugins::asph::AsphOptions;
using Mat = Eigen::Matrix3d;

// Per-particle initial state.
struct State {
  std::vector<Eigen::Vector3d> x, v;
  std::vector<double> m, rho, u;
};

sdk::HydroBindings gas_bindings() {
  plugins::eos_ideal_gas::IdealGasOptions gas;
  gas.gamma = 5.0 / 3.0;
  return {plugins::kernels::cubic_spline(), {std::make_shared<plugins::eos_ideal_gas::IdealGasEos>(gas)}, {"gas"}};
}

// Declares, allocates and fills a store for `hydro`, then runs its setup() and constrain().
void build(sdk::ParticleStore& s, sdk::Hydro& hydro, const State& st, const sdk::SceneInfo& scene) {
  hydro.bind(gas_bindings());
  for (const sdk::FieldSpec* f : std::initializer_list<const sdk::FieldSpec*>{
           &field::position, &field::velocity, &field::acceleration, &field::mass, &field::id})
    s.declare(*f);
  hydro.declare_fields(s);
  s.resize(st.x.size());
  auto x = s.vec3(field::position.name);
  auto v = s.vec3(field::velocity.name);
  auto m = s.real(field::mass.name);
  auto rho = s.real(field::density.name);
  auto u = s.real(field::internal_energy.name);
  auto id = s.integer(field::id.name);
  for (std::size_t i = 0; i < st.x.size(); ++i) {
    x.set(i, st.x[i]);
    v.set(i, st.v[i]);
    m[i] = st.m[i], rho[i] = st.rho[i], u[i] = st.u[i];
    id[i] = static_cast<std::int64_t>(i);
  }
  hydro.setup(s, scene);
  hydro.constrain(s);
}

Mat tensor(const sdk::ParticleStore& s, std::size_t i) {
  const auto c = [&](int k) { return s.component(plugins::asph::smoothing_tensor.name, k)[i]; };
  Mat H;
  H << c(0), c(1), c(2), c(1), c(3), c(4), c(2), c(4), c(5);
  return H;
}
void set_tensor(sdk::ParticleStore& s, std::size_t i, const Mat& H) {
  const double v[6] = {H(0, 0), H(0, 1), H(0, 2), H(1, 1), H(1, 2), H(2, 2)};
  for (int k = 0; k < 6; ++k) s.component(plugins::asph::smoothing_tensor.name, k)[i] = v[k];
}
Mat rate(const sdk::ParticleStore& s, std::size_t i) {
  const auto c = [&](int k) { return s.component(plugins::asph::smoothing_tensor_rate.name, k)[i]; };
  Mat H;
  H << c(0), c(1), c(2), c(1), c(3), c(4), c(2), c(4), c(5);
  return H;
}
double aspect(const Mat& H) {
  Eigen::SelfAdjointEigenSolver<Mat> es(H);
  return es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
}

sdk::SceneInfo periodic_box(double lx, double ly, double lz, double spacing) {
  sdk::SceneInfo scene;
  scene.spacing = spacing;
  const double L[3] = {lx, ly, lz};
  for (int k = 0; k < 3; ++k) {
    scene.domain.periodic[k] = true;
    scene.domain.lower[k] = 0;
    scene.domain.upper[k] = L[k];
  }
  return scene;
}

// A periodic n^3 lattice in the unit cube, jittered, with smooth plus random velocities,
// densities (so h differs between neighbours) and internal energies.
State jittered_lattice(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State st;
  const double d = 1.0 / n, k = 2 * sdk::constants::pi;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        Eigen::Vector3d x((a + 0.5 + 0.15 * U(rng)) * d, (b + 0.5 + 0.15 * U(rng)) * d, (c + 0.5 + 0.15 * U(rng)) * d);
        st.x.push_back(x);
        st.v.push_back({0.3 * std::sin(k * x.y()) + 0.05 * U(rng), 0.2 * std::cos(k * x.z()) + 0.05 * U(rng),
                        -0.3 * std::sin(k * x.x()) + 0.05 * U(rng)});
        st.m.push_back(d * d * d);
        st.rho.push_back(1.0 + 0.2 * U(rng));
        st.u.push_back(1.0 + 0.3 * std::sin(k * x.x()) + 0.1 * U(rng));
      }
  return st;
}

double max_abs(std::span<const double> a) {
  double m = 0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}
double max_diff(std::span<const double> a, std::span<const double> b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST(AsphHydro, IsotropicTensorGivesSphRates) {
  // H = I / h with sph's h: every rate equals sph's to round-off (viscosity, Balsara and XSPH on).
  const State st = jittered_lattice(12, 7);
  const sdk::SceneInfo scene = periodic_box(1, 1, 1, 1.0 / 12);
  for (bool summation_rates : {false}) {
    (void)summation_rates;
    plugins::sph::SphOptions so;
    so.balsara = true;
    so.xsph = 0.5;
    plugins::sph::SphHydro sph(so);
    sdk::ParticleStore a;
    build(a, sph, st, scene);
    AsphOptions ao;
    ao.balsara = true;
    ao.xsph = 0.5;
    ao.start_iterations = 0;
    AsphHydro asph(ao);
    sdk::ParticleStore b;
    build(b, asph, st, scene);
    ASSERT_DOUBLE_EQ(sph.h_max(), asph.h_max());
    const auto h = a.real(field::smoothing_length.name);
    for (std::size_t i = 0; i < b.size(); ++i) set_tensor(b, i, Mat::Identity() / h[i]);
    asph.constrain(b);  // h = det(H)^(-1/3), no limit bites
    EXPECT_LT(max_diff(h, b.real(field::smoothing_length.name)) / max_abs(h), 1e-15);
    sph.compute(a, {});
    asph.compute(b, {});
    double worst = 0;
    for (const char* name : {"acceleration"})
      for (int c = 0; c < 3; ++c) {
        const auto fa = a.component(name, c), fb = b.component(name, c);
        worst = std::max(worst, max_diff(fa, fb) / max_abs(fa));
      }
    for (const sdk::FieldSpec* f : std::initializer_list<const sdk::FieldSpec*>{
             &field::internal_energy_rate, &field::density_rate, &field::signal_speed, &field::balsara,
             &field::velocity_divergence}) {
      const auto fa = a.real(f->name), fb = b.real(f->name);
      const double rel = max_diff(fa, fb) / max_abs(fa);
      EXPECT_LT(rel, 1e-12) << f->name;
      worst = std::max(worst, rel);
    }
    for (int c = 0; c < 3; ++c) {
      const auto fa = a.component("xsph_velocity", c), fb = b.component("xsph_velocity", c);
      worst = std::max(worst, max_diff(fa, fb) / max_abs(fa));
    }
    std::printf("asph vs sph, H = I/h: largest relative difference of any rate %.3g\n", worst);
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(AsphHydro, IdealHOfALatticeStretchedFourTimesHasAspectFour) {
  // Spacings (4d, d, d) in a periodic box: the converged ideal H has eigenvalues in the ratio 4
  // (the neighbours then look like a cubic lattice in eta space), and nodes_per_h d along y, z.
  for (double nph : {1.5, 2.01}) {
    SCOPED_TRACE(nph);
    const double d = 1.0;
    const int ny = nph < 2 ? 26 : 34, nx = (ny + 3) / 4;
    State st;
    for (int a = 0; a < nx; ++a)
      for (int b = 0; b < ny; ++b)
        for (int c = 0; c < ny; ++c) {
          st.x.push_back({(a + 0.5) * 4 * d, (b + 0.5) * d, (c + 0.5) * d});
          st.v.push_back({0, 0, 0});
          st.m.push_back(4 * d * d * d);
          st.rho.push_back(1.0);
          st.u.push_back(1.0);
        }
    AsphOptions ao;
    ao.nodes_per_h = nph;
    ao.start_iterations = 0;
    ao.h_max = 0.249 * ny * d;
    AsphHydro asph(ao);
    sdk::ParticleStore s;
    build(s, asph, st, periodic_box(4 * d * nx, ny * d, ny * d, d));
    EXPECT_LT(aspect(tensor(s, 0)), 1.0 + 1e-12);
    if (nph < 2) {
      // The run-time path: compute() measures, the next constrain() applies the ideal H.
      for (int round = 0; round < 25; ++round) {
        asph.compute(s, {});
        asph.constrain(s);
      }
    } else {
      const int rounds = asph.iterate_ideal_h(s, 40, 1e-3);
      EXPECT_LT(rounds, 40) << "the ideal-H iteration did not converge";
    }
    double lo = 1e9, hi = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double r = aspect(tensor(s, i));
      lo = std::min(lo, r), hi = std::max(hi, r);
    }
    Eigen::SelfAdjointEigenSolver<Mat> es(tensor(s, 0));
    std::printf("stretched lattice, nodes_per_h %.2f: eigenvalue ratio %.5f to %.5f, axes h = %.4f %.4f %.4f d\n", nph,
                lo, hi, 1 / es.eigenvalues()[2], 1 / es.eigenvalues()[1], 1 / es.eigenvalues()[0]);
    EXPECT_NEAR(lo, 4.0, 0.4);
    EXPECT_NEAR(hi, 4.0, 0.4);
    // The long axis lies along x.
    EXPECT_GT(std::abs(es.eigenvectors().col(0).x()), 0.999);
    EXPECT_NEAR(1 / es.eigenvalues()[2], nph * d, 0.1 * nph * d);
    if (nph > 2) {
      // SPHERAL's own moment (p = 1) on the same lattice: biased toward isotropy.
      AsphOptions spheral = ao;
      spheral.moment_power = 1;
      AsphHydro classic(spheral);
      sdk::ParticleStore s1;
      build(s1, classic, st, periodic_box(4 * d * nx, ny * d, ny * d, d));
      classic.iterate_ideal_h(s1, 40, 1e-3);
      const double r1 = aspect(tensor(s1, 0));
      std::printf("stretched lattice, nodes_per_h 2.01, moment_power 1 (SPHERAL): eigenvalue ratio %.4f\n", r1);
      EXPECT_GT(r1, 2.0);
      EXPECT_LT(r1, 3.5);
    }
  }
}

TEST(AsphHydro, IdealHOfABodyStaysNearlyIsotropicAtItsSurface) {
  // A ball of radius 8 cut from a cubic lattice: the surface layer's neighbours fill a plane and
  // a half-space. Thirty ideal-H updates must not flatten or stretch the surface kernels (an
  // eta-space moment fed back into H does: aspect 10, the limit, within ten updates).
  State st;
  const int R = 8;
  for (int a = -R; a <= R; ++a)
    for (int b = -R; b <= R; ++b)
      for (int c = -R; c <= R; ++c)
        if (a * a + b * b + c * c <= R * R) {
          st.x.push_back({double(a), double(b), double(c)});
          st.v.push_back({0, 0, 0});
          st.m.push_back(1.0), st.rho.push_back(1.0), st.u.push_back(1.0);
        }
  for (int power : {8, 1}) {
    SCOPED_TRACE(power);
    AsphOptions ao;
    ao.moment_power = power;
    ao.start_iterations = 0;
    AsphHydro asph(ao);
    sdk::ParticleStore s;
    sdk::SceneInfo scene;
    scene.spacing = 1.0;
    build(s, asph, st, scene);
    asph.iterate_ideal_h(s, 30, 0.0);
    double worst = 0;
    for (std::size_t i = 0; i < s.size(); ++i) worst = std::max(worst, aspect(tensor(s, i)));
    std::printf("ball of radius 8, moment_power %d: largest eigenvalue ratio after 30 ideal-H updates %.4f\n", power,
                worst);
    EXPECT_LT(worst, 2.0);
  }
}

// A 14^3 cubic lattice (open space, spacing 1) turning about z at omega = 1 through a quarter
// turn, its positions rotated exactly and v = omega z x (x - c).
struct Rotation {
  static constexpr int n = 14;
  static constexpr double omega = 1.0;
  State st;
  Eigen::Vector3d centre{0.5 * (n - 1), 0.5 * (n - 1), 0.5 * (n - 1)};
  std::vector<std::size_t> interior;  // at least 5 spacings from every face
  Rotation() {
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c) {
          st.x.push_back({double(a), double(b), double(c)});
          st.v.push_back({0, 0, 0});
          st.m.push_back(1.0);
          st.rho.push_back(1.0);
          st.u.push_back(1.0);
          if (std::min({a, b, c, n - 1 - a, n - 1 - b, n - 1 - c}) >= 5) interior.push_back(st.x.size() - 1);
        }
  }
  void place(sdk::ParticleStore& s, double angle) const {
    auto x = s.vec3(field::position.name);
    auto v = s.vec3(field::velocity.name);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (std::size_t i = 0; i < st.x.size(); ++i) {
      const Eigen::Vector3d r = R * (st.x[i] - centre);
      x.set(i, centre + r);
      v.set(i, {-omega * r.y(), omega * r.x(), 0.0});
    }
    auto a = s.vec3(field::acceleration.name);
    std::fill_n(a.x, a.n, 0.0), std::fill_n(a.y, a.n, 0.0), std::fill_n(a.z, a.n, 0.0);
  }
};

// h_evolution: integrate, no start iterations, h_max 4 spacings: H moves by dH/dt alone.
AsphOptions integrate_only() {
  AsphOptions ao;
  ao.ideal = false;
  ao.start_iterations = 0;
  ao.h_max = 4.0;
  return ao;
}

sdk::SceneInfo spacing_one() {
  sdk::SceneInfo scene;
  scene.spacing = 1.0;
  return scene;
}

// H integrated alone (h_evolution: integrate) with Heun's method from H0 through `steps` steps of
// dt, the particles placed by place(t) (positions and velocities at time t) before each rate.
template <class Place>
std::vector<Mat> integrate_tensors(AsphHydro& asph, sdk::ParticleStore& s, const Mat& H0, int steps, double dt,
                                   Place place) {
  std::vector<Mat> H(s.size(), H0), k1(s.size());
  for (int k = 0; k < steps; ++k) {
    place(dt * k);
    for (std::size_t i = 0; i < s.size(); ++i) set_tensor(s, i, H[i]);
    asph.compute(s, {});
    for (std::size_t i = 0; i < s.size(); ++i) k1[i] = rate(s, i), set_tensor(s, i, H[i] + dt * k1[i]);
    place(dt * (k + 1));
    asph.compute(s, {});
    for (std::size_t i = 0; i < s.size(); ++i) H[i] += 0.5 * dt * (k1[i] + rate(s, i));
  }
  return H;
}

TEST(AsphHydro, SolidBodyRotationGrowsNoAnisotropy) {
  Rotation rot;
  AsphOptions ao;
  ao.nodes_per_h = 1.2;
  ao.start_iterations = 5;
  AsphHydro asph(ao);
  sdk::ParticleStore s;
  sdk::SceneInfo scene;
  scene.spacing = 1.0;
  build(s, asph, rot.st, scene);
  const int steps = 40;
  const double dt = 0.5 * sdk::constants::pi / rot.omega / steps;
  double worst = 0;
  for (int k = 1; k <= steps; ++k) {
    rot.place(s, rot.omega * dt * k);
    asph.compute(s, {});
    for (std::size_t i = 0; i < s.size(); ++i) set_tensor(s, i, tensor(s, i) + dt * rate(s, i));
    asph.constrain(s);  // the ideal H of the rotated lattice
    for (std::size_t i : rot.interior) worst = std::max(worst, aspect(tensor(s, i)));
  }
  std::printf("solid-body rotation, ideal H: largest interior eigenvalue ratio over a quarter turn %.6f\n", worst);
  EXPECT_LT(worst, 1.02);
}

TEST(AsphHydro, AnisotropicTensorTurnsWithASolidBodyRotation) {
  // h_evolution: integrate; H0 with its long axis along x, integrated (Heun) through a quarter
  // turn: the long axis must end along y, H = R H0 R^T.
  Rotation rot;
  AsphHydro asph(integrate_only());
  sdk::ParticleStore s;
  build(s, asph, rot.st, spacing_one());
  const Mat H0 = Eigen::Vector3d(1 / 2.0, 1 / 1.2, 1 / 1.2).asDiagonal();
  const int steps = 60;
  const double dt = 0.5 * sdk::constants::pi / rot.omega / steps;
  const std::vector<Mat> H =
      integrate_tensors(asph, s, H0, steps, dt, [&](double t) { rot.place(s, rot.omega * t); });
  const Mat expect = Eigen::Vector3d(1 / 1.2, 1 / 2.0, 1 / 1.2).asDiagonal();
  double worst = 0;
  for (std::size_t i : rot.interior) worst = std::max(worst, (H[i] - expect).norm() / expect.norm());
  std::printf("solid-body rotation, integrated anisotropic H: largest interior |H - R H0 R^T| / |H| %.4g\n", worst);
  EXPECT_LT(worst, 0.03);
}

TEST(AsphHydro, IntegratedTensorFollowsAShearingFlow) {
  // h_evolution: integrate; the 14^3 lattice in a simple shear v_x = gamma (y - c_y), its
  // positions moved exactly (x = x0 + gamma t (y0 - c_y)), from an isotropic H0 = I / 1.2 to
  // gamma t = 0.6 (Heun). The kernel's metric must be the flow's: H^2 = F^-T H0^2 F^-1 with
  // F = I + gamma t e_x e_y^T, an ellipsoid of aspect 1.81 with its long axis 37 degrees from
  // x, from the SPH estimate of the velocity gradient alone.
  Rotation lattice;  // its positions, interior and centre; the motion is a shear here
  const double gamma = 1.0, end = 0.6;
  AsphHydro asph(integrate_only());
  sdk::ParticleStore s;
  build(s, asph, lattice.st, spacing_one());
  const Mat H0 = Mat::Identity() / 1.2;
  auto place = [&](double t) {
    auto x = s.vec3(field::position.name);
    auto v = s.vec3(field::velocity.name);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Eigen::Vector3d& x0 = lattice.st.x[i];
      const double dy = x0.y() - lattice.centre.y();
      x.set(i, {x0.x() + gamma * t * dy, x0.y(), x0.z()});
      v.set(i, {gamma * dy, 0.0, 0.0});
    }
  };
  const int steps = 40;
  const std::vector<Mat> H = integrate_tensors(asph, s, H0, steps, end / gamma / steps, place);
  Mat F = Mat::Identity();
  F(0, 1) = gamma * end;
  const Mat G = F.inverse().transpose() * H0 * H0 * F.inverse();
  double worst = 0, worst_aspect = 0;
  for (std::size_t i : lattice.interior) {
    worst = std::max(worst, (H[i] * H[i] - G).norm() / G.norm());
    // H = G^(1/2): its eigenvalue ratio is the square root of G's.
    worst_aspect = std::max(worst_aspect, std::abs(aspect(H[i]) / std::sqrt(aspect(G)) - 1.0));
  }
  std::printf("shearing flow, integrated H: largest interior |H^2 - F^-T H0^2 F^-1| / |.| %.4g (aspect %.3f)\n", worst,
              std::sqrt(aspect(G)));
  EXPECT_LT(worst, 0.03);
  EXPECT_LT(worst_aspect, 0.03);
}

TEST(AsphHydro, PairSumsConserveMomentumAndEnergyWithRandomAnisotropicTensors) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  State st;
  const int n = 600;
  for (int i = 0; i < n; ++i) {
    st.x.push_back({U(rng), U(rng), U(rng)});
    st.v.push_back({2 * U(rng) - 1, 2 * U(rng) - 1, 2 * U(rng) - 1});
    st.m.push_back((0.5 + U(rng)) / n);
    st.rho.push_back(0.5 + U(rng));
    st.u.push_back(0.5 + U(rng));
  }
  for (bool summation : {false, true}) {
    SCOPED_TRACE(summation);
    AsphOptions ao;
    ao.summation = summation;
    ao.balsara = true;
    ao.start_iterations = 0;
    ao.h_max = 1.0;
    AsphHydro asph(ao);
    sdk::ParticleStore s;
    sdk::SceneInfo scene;
    scene.spacing = 1.0 / 8;
    build(s, asph, st, scene);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Eigen::Quaterniond q(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5);
      const Mat Q = q.normalized().toRotationMatrix();
      const Eigen::Vector3d l(1 / (0.08 + 0.12 * U(rng)), 1 / (0.08 + 0.12 * U(rng)), 1 / (0.08 + 0.12 * U(rng)));
      set_tensor(s, i, Q * l.asDiagonal() * Q.transpose());
    }
    asph.constrain(s);
    asph.compute(s, {});
    const auto a = s.vec3(field::acceleration.name), v = s.vec3(field::velocity.name);
    const auto m = s.real(field::mass.name), du = s.real(field::internal_energy_rate.name);
    double p[3] = {0, 0, 0}, pscale = 0, e = 0, escale = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      p[0] += m[i] * a.x[i], p[1] += m[i] * a.y[i], p[2] += m[i] * a.z[i];
      pscale += m[i] * std::sqrt(a.x[i] * a.x[i] + a.y[i] * a.y[i] + a.z[i] * a.z[i]);
      const double work = m[i] * (v.x[i] * a.x[i] + v.y[i] * a.y[i] + v.z[i] * a.z[i]);
      e += work + m[i] * du[i];
      escale += std::abs(work) + std::abs(m[i] * du[i]);
    }
    const double dp = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) / pscale, de = std::abs(e) / escale;
    std::printf("random cloud, anisotropic H (%s): |sum m a| / sum m|a| = %.3g, |dE/dt| / scale = %.3g\n",
                summation ? "summation" : "continuity", dp, de);
    EXPECT_LT(dp, 1e-13);
    EXPECT_LT(de, 1e-13);
  }
}

TEST(AsphHydro, LonelyParticlesGrowTowardHMaxAndCollinearOnesStayFinite) {
  // Two particles far apart (no neighbours), and a line of particles (a rank-one moment).
  State st;
  for (int i = 0; i < 2; ++i) st.x.push_back({100.0 * i, 0, 0});
  for (int i = 0; i < 10; ++i) st.x.push_back({0.5 * i, 50.0, 0});
  for (std::size_t i = 0; i < st.x.size(); ++i) {
    st.v.push_back({0, 0, 0});
    st.m.push_back(1.0), st.rho.push_back(1.0), st.u.push_back(1.0);
  }
  AsphOptions ao;
  ao.start_iterations = 0;
  ao.h_max = 5.0;
  AsphHydro asph(ao);
  sdk::ParticleStore s;
  sdk::SceneInfo scene;
  scene.spacing = 0.5;
  build(s, asph, st, scene);
  for (int round = 0; round < 12; ++round) {
    asph.compute(s, {});
    asph.constrain(s);
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Mat H = tensor(s, i);
    ASSERT_TRUE(H.allFinite()) << i;
    Eigen::SelfAdjointEigenSolver<Mat> es(H);
    EXPECT_GE(es.eigenvalues().minCoeff(), 1 / 5.0 * (1 - 1e-12)) << i;
    EXPECT_LE(aspect(H), 10.0 * (1 + 1e-12)) << i;
  }
  // The lonely ones reached h_max on every axis.
  EXPECT_NEAR(s.real(field::smoothing_length.name)[0], 5.0, 1e-9);
}

}  // namespace
