// Direct-sum gravity throughput: pair interactions per second (N (N-1) per compute).
//   build/release/bench/bench_gravity_direct --benchmark_counters_tabular=true
// Set OMP_NUM_THREADS=1 for the per-core figure of docs/benchmarks.md. Sources are a uniform
// cube of side 2000 km; the cubic-spline softening (eps = 1 km: almost every pair is far, as in
// a production run) and the Plummer law are measured separately.
#include <benchmark/benchmark.h>

#include <random>

#include "../../plugins/gravity-direct/direct_gravity.hpp"
#include "../../plugins/kernels/kernel_catalogue.hpp"

using namespace ejecta;

namespace {

sdk::Parameters parameters(double eps) {
  sdk::Parameters p;
  for (const auto& spec : plugins::gravity_direct::DirectGravity::schema().specs())
    p.set(spec.name, spec.default_value);
  p.set("softening", eps);
  return p;
}

void run(benchmark::State& state, bool kernel) {
  const auto n = static_cast<std::size_t>(state.range(0));
  sdk::ParticleStore store;
  plugins::gravity_direct::DirectGravity gravity(parameters(1e3));
  sdk::GravityBindings bind;
  if (kernel) bind.softening_kernel = plugins::kernels::cubic_spline();
  gravity.bind(bind);
  store.declare(sdk::field::position);
  store.declare(sdk::field::mass);
  gravity.declare_fields(store);
  store.resize(n);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  auto x = store.vec3("position");
  for (std::size_t i = 0; i < n; ++i) {
    x.set(i, {u(rng), u(rng), u(rng)});
    store.real("mass")[i] = 1e18;
  }
  gravity.setup(store, sdk::SceneInfo{});
  for (auto _ : state) {
    gravity.compute(store, {});
    benchmark::DoNotOptimize(store.real("potential").data());
  }
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(n) * static_cast<double>(n - 1),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void BM_DirectKernel(benchmark::State& state) { run(state, true); }
void BM_DirectPlummer(benchmark::State& state) { run(state, false); }

}  // namespace

BENCHMARK(BM_DirectKernel)->Arg(4000)->Arg(16000)->Arg(64000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DirectPlummer)->Arg(4000)->Arg(16000)->Arg(64000)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
