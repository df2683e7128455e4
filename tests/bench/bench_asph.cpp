// What tensor smoothing costs: one rate evaluation (Hydro::compute, the whole of it: the search,
// the density where summed, the EOS, the pair loops, and for asph the tensor metric, the velocity
// gradient, dH/dt and the ideal H) of hydro.sph and hydro.asph on the same particles, and the
// 3x3 eigen-decomposition asph leans on, Eigen's closed form against its iterative solver.
//   OMP_NUM_THREADS=1 build/release/bench/bench_asph --benchmark_counters_tabular=true
// (docs/benchmarks.md, "Tensor smoothing, what it costs"; docs/asph.md).
//
// The particles: a periodic 32^3 lattice (32,768 particles) in the unit cube, every coordinate
// jittered by +-0.15 spacing, smooth plus random velocities, densities within 20 % and an ideal
// gas: the unit tests' jittered lattice, larger. Cases: sph at its default eta (1.2 for the
// cubic spline), asph at nodes_per_h 1.2 (the same neighbour number) and 2.01 (its default,
// SPHERAL's), and asph with h_evolution: integrate (no ideal H). Counters: particles_per_s
// (one compute over every particle), neighbours (the mean of the symmetric list's rows).
//
// The eigen cases: 2^16 symmetric positive-definite matrices, "random" (eigenvalues spread over
// a factor 10, random axes) or "nearly_isotropic" (two equal eigenvalues and a third within
// 1e-12 to 1e-4 of them, random axes: the common ASPH tensor on a lattice); per matrix,
// eigenvalues and eigenvectors. Counters: worst_error, the largest |Q L Q^T - A| / |A| of the
// set, and worst_orthogonality, the largest |Q^T Q - I|.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "../../plugins/eos-ideal-gas/ideal_gas_eos.hpp"
#include "../../plugins/hydro-asph/asph_hydro.hpp"
#include "../../plugins/hydro-sph/sph_hydro.hpp"
#include "../../plugins/kernels/kernel_catalogue.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/particles.hpp"

using namespace ejecta;
namespace field = sdk::field;

namespace {

constexpr int kSide = 32;

sdk::HydroBindings gas_bindings() {
  plugins::eos_ideal_gas::IdealGasOptions gas;
  gas.gamma = 5.0 / 3.0;
  return {plugins::kernels::cubic_spline(), {std::make_shared<plugins::eos_ideal_gas::IdealGasEos>(gas)}, {"gas"}};
}

sdk::SceneInfo unit_box() {
  sdk::SceneInfo scene;
  scene.spacing = 1.0 / kSide;
  for (int k = 0; k < 3; ++k) {
    scene.domain.periodic[k] = true;
    scene.domain.lower[k] = 0;
    scene.domain.upper[k] = 1;
  }
  return scene;
}

// The jittered lattice into `s`, set up for `hydro` (its setup() and constrain(): for asph the
// start's ideal-H iterations, outside the timing).
void build(sdk::ParticleStore& s, sdk::Hydro& hydro) {
  hydro.bind(gas_bindings());
  for (const sdk::FieldSpec* f : std::initializer_list<const sdk::FieldSpec*>{
           &field::position, &field::velocity, &field::acceleration, &field::mass, &field::id})
    s.declare(*f);
  hydro.declare_fields(s);
  const std::size_t n = std::size_t(kSide) * kSide * kSide;
  s.resize(n);
  auto x = s.vec3(field::position.name);
  auto v = s.vec3(field::velocity.name);
  auto m = s.real(field::mass.name);
  auto rho = s.real(field::density.name);
  auto u = s.real(field::internal_energy.name);
  auto id = s.integer(field::id.name);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double d = 1.0 / kSide, k = 2 * sdk::constants::pi;
  std::size_t i = 0;
  for (int a = 0; a < kSide; ++a)
    for (int b = 0; b < kSide; ++b)
      for (int c = 0; c < kSide; ++c, ++i) {
        const Eigen::Vector3d p((a + 0.5 + 0.15 * U(rng)) * d, (b + 0.5 + 0.15 * U(rng)) * d,
                                (c + 0.5 + 0.15 * U(rng)) * d);
        x.set(i, p);
        v.set(i, Eigen::Vector3d(0.3 * std::sin(k * p.y()) + 0.05 * U(rng), 0.2 * std::cos(k * p.z()) + 0.05 * U(rng),
                                 -0.3 * std::sin(k * p.x()) + 0.05 * U(rng)));
        m[i] = d * d * d;
        rho[i] = 1.0 + 0.2 * U(rng);
        u[i] = 1.0 + 0.3 * std::sin(k * p.x()) + 0.1 * U(rng);
        id[i] = static_cast<std::int64_t>(i);
      }
  hydro.setup(s, unit_box());
  hydro.constrain(s);
}

void run_compute(benchmark::State& state, sdk::Hydro& hydro) {
  sdk::ParticleStore s;
  build(s, hydro);
  const sdk::StepInfo step;  // every particle; no tree given: the solver builds its own, as both do
  hydro.compute(s, step);    // warm: buffers sized
  for (auto _ : state) {
    hydro.compute(s, step);
    benchmark::ClobberMemory();
  }
  const double n = static_cast<double>(s.size());
  state.counters["particles_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Sph(benchmark::State& state) {
  plugins::sph::SphHydro hydro(plugins::sph::SphOptions{});
  run_compute(state, hydro);
}

void BM_Asph(benchmark::State& state, double nodes_per_h, bool ideal) {
  plugins::asph::AsphOptions o;
  o.nodes_per_h = nodes_per_h;
  o.ideal = ideal;
  plugins::asph::AsphHydro hydro(o);
  run_compute(state, hydro);
}

// ---- the 3x3 eigen-decomposition -------------------------------------------------------------

using Mat = Eigen::Matrix3d;
using Solver = Eigen::SelfAdjointEigenSolver<Mat>;

std::vector<Mat> matrices(bool nearly_isotropic) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<Mat> out(1 << 16);
  for (Mat& A : out) {
    const Eigen::Matrix3d Q = Eigen::Quaterniond(U(rng), U(rng), U(rng), U(rng)).normalized().toRotationMatrix();
    if (nearly_isotropic) {
      // Two equal axes and a third off by 1e-12 to 1e-4 (a lattice's symmetry), random axes.
      const Eigen::Vector3d l(1.0, 1.0, 1.0 + std::pow(10.0, -8.0 + 4.0 * U(rng)));
      A = (1.0 + 0.5 * U(rng)) * (Q * l.asDiagonal() * Q.transpose());
    } else {
      const Eigen::Vector3d l(1.0, 1.0 + 4.5 * (1 + U(rng)), 1.0 + 4.5 * (1 + U(rng)));
      A = Q * l.asDiagonal() * Q.transpose();
    }
  }
  return out;
}

void BM_Eigen(benchmark::State& state, bool direct, bool nearly_isotropic) {
  const std::vector<Mat> set = matrices(nearly_isotropic);
  double worst = 0, worst_orthogonality = 0;
  for (const Mat& A : set) {
    Solver es;
    if (direct) es.computeDirect(A);
    else es.compute(A);
    const Mat& V = es.eigenvectors();
    const Mat back = V * es.eigenvalues().asDiagonal() * V.transpose();
    worst = std::max(worst, (back - A).norm() / A.norm());
    worst_orthogonality = std::max(worst_orthogonality, (V.transpose() * V - Mat::Identity()).norm());
  }
  for (auto _ : state)
    for (const Mat& A : set) {
      Solver es;
      if (direct) es.computeDirect(A);
      else es.compute(A);
      benchmark::DoNotOptimize(es.eigenvectors().data());
    }
  state.counters["s_per_matrix"] = benchmark::Counter(
      static_cast<double>(set.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["worst_error"] = worst;
  state.counters["worst_orthogonality"] = worst_orthogonality;
}

}  // namespace

BENCHMARK(BM_Sph)->Name("compute/sph_eta_1.2")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Asph, nph_1.2, 1.2, true)->Name("compute/asph_nodes_per_h_1.2")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Asph, nph_2.01, 2.01, true)->Name("compute/asph_nodes_per_h_2.01")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Asph, integrate, 1.2, false)->Name("compute/asph_nodes_per_h_1.2_integrate")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Eigen, direct_random, true, false)->Name("eigen3x3/closed_form/random")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Eigen, iterative_random, false, false)->Name("eigen3x3/iterative/random")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Eigen, direct_iso, true, true)->Name("eigen3x3/closed_form/nearly_isotropic")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Eigen, iterative_iso, false, true)->Name("eigen3x3/iterative/nearly_isotropic")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
