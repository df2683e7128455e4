// SPH pair-loop throughput: the density summation and the force loop of hydro.sph
// (plugins/hydro-sph/sph_loops.hpp, the code the plugin runs) and the neighbour-list builds
// that feed them, in pairs per second.
//   OMP_NUM_THREADS=1 build/release/bench/bench_sph --benchmark_counters_tabular=true
//   OMP_NUM_THREADS=2 build/release/bench/bench_sph --benchmark_counters_tabular=true
// Set OMP_NUM_THREADS=1 for the per-core figure of docs/benchmarks.md.
//
// The particles: a 58^3 cubic lattice (195,112 particles, spacing 1) with every coordinate
// jittered uniformly by +-0.1 spacing, then permuted into Morton order (sdk::morton_order) as
// the scheduler does; open space (no periodic axes). Unit masses, so the density is ~1;
// h = eta (m / rho)^(1/3) with eta = 1.18, which gives 4 pi / 3 (2 eta)^3 = 55 neighbours for
// the cubic spline (support 2h). An ideal gas (gamma = 5/3, u = 1 +- 10 %) fills P and c from
// the summed density; velocities are Gaussian with sigma = 0.1 c, so about half of the pairs
// approach (v_ij . x_ij < 0) and take the viscosity branch (counter visc_fraction).
//
// Counters: pairs_per_s counts the entries of the CSR list the loop walks. The gather list
// (density) holds each neighbour of i once, self excluded (the self term is added per
// particle). The symmetric list (forces) holds every unordered pair twice, once from each side,
// and the force loop evaluates both: pairs_per_s counts ordered pairs (i, j) and
// unordered_pairs_per_s is half of it.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "../../plugins/hydro-sph/sph_loops.hpp"
#include "../../plugins/kernels/kernel_catalogue.hpp"
#include "ejecta/sdk/neighbours.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/tree_neighbours.hpp"

using namespace ejecta;

namespace {

constexpr int kSide = 58;
constexpr double kEta = 1.18;
constexpr double kGamma = 5.0 / 3.0;

struct Particles {
  std::size_t n = 0;
  std::vector<double> x, y, z, vx, vy, vz, m, h, rho, P, c, radius;
  std::vector<double> ax, ay, az, du, drho, vsig;
  sdk::KernelTable kernel = plugins::kernels::cubic_spline();
  sdk::Domain domain;  // open space
  double cell = 0;     // the grid's cell size: the (common) search radius, as the plugin picks it
  sdk::NeighbourList gather, symmetric;
  double visc_fraction = 0;

  sdk::ConstVec3Span positions() const { return {x.data(), y.data(), z.data(), n}; }
  plugins::sph::SphArrays arrays() {
    plugins::sph::SphArrays a;
    a.n = n;
    a.x = x.data(), a.y = y.data(), a.z = z.data();
    a.vx = vx.data(), a.vy = vy.data(), a.vz = vz.data();
    a.m = m.data(), a.rho = rho.data(), a.P = P.data(), a.c = c.data(), a.h = h.data();
    a.ax = ax.data(), a.ay = ay.data(), a.az = az.data();
    a.du = du.data(), a.drho = drho.data(), a.vsig = vsig.data();
    return a;
  }
};

Particles make_particles() {
  Particles p;
  const std::size_t n = static_cast<std::size_t>(kSide) * kSide * kSide;
  p.n = n;
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  std::vector<double> x0(n), y0(n), z0(n);
  std::size_t i = 0;
  for (int a = 0; a < kSide; ++a)
    for (int b = 0; b < kSide; ++b)
      for (int c = 0; c < kSide; ++c, ++i) {
        x0[i] = a + jitter(rng);
        y0[i] = b + jitter(rng);
        z0[i] = c + jitter(rng);
      }
  const std::vector<std::size_t> order = sdk::morton_order({x0.data(), y0.data(), z0.data(), n});
  p.x.resize(n), p.y.resize(n), p.z.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p.x[k] = x0[order[k]];
    p.y[k] = y0[order[k]];
    p.z[k] = z0[order[k]];
  }
  p.m.assign(n, 1.0);
  p.h.assign(n, kEta);  // eta (m / rho)^(1/3), m = rho = 1
  p.radius.assign(n, p.kernel.support() * kEta);
  p.cell = p.kernel.support() * kEta;
  p.rho.assign(n, 1.0);
  p.ax.assign(n, 0.0), p.ay.assign(n, 0.0), p.az.assign(n, 0.0);
  p.du.assign(n, 0.0), p.drho.assign(n, 0.0), p.vsig.assign(n, 0.0);

  sdk::NeighbourSearch search;
  search.build(p.positions(), p.cell, p.domain);
  search.gather(p.positions(), p.radius, p.gather);
  search.symmetric(p.positions(), p.radius, p.symmetric);

  // Densities from the summation itself, then an ideal gas on them.
  p.kernel.dispatch([&](auto w) {
    plugins::sph::density_summation<decltype(w)::value, false>(p.kernel, p.domain, p.gather, p.x.data(), p.y.data(),
                                                               p.z.data(), p.m.data(), p.h.data(), p.rho.data(), n);
  });
  std::uniform_real_distribution<double> energy(0.9, 1.1);
  std::normal_distribution<double> gauss(0.0, 1.0);
  p.P.resize(n), p.c.resize(n), p.vx.resize(n), p.vy.resize(n), p.vz.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double u = energy(rng);
    p.P[k] = (kGamma - 1) * p.rho[k] * u;
    p.c[k] = std::sqrt(kGamma * (kGamma - 1) * u);
    const double s = 0.1 * p.c[k];
    p.vx[k] = s * gauss(rng);
    p.vy[k] = s * gauss(rng);
    p.vz[k] = s * gauss(rng);
  }
  std::int64_t approaching = 0;
  for (std::size_t a = 0; a < n; ++a)
    for (std::int64_t s = p.symmetric.offset[a]; s < p.symmetric.offset[a + 1]; ++s) {
      const std::uint32_t b = p.symmetric.index[s];
      const double d = (p.vx[a] - p.vx[b]) * (p.x[a] - p.x[b]) + (p.vy[a] - p.vy[b]) * (p.y[a] - p.y[b]) +
                       (p.vz[a] - p.vz[b]) * (p.z[a] - p.z[b]);
      approaching += d < 0;
    }
  p.visc_fraction = static_cast<double>(approaching) / static_cast<double>(p.symmetric.pairs());
  return p;
}

Particles& particles() {
  static Particles p = make_particles();
  return p;
}

void common_counters(benchmark::State& state, const Particles& p, const sdk::NeighbourList& list) {
  state.counters["particles"] = static_cast<double>(p.n);
  state.counters["nb_per_particle"] = static_cast<double>(list.pairs()) / static_cast<double>(p.n);
}

// rho_i = sum_j m_j W(r_ij, h_i) over the prebuilt gather list (~55 entries per particle).
void BM_DensitySummation(benchmark::State& state) {
  Particles& p = particles();
  std::vector<double> rho(p.n);
  for (auto _ : state) {
    p.kernel.dispatch([&](auto w) {
      plugins::sph::density_summation<decltype(w)::value, false>(p.kernel, p.domain, p.gather, p.x.data(), p.y.data(),
                                                                 p.z.data(), p.m.data(), p.h.data(), rho.data(), p.n);
    });
    benchmark::DoNotOptimize(rho.data());
    benchmark::ClobberMemory();
  }
  const double pairs = static_cast<double>(p.gather.pairs());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * p.gather.pairs());
  state.SetLabel("gather list, items = (i, j) entries, self excluded");
  state.counters["pairs_per_s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  common_counters(state, p, p.gather);
}
BENCHMARK(BM_DensitySummation)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The full force loop: pressure, viscosity, energy, continuity and signal speed (no Balsara
// switch, no XSPH) over the prebuilt symmetric list. The accelerations accumulate across
// iterations (forces() adds to them), which costs nothing extra.
void BM_Forces(benchmark::State& state) {
  Particles& p = particles();
  const plugins::sph::SphArrays a = p.arrays();
  const plugins::sph::SphCoefficients k{1.0, 2.0, 0.0};
  for (auto _ : state) {
    p.kernel.dispatch([&](auto w) { plugins::sph::forces<decltype(w)::value, false>(p.kernel, p.domain, p.symmetric, a, k); });
    benchmark::DoNotOptimize(p.ax.data());
    benchmark::ClobberMemory();
  }
  const double pairs = static_cast<double>(p.symmetric.pairs());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * p.symmetric.pairs());
  state.SetLabel("symmetric list, items = ordered pairs (each unordered pair visited twice)");
  state.counters["pairs_per_s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["unordered_pairs_per_s"] =
      benchmark::Counter(0.5 * pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["visc_fraction"] = p.visc_fraction;
  common_counters(state, p, p.symmetric);
}
BENCHMARK(BM_Forces)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Neighbour lists from scratch: the cell grid (build) and the gather query, as summation
// density does per round.
void BM_NeighbourBuildGather(benchmark::State& state) {
  Particles& p = particles();
  sdk::NeighbourSearch search;
  sdk::NeighbourList list;
  for (auto _ : state) {
    search.build(p.positions(), p.cell, p.domain);
    search.gather(p.positions(), p.radius, list);
    benchmark::DoNotOptimize(list.index.data());
  }
  const double pairs = static_cast<double>(list.pairs());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * list.pairs());
  state.SetLabel("build + gather, items = list entries");
  state.counters["pairs_per_s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  common_counters(state, p, list);
}
BENCHMARK(BM_NeighbourBuildGather)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The cell grid and the symmetric list (gather united with its transpose), as the force
// computation does per step.
void BM_NeighbourBuildSymmetric(benchmark::State& state) {
  Particles& p = particles();
  sdk::NeighbourSearch search;
  sdk::NeighbourList list;
  for (auto _ : state) {
    search.build(p.positions(), p.cell, p.domain);
    search.symmetric(p.positions(), p.radius, list);
    benchmark::DoNotOptimize(list.index.data());
  }
  const double pairs = static_cast<double>(list.pairs());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * list.pairs());
  state.SetLabel("build + symmetric, items = list entries (ordered pairs)");
  state.counters["pairs_per_s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["unordered_pairs_per_s"] =
      benchmark::Counter(0.5 * pairs, benchmark::Counter::kIsIterationInvariantRate);
  common_counters(state, p, list);
}
BENCHMARK(BM_NeighbourBuildSymmetric)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The same lists from the simulation's one index: the octree build (leaf size 32, as the
// scheduler builds it) and the grouped tree search (tree_neighbours.hpp).
template <bool Symmetric>
void tree_build_and_search(benchmark::State& state) {
  Particles& p = particles();
  sdk::Octree tree;
  sdk::TreeNeighbours search;
  sdk::NeighbourList list;
  for (auto _ : state) {
    tree.build(p.positions(), 32);
    if (Symmetric) search.symmetric(tree, p.radius, {}, list, p.domain);
    else search.gather(tree, p.radius, {}, list, p.domain);
    benchmark::DoNotOptimize(list.index.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * list.pairs());
  state.SetLabel(Symmetric ? "octree build + symmetric, items = list entries (ordered pairs)"
                           : "octree build + gather, items = list entries");
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(list.pairs()), benchmark::Counter::kIsIterationInvariantRate);
  common_counters(state, p, list);
}
void BM_TreeBuildGather(benchmark::State& state) { tree_build_and_search<false>(state); }
void BM_TreeBuildSymmetric(benchmark::State& state) { tree_build_and_search<true>(state); }
BENCHMARK(BM_TreeBuildGather)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_TreeBuildSymmetric)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
