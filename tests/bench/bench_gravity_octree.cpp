// Octree gravity: tree build time, force time and rms force error against the exact sum.
//   OMP_NUM_THREADS=1 build/release/bench/bench_gravity_octree --benchmark_counters_tabular=true
// Particles: a uniform sphere (radius 1000 km, total mass 1e21 kg), cubic-spline softening with
// eps = 1/10 of the mean spacing at N = 2e5. The error counter is the rms of |a - a_exact| /
// |a_exact| over 1000 targets spread through the set, a_exact from an exact sum over all N
// sources with the same softening (computed once per N, outside the timed loop).
// BM_Crossover* time both solvers on the same sets, for the N where the tree starts to win.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "../../plugins/gravity-direct/direct_gravity.hpp"
#include "../../plugins/gravity-octree/octree_gravity.hpp"
#include "../../plugins/kernels/kernel_catalogue.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/octree.hpp"

using namespace ejecta;

namespace {

constexpr double kRadius = 1.0e6;
constexpr double kEps = 0.1 * 2.0 * kRadius / 58.0;  // 1/10 of the spacing of 2e5 in the sphere

template <class Solver>
sdk::Parameters parameters(const std::vector<std::pair<std::string, sdk::ParamValue>>& o) {
  sdk::Parameters p;
  for (const auto& spec : sdk::schema_of<Solver>().specs()) p.set(spec.name, spec.default_value);
  p.set("softening", kEps);
  for (const auto& [k, v] : o) p.set(k, v);
  return p;
}

// Declares position and mass unless declared, allocates, and fills the sphere (same seed: the
// same set for every benchmark of a given N).
void fill_sphere(sdk::ParticleStore& store, std::size_t n) {
  if (!store.has(sdk::field::position.name)) store.declare(sdk::field::position);
  if (!store.has(sdk::field::mass.name)) store.declare(sdk::field::mass);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-kRadius, kRadius);
  std::vector<Eigen::Vector3d> x;
  while (x.size() < n) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    if (p.norm() < kRadius) x.push_back(p);
  }
  store.resize(n);
  auto pos = store.vec3("position");
  for (std::size_t i = 0; i < n; ++i) {
    pos.set(i, x[i]);
    store.real("mass")[i] = 1e21 / static_cast<double>(n);
  }
}

template <class Solver>
std::unique_ptr<Solver> make(sdk::ParticleStore& store,
                             const std::vector<std::pair<std::string, sdk::ParamValue>>& o = {}) {
  auto s = std::make_unique<Solver>(parameters<Solver>(o));
  sdk::GravityBindings bind;
  bind.softening_kernel = plugins::kernels::cubic_spline();
  s->bind(bind);
  s->declare_fields(store);
  return s;
}

// Exact accelerations of 1000 sample targets, by N.
const std::vector<Eigen::Vector3d>& exact(std::size_t n, std::vector<std::size_t>& sample) {
  static std::map<std::size_t, std::pair<std::vector<std::size_t>, std::vector<Eigen::Vector3d>>> cache;
  auto& entry = cache[n];
  if (entry.second.empty()) {
    sdk::ParticleStore store;
    fill_sphere(store, n);
    const auto table = plugins::kernels::cubic_spline();
    const auto pos = std::as_const(store).vec3("position");
    const auto m = std::as_const(store).real("mass");
    const std::size_t stride = std::max<std::size_t>(1, n / 1000);
    for (std::size_t i = 0; i < n; i += stride) entry.first.push_back(i);
    entry.second.resize(entry.first.size());
#pragma omp parallel for schedule(dynamic, 8)
    for (std::size_t s = 0; s < entry.first.size(); ++s) {
      const std::size_t i = entry.first[s];
      Eigen::Vector3d a = Eigen::Vector3d::Zero();
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const Eigen::Vector3d d = pos[j] - pos[i];
        a += m[j] * table.softened_force_over_r(d.norm(), kEps) * d;
      }
      entry.second[s] = sdk::constants::G * a;
    }
  }
  sample = entry.first;
  return entry.second;
}

void BM_OctreeBuild(benchmark::State& state) {
  sdk::ParticleStore store;
  fill_sphere(store, static_cast<std::size_t>(state.range(0)));
  sdk::Octree tree;
  for (auto _ : state) {
    tree.build(std::as_const(store).vec3("position"), 8);
    benchmark::DoNotOptimize(tree.nodes());
  }
  state.counters["nodes"] = static_cast<double>(tree.nodes());
}

void BM_OctreeForces(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  // Tuning knobs: EJECTA_BENCH_LEAF (the index's leaf size, run.tree_leaf_size; default 32 as
  // in a run), EJECTA_BENCH_GROUP (group_size), EJECTA_BENCH_INVERSE_SQRT (fast or exact) and
  // EJECTA_BENCH_THETA (replaces the argument's theta, for equal-error comparisons).
  double theta = static_cast<double>(state.range(1)) / 10.0;
  if (const char* v = std::getenv("EJECTA_BENCH_THETA")) theta = std::atof(v);
  sdk::ParticleStore store;
  std::vector<std::pair<std::string, sdk::ParamValue>> o{{"theta", theta}};
  int leaf = 32;
  if (const char* v = std::getenv("EJECTA_BENCH_LEAF")) leaf = std::atoi(v);
  if (const char* v = std::getenv("EJECTA_BENCH_GROUP")) o.push_back({"group_size", std::int64_t{std::atoi(v)}});
  if (const char* v = std::getenv("EJECTA_BENCH_INVERSE_SQRT")) o.push_back({"inverse_sqrt", std::string(v)});
  auto solver = make<plugins::gravity_octree::OctreeGravity>(store, o);
  fill_sphere(store, n);
  solver->setup(store, sdk::SceneInfo{});
  // As in a run: the core builds the one index each step and hands it over (timed with the
  // forces, as the solver's own build was).
  sdk::Octree tree;
  sdk::StepInfo step;
  for (auto _ : state) {
    tree.build(std::as_const(store).vec3("position"), leaf);
    step.tree = &tree;
    solver->compute(store, step);
    benchmark::DoNotOptimize(store.real("potential").data());
  }
  state.counters["leaf"] = leaf;
  std::vector<std::size_t> sample;
  const auto& ref = exact(n, sample);
  double e2 = 0;
  for (std::size_t s = 0; s < sample.size(); ++s) {
    const Eigen::Vector3d a = store.vec3("gravity_acceleration")[sample[s]];
    e2 += (a - ref[s]).squaredNorm() / ref[s].squaredNorm();
  }
  const auto& st = solver->last_stats();
  state.counters["theta"] = theta;
  state.counters["group_mean"] = static_cast<double>(n) / static_cast<double>(st.groups);
  state.counters["rms_error"] = std::sqrt(e2 / static_cast<double>(sample.size()));
  state.counters["pp_per_target"] = static_cast<double>(st.particle_interactions) / static_cast<double>(n);
  state.counters["pn_per_target"] = static_cast<double>(st.node_interactions) / static_cast<double>(n);
}

template <class Solver>
void crossover(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  sdk::ParticleStore store;
  auto solver = make<Solver>(store);
  fill_sphere(store, n);
  solver->setup(store, sdk::SceneInfo{});
  for (auto _ : state) {
    solver->compute(store, {});
    benchmark::DoNotOptimize(store.real("potential").data());
  }
}
void BM_CrossoverDirect(benchmark::State& s) { crossover<plugins::gravity_direct::DirectGravity>(s); }
void BM_CrossoverOctree(benchmark::State& s) { crossover<plugins::gravity_octree::OctreeGravity>(s); }

}  // namespace

BENCHMARK(BM_OctreeBuild)->Arg(100000)->Arg(200000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OctreeForces)
    ->ArgsProduct({{100000, 200000}, {3, 5, 7, 10}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_CrossoverDirect)->RangeMultiplier(2)->Range(1000, 16000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CrossoverOctree)->RangeMultiplier(2)->Range(1000, 16000)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
