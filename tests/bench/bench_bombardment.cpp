// Throughput of the bombardment Monte Carlo's pieces: an outcome model judging a block of 4096
// collisions (ls12, power-law), and whole runs of `ejecta mc` (core::run_bombardment) on a
// Mimas-like target with ISD comets, reported as impacts per second.
//   OMP_NUM_THREADS=1 build/release/bench/bench_bombardment --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "../../plugins/scaling/ls12_model.hpp"
#include "../../plugins/scaling/power_law_model.hpp"
#include "../../plugins/scaling/segmented_power_law.hpp"
#include "ejecta/tools/bombardment.hpp"

using namespace ejecta;
namespace sc = ejecta::plugins::scaling;

namespace {

constexpr std::size_t kBlock = 4096;
constexpr double kPi = 3.14159265358979323846;

// A block of comet impacts on a 200 km ice moon: ISD radii (r_min = 1 km), 5-40 km/s, 0-90 deg.
struct Block {
  std::vector<double> tm, tr, m, r, v, a, m_tr, q, q_star;
  std::vector<std::uint8_t> regime;
  Block() : tm(kBlock, 4.0 / 3.0 * kPi * 8e15 * 1000.0), tr(kBlock, 2e5), m(kBlock), r(kBlock), v(kBlock), a(kBlock),
            m_tr(kBlock), q(kBlock), q_star(kBlock), regime(kBlock) {
    const sc::SegmentedPowerLaw isd(sc::SegmentedPowerLaw::isd(1000.0));
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < kBlock; ++i) {
      r[i] = isd.sample(u(g));
      m[i] = 4.0 / 3.0 * kPi * 1000.0 * r[i] * r[i] * r[i];
      v[i] = 5e3 + 3.5e4 * u(g);
      a[i] = std::asin(std::sqrt(u(g)));
    }
  }
  sdk::CollisionBatch in() const { return {tm, tr, m, r, v, a}; }
  sdk::OutcomeBatch out() { return {m_tr, q, q_star, regime}; }
};

template <class Model>
void judge(benchmark::State& state, const Model& model) {
  Block b;
  for (auto _ : state) {
    model.evaluate(b.in(), b.out());
    benchmark::DoNotOptimize(b.m_tr.data());
    benchmark::ClobberMemory();
  }
  state.counters["collisions/s"] = benchmark::Counter(double(state.iterations()) * kBlock, benchmark::Counter::kIsRate);
}

void BM_Ls12Block(benchmark::State& state) { judge(state, sc::Ls12Model(sc::Ls12Options{})); }
BENCHMARK(BM_Ls12Block);

void BM_PowerLawBlock(benchmark::State& state) {
  sc::PowerLawOptions o;
  o.B = 0.05;
  o.b = 1.1876;
  judge(state, sc::PowerLawModel(o));
}
BENCHMARK(BM_PowerLawBlock);

// Whole Monte Carlo runs: 100 runs of a Poisson number (mean 1e4) of ISD comets on one target,
// with Rayleigh speeds and isotropic angles: drawing, sampling, judging and tallying.
void BM_MonteCarloRuns(benchmark::State& state) {
  core::BombardmentScenario s;
  s.runs = 100;
  s.threads = 1;
  s.thresholds = {1.0, 2.0, 3.0};
  s.impactor_density = 1000.0;
  s.angle.kind = core::ParameterDistribution::Kind::isotropic;
  core::BombardmentTarget t;
  t.name = "Mimas";
  t.radius = 198.2e3;
  t.density = 1149.0;
  t.mass = 4.0 / 3.0 * kPi * std::pow(t.radius, 3) * t.density;
  t.mean_impactors = 1e4;
  t.speed.kind = core::ParameterDistribution::Kind::rayleigh;
  t.speed.sigma = 27e3 / std::sqrt(kPi / 2);
  s.targets.push_back(t);
  core::BombardmentComponents c;
  c.sizes = std::make_shared<sc::SegmentedPowerLaw>(sc::SegmentedPowerLaw::isd(1000.0));
  c.outcome = std::make_shared<sc::Ls12Model>(sc::Ls12Options{});
  double impacts = 0.0;
  for (auto _ : state) {
    const auto r = core::run_bombardment(s, c);
    impacts += r.targets[0].impactors_drawn * double(s.runs);
    benchmark::DoNotOptimize(r.targets[0].mean_count.data());
  }
  state.counters["impacts/s"] = benchmark::Counter(impacts, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MonteCarloRuns)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
