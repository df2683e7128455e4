// The bombardment Monte Carlo's runs (bombardment.hpp): random impact histories per target,
// judged in batches by the outcome model.
#include "ejecta/tools/bombardment.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>

#include "ejecta/core/limits.hpp"
#include "ejecta/tools/random_streams.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::core {

namespace {
constexpr double kPi = sdk::constants::pi;
// Impacts are drawn and judged this many at a time: one batch call per block keeps the outcome
// model's loop vectorisable and the buffers in cache.
constexpr std::size_t kBlock = 4096;
using Clock = std::chrono::steady_clock;
}  // namespace

double ParameterDistribution::draw(std::mt19937_64& g) const {
  switch (kind) {
    case Kind::fixed: return value;
    case Kind::uniform: return min + (max - min) * uniform01(g);
    case Kind::normal: {
      std::normal_distribution<double> n(mean, sigma);
      for (int tries = 0; tries < 1000000; ++tries)
        if (const double v = n(g); v >= min && v <= max) return v;
      throw sdk::RuntimeError("a truncated normal distribution kept no draw in 1e6 tries (mean " + std::to_string(mean) +
                              ", sigma " + std::to_string(sigma) + ")");
    }
    case Kind::rayleigh: {
      // Inverse CDF: F(v) = 1 - exp(-v^2 / (2 sigma^2)); 1 - u is in (0, 1], so the log is finite.
      return sigma * std::sqrt(-2.0 * std::log(1.0 - uniform01(g)));
    }
    case Kind::isotropic: return std::asin(std::sqrt(uniform01(g)));  // P(theta' < theta) = sin^2 theta
  }
  return value;
}

double ParameterDistribution::largest() const {
  switch (kind) {
    case Kind::fixed: return value;
    case Kind::uniform: return max;
    case Kind::normal: return max;
    case Kind::rayleigh: return HUGE_VAL;
    case Kind::isotropic: return kPi / 2;
  }
  return HUGE_VAL;
}

std::string ParameterDistribution::describe(const char* unit, double scale) const {
  auto num = [&](double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.4g %s", v / scale, unit);
    return std::string(buf);
  };
  switch (kind) {
    case Kind::fixed: return "fixed " + num(value);
    case Kind::uniform: return "uniform " + num(min) + " to " + num(max);
    case Kind::normal: {
      std::string s = "normal, mean " + num(mean) + ", sigma " + num(sigma);
      if (min > 0 || std::isfinite(max)) s += ", within " + num(min) + " to " + (std::isfinite(max) ? num(max) : "inf");
      return s;
    }
    case Kind::rayleigh: return "rayleigh, mean " + num(mean) + " (sigma " + num(sigma) + ")";
    case Kind::isotropic: return "isotropic (dP = sin 2theta dtheta)";
  }
  return {};
}

double TargetOutcome::standard_error(std::size_t k) const {
  const double p = probability(k);
  return runs ? std::sqrt(p * (1.0 - p) / double(runs)) : 0.0;
}

namespace {

// What one run of one target found.
struct RunTally {
  std::vector<std::int64_t> above;  // per threshold
  std::vector<std::int64_t> regimes;
  double max_ratio = 0.0, min_fraction = 1.0;
  std::int64_t impactors = 0;
};

struct Buffers {
  std::vector<double> u, r, m, v, theta, tm, tr, m_tr, q, q_star;
  std::vector<std::uint8_t> regime;
  explicit Buffers(std::size_t n)
      : u(n), r(n), m(n), v(n), theta(n), tm(n), tr(n), m_tr(n), q(n), q_star(n), regime(n) {}
};

RunTally one_run(const BombardmentScenario& s, const BombardmentComponents& c, std::size_t t, std::int64_t k,
                 std::size_t regime_count, Buffers& b) {
  const BombardmentTarget& target = s.targets[t];
  std::mt19937_64 g = random_stream(s.seed, (std::uint64_t(t) << 32) + std::uint64_t(k));
  RunTally tally;
  tally.above.assign(s.thresholds.size(), 0);
  tally.regimes.assign(regime_count, 0);
  std::int64_t n = 0;
  if (s.poisson) {
    if (target.mean_impactors > 0) n = std::poisson_distribution<std::int64_t>(target.mean_impactors)(g);
  } else {
    n = std::llround(target.mean_impactors);
  }
  tally.impactors = n;
  const double mass_per_cube = 4.0 / 3.0 * kPi * s.impactor_density;
  for (std::int64_t done = 0; done < n;) {
    const std::size_t len = static_cast<std::size_t>(std::min<std::int64_t>(n - done, std::int64_t(kBlock)));
    for (std::size_t i = 0; i < len; ++i) b.u[i] = uniform01(g);
    c.sizes->sample({b.u.data(), len}, {b.r.data(), len});
    for (std::size_t i = 0; i < len; ++i) {
      b.m[i] = mass_per_cube * b.r[i] * b.r[i] * b.r[i];
      b.v[i] = target.speed.draw(g);
      b.theta[i] = s.angle.draw(g);
    }
    std::fill_n(b.tm.begin(), len, target.mass);
    std::fill_n(b.tr.begin(), len, target.radius);
    c.outcome->evaluate(sdk::CollisionBatch{{b.tm.data(), len}, {b.tr.data(), len}, {b.m.data(), len},
                                            {b.r.data(), len}, {b.v.data(), len}, {b.theta.data(), len}},
                        sdk::OutcomeBatch{{b.m_tr.data(), len}, {b.q.data(), len}, {b.q_star.data(), len},
                                          {b.regime.data(), len}});
    for (std::size_t i = 0; i < len; ++i) {
      const double ratio = b.q[i] / b.q_star[i];
      for (std::size_t j = 0; j < s.thresholds.size(); ++j) tally.above[j] += ratio >= s.thresholds[j];
      tally.max_ratio = std::max(tally.max_ratio, ratio);
      tally.min_fraction = std::min(tally.min_fraction, b.m_tr[i] / (target.mass + b.m[i]));
      if (b.regime[i] < regime_count) ++tally.regimes[b.regime[i]];
    }
    done += std::int64_t(len);
  }
  return tally;
}

// The largest count kept in its own histogram bin; larger counts share the last bin.
constexpr std::int64_t kMaxHistogramBin = 10000;

}  // namespace

void check_bombardment_memory(const BombardmentScenario& s, const BombardmentComponents& c) {
  // Every run's tally is kept until the end (the percentiles need each run's largest ratio).
  const std::uint64_t per_run = sizeof(RunTally) + 8 * (s.thresholds.size() + c.outcome->regimes().size()) + 64 + 8;
  char how[200];
  std::snprintf(how, sizeof how, "%zu target(s) x %lld runs x %llu bytes of each run's tally", s.targets.size(),
                static_cast<long long>(s.runs), static_cast<unsigned long long>(per_run));
  const double bytes = double(s.targets.size()) * double(s.runs) * double(per_run);
  check_memory(bytes < 1.8e19 ? static_cast<std::uint64_t>(bytes) : std::uint64_t(1.8e19), "ejecta mc: the Monte Carlo",
               how, "lower bombardment.runs (--runs)");
}

BombardmentResult run_bombardment(const BombardmentScenario& s, const BombardmentComponents& c,
                                  const std::function<void(std::int64_t, std::int64_t)>& progress) {
  const auto start = Clock::now();
  BombardmentResult result;
  result.regimes = c.outcome->regimes();
  const std::size_t regime_count = result.regimes.size();
  const std::size_t targets = s.targets.size();
  const std::int64_t runs = s.runs;
  const std::int64_t tasks = std::int64_t(targets) * runs;
  check_bombardment_memory(s, c);
  std::vector<RunTally> tallies(static_cast<std::size_t>(tasks));
  std::vector<double> target_seconds(targets, 0.0);

  const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();
  result.threads = threads;
  std::atomic<std::int64_t> done{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  std::mutex failure_mutex;
  auto last_report = Clock::now();
#pragma omp parallel num_threads(threads)
  {
    Buffers buffers(kBlock);
    std::vector<double> seconds(targets, 0.0);
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t task = 0; task < tasks; ++task) {
      if (failed.load(std::memory_order_relaxed)) continue;
      const std::size_t t = static_cast<std::size_t>(task / runs);
      const auto t0 = Clock::now();
      try {
        tallies[static_cast<std::size_t>(task)] = one_run(s, c, t, task % runs, regime_count, buffers);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
      }
      seconds[t] += std::chrono::duration<double>(Clock::now() - t0).count();
      const std::int64_t now_done = ++done;
      if (progress && omp_get_thread_num() == 0 &&
          std::chrono::duration<double>(Clock::now() - last_report).count() > 0.5) {
        last_report = Clock::now();
        progress(now_done, tasks);
      }
    }
#pragma omp critical
    for (std::size_t t = 0; t < targets; ++t) target_seconds[t] += seconds[t];
  }
  if (failure) std::rethrow_exception(failure);
  if (progress) progress(tasks, tasks);

  for (std::size_t t = 0; t < targets; ++t) {
    TargetOutcome o;
    o.name = s.targets[t].name;
    o.runs = runs;
    o.mean_impactors = s.targets[t].mean_impactors;
    o.wall_seconds = target_seconds[t] / threads;
    const std::size_t nk = s.thresholds.size();
    o.runs_with_one.assign(nk, 0);
    o.mean_count.assign(nk, 0.0);
    o.histogram.assign(nk, {});
    std::vector<double> max_ratios;
    std::vector<std::int64_t> regimes(regime_count, 0);
    double drawn = 0.0;
    std::int64_t largest_count = 0;
    for (std::int64_t k = 0; k < runs; ++k) {
      const RunTally& r = tallies[static_cast<std::size_t>(std::int64_t(t) * runs + k)];
      for (std::size_t j = 0; j < nk; ++j) {
        o.runs_with_one[j] += r.above[j] > 0;
        o.mean_count[j] += double(r.above[j]);
        largest_count = std::max(largest_count, r.above[j]);
      }
      max_ratios.push_back(r.max_ratio);
      o.max_ratio = std::max(o.max_ratio, r.max_ratio);
      o.min_remnant_fraction = std::min(o.min_remnant_fraction, r.min_fraction);
      for (std::size_t j = 0; j < regime_count; ++j) regimes[j] += r.regimes[j];
      drawn += double(r.impactors);
    }
    const std::int64_t bins = std::min(largest_count, kMaxHistogramBin) + 1;
    o.histogram_overflow = largest_count > kMaxHistogramBin ? kMaxHistogramBin : 0;
    for (std::size_t j = 0; j < nk; ++j) {
      o.mean_count[j] /= double(runs);
      o.histogram[j].assign(static_cast<std::size_t>(bins), 0);
      for (std::int64_t k = 0; k < runs; ++k) {
        const std::int64_t n = tallies[static_cast<std::size_t>(std::int64_t(t) * runs + k)].above[j];
        ++o.histogram[j][static_cast<std::size_t>(std::min(n, bins - 1))];
      }
    }
    std::sort(max_ratios.begin(), max_ratios.end());
    const std::size_t mid = max_ratios.size() / 2;
    o.median_max_ratio = max_ratios.size() % 2 ? max_ratios[mid] : 0.5 * (max_ratios[mid - 1] + max_ratios[mid]);
    o.impactors_drawn = drawn / double(runs);
    result.targets.push_back(std::move(o));
    result.regime_counts.push_back(std::move(regimes));
  }
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace ejecta::core
