#include "time_bins.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"

namespace ejecta::core {

namespace field = sdk::field;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kEnd = std::int64_t{1} << TimeBins::kMaxBin;  // the block's last tick
// Loops over fewer particles than this run on one thread: a sub-step may kick a handful of
// particles, and a fork and join costs more than the loop (libgomp's spinning took 60 % of a
// small impact's time).
constexpr std::size_t kThreaded = 4096;
}  // namespace

void refuse_vote(const std::string& criterion, double dt, const sdk::StepInfo& at) {
  throw sdk::RuntimeError("timestep criterion '" + criterion + "' voted dt = " + sdk::format_number(dt) + " at step " +
                          std::to_string(at.step) + " (t = " + sdk::format_number(at.time) +
                          " s): a step must be positive; the run stops here");
}

void refuse_short_step(double dt, const std::string& by, const sdk::StepInfo& at, double dt_min) {
  throw sdk::RuntimeError("timestep " + sdk::format_number(dt) + " s from '" + by + "' at step " +
                          std::to_string(at.step) + " (t = " + sdk::format_number(at.time) +
                          " s) is below timestep.dt_min_fraction x run.end_time = " + sdk::format_number(dt_min) +
                          " s: the run would not finish; the run stops here");
}

std::vector<EvolvedArray> evolved_arrays(sdk::ParticleStore& store, const sdk::Hydro& hydro) {
  std::vector<EvolvedArray> out;
  for (const auto& e : hydro.evolved_fields()) {
    const sdk::FieldType type = store.spec(e.value).type;
    if (type == sdk::FieldType::integer || store.spec(e.rate).type != type)
      throw sdk::RuntimeError("hydro: evolved field '" + e.value + "' and its rate '" + e.rate +
                              "' must both be real, both vec3 or both symtensor fields");
    for (int c = 0; c < sdk::components(type); ++c)
      out.push_back({store.component(e.value, c).data(), store.component(e.rate, c).data(), e.value});
  }
  return out;
}

TimeBins::TimeBins(Simulation& sim) : sim_(sim) {}

void TimeBins::bind() {
  auto& store = sim_.store();
  n_ = store.size();
  x_ = store.get(field::position);
  v_ = store.get(field::velocity);
  a_ = store.get(field::acceleration);
  drift_extra_ = {};
  evolved_.clear();
  if (sdk::Hydro* hydro = sim_.hydro()) {
    for (const auto& e : evolved_arrays(store, *hydro)) evolved_.push_back({e.value, e.rate, std::vector<double>(n_)});
    if (!hydro->drift_velocity().empty()) drift_extra_ = store.vec3(hydro->drift_velocity());
  }
  for (auto& c : vh_) c.resize(n_);
  dt_.resize(n_);
  bin_.resize(n_);
  wanted_.resize(n_);
  begin_.resize(n_);
  end_.resize(n_);
}

std::string TimeBins::vote(const sdk::StepInfo& now, std::span<const std::uint32_t> active) {
  PhaseTimer timer(sim_.timings(), "timestep");
  if (active.empty()) std::fill(dt_.begin(), dt_.end(), inf);
  else
    for (const std::uint32_t i : active) dt_[i] = inf;
  const sdk::TimestepContext ctx{now, sim_.scene(), sim_.length_scale()};
  auto smallest = [&] {
    double m = inf;
    if (active.empty())
      for (double d : dt_) m = std::min(m, d);
    else
      for (const std::uint32_t i : active) m = std::min(m, dt_[i]);
    return m;
  };
  std::string by;
  double best = inf;
  for (const auto& c : sim_.criteria()) {
    c.criterion->vote_each(sim_.store(), ctx, active, dt_);
    const double m = smallest();
    if (std::isnan(m) || m <= 0.0) refuse_vote(c.name, m, now);
    if (m < best) best = m, by = c.name;
  }
  return by;
}

// Bins are Delta / 2^b, so a particle whose step is just below Delta loses almost half of it;
// the block length is chosen to waste least: among the steps at 17 quantiles of the votes (the
// fastest, ..., the median, ..., the slowest), the one that minimises the rate-evaluations per
// unit time, sum_i 2^b_i / Delta. (One slow particle no longer halves everyone's step.)
double TimeBins::block_length(double longest) const {
  std::vector<double> finite;
  finite.reserve(n_);
  for (double d : dt_)
    if (std::isfinite(d)) finite.push_back(d);
  if (finite.empty()) return inf;
  std::vector<double> candidates;
  for (int q = 0; q <= 16; ++q) {
    auto it = finite.begin() + static_cast<std::ptrdiff_t>((finite.size() - 1) * static_cast<std::size_t>(q) / 16);
    std::nth_element(finite.begin(), it, finite.end());
    candidates.push_back(std::min(*it, longest));
  }
  double best = candidates.back(), best_cost = inf;
  for (const double delta : candidates) {
    if (!(delta > 0)) continue;
    double cost = 0;
#pragma omp parallel for schedule(static) reduction(+ : cost) if (n_ >= kThreaded)
    for (std::size_t i = 0; i < n_; ++i) {
      int e = 0;
      const double m = std::frexp(delta / dt_[i], &e);  // delta / dt = m 2^e, m in [0.5, 1)
      const int b = std::clamp(m > 0.5 ? e : e - 1, 0, kMaxBin);
      cost += std::ldexp(1.0, b);
    }
    cost /= delta;
    if (cost < best_cost) best_cost = cost, best = delta;
  }
  return best;
}

void TimeBins::predict(std::size_t i, std::int64_t T) {
  const double since_mid = (static_cast<double>(T - begin_[i]) - 0.5 * static_cast<double>(end_[i] - begin_[i])) * tick_;
  v_.x[i] = vh_[0][i] + since_mid * a_.x[i];
  v_.y[i] = vh_[1][i] + since_mid * a_.y[i];
  v_.z[i] = vh_[2][i] + since_mid * a_.z[i];
  for (auto& e : evolved_) e.value[i] = e.half[i] + since_mid * e.rate[i];
}

int TimeBins::bin_for(double dt) const {
  int b = 0;
  while (b < kMaxBin && std::ldexp(delta_, -b) > dt) ++b;
  return b;
}

sdk::StepInfo TimeBins::run_block(const sdk::StepInfo& now, const Limits& limits,
                                  const std::function<void(const SubStep&)>& after) {
  bind();
  sdk::Hydro* hydro = sim_.hydro();
  std::string by = vote(now, {});
  double slowest = 0, fastest = inf;
  for (double d : dt_)
    if (std::isfinite(d)) slowest = std::max(slowest, d), fastest = std::min(fastest, d);
  delta_ = slowest > 0 ? block_length(std::min(limits.dt_max, limits.cap - now.time)) : inf;
  std::string block_by = by;
  if (limits.dt_max < delta_) delta_ = limits.dt_max, block_by = "dt_max";
  const double to_cap = limits.cap - now.time;
  const bool capped = to_cap <= delta_;
  if (capped) delta_ = to_cap, block_by = limits.cap_by;
  if (!std::isfinite(delta_))
    throw sdk::RuntimeError("no timestep criterion gave a finite step at step " + std::to_string(now.step) +
                            ": add one under `timestep:` or set timestep.dt_max");
  if (std::min(fastest, delta_) < limits.dt_min && !(capped && fastest >= delta_))
    refuse_short_step(std::min(fastest, delta_), by, now, limits.dt_min);
  if (fastest >= delta_) by = block_by;
  tick_ = std::ldexp(delta_, -kMaxBin);
  const double t_end = capped ? limits.cap : now.time + delta_;
  auto time_at = [&](std::int64_t T) { return T == kEnd ? t_end : now.time + static_cast<double>(T) * tick_; };

  const std::size_t n = n_;
  double* vh[3] = {vh_[0].data(), vh_[1].data(), vh_[2].data()};
  // Opening half kick of `i` for a step of L ticks from its full-step velocity and values.
  auto open = [&](std::size_t i) {
    const double half = 0.5 * static_cast<double>(end_[i] - begin_[i]) * tick_;
    vh[0][i] = v_.x[i] + half * a_.x[i];
    vh[1][i] = v_.y[i] + half * a_.y[i];
    vh[2][i] = v_.z[i] + half * a_.z[i];
    for (auto& e : evolved_) e.half[i] = e.value[i] + half * e.rate[i];
  };
#pragma omp parallel for schedule(static) if (n_ >= kThreaded)
  for (std::size_t i = 0; i < n; ++i) {
    bin_[i] = static_cast<std::int8_t>(bin_for(dt_[i]));
    begin_[i] = 0;
    end_[i] = ticks(bin_[i]);
    open(i);
  }

  std::int64_t T = 0, step = now.step;
  while (true) {
    auto started = std::chrono::steady_clock::now();  // the drift, predictions and kicks: "integrate"
    auto integrated = [&] {
      const auto now_ = std::chrono::steady_clock::now();
      sim_.timings()["integrate"] += std::chrono::duration<double>(now_ - started).count();
      started = now_;
    };
    std::int64_t next = kEnd;
#pragma omp parallel for schedule(static) reduction(min : next) if (n_ >= kThreaded)
    for (std::size_t i = 0; i < n; ++i) next = std::min(next, end_[i]);
    const double ds = static_cast<double>(next - T) * tick_;
    // Drift every particle; predict the velocity and evolved scalars the rates will see.
#pragma omp parallel for schedule(static) if (n_ >= kThreaded)
    for (std::size_t i = 0; i < n; ++i) {
      x_.x[i] += ds * vh[0][i];
      x_.y[i] += ds * vh[1][i];
      x_.z[i] += ds * vh[2][i];
      if (drift_extra_.x) {
        x_.x[i] += ds * drift_extra_.x[i];
        x_.y[i] += ds * drift_extra_.y[i];
        x_.z[i] += ds * drift_extra_.z[i];
      }
      predict(i, next);
    }
    const sdk::Domain& domain = sim_.scene().domain;
    if (domain.any_periodic()) {
#pragma omp parallel for schedule(static) if (n_ >= kThreaded)
      for (std::size_t i = 0; i < n; ++i) {
        x_.x[i] = domain.wrap(x_.x[i], 0);
        x_.y[i] = domain.wrap(x_.y[i], 1);
        x_.z[i] = domain.wrap(x_.z[i], 2);
      }
    }
    if (hydro) hydro->constrain(sim_.store());
    active_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (end_[i] == next) active_.push_back(static_cast<std::uint32_t>(i));
    const bool all = active_.size() == n;
    sdk::StepInfo at{step + 1, time_at(next), ds, {}};
    if (!all) at.active = active_;
    integrated();
    sim_.compute_rates(at);
    started = std::chrono::steady_clock::now();
    // Closing half kick of the active particles with their new rates.
    const double keep_rate = limits.damping_time > 0 ? 1.0 / limits.damping_time : 0.0;
#pragma omp parallel for schedule(static) if (active_.size() >= kThreaded)
    for (std::size_t k = 0; k < active_.size(); ++k) {
      const std::size_t i = active_[k];
      const double L = static_cast<double>(end_[i] - begin_[i]) * tick_, half = 0.5 * L;
      v_.x[i] = vh[0][i] + half * a_.x[i];
      v_.y[i] = vh[1][i] + half * a_.y[i];
      v_.z[i] = vh[2][i] + half * a_.z[i];
      for (auto& e : evolved_) e.value[i] = e.half[i] + half * e.rate[i];
      if (keep_rate > 0) {
        const double keep = std::exp(-L * keep_rate);
        v_.x[i] *= keep, v_.y[i] *= keep, v_.z[i] *= keep;
      }
    }
    if (hydro) hydro->constrain(sim_.store());
    integrated();
    T = next;
    step = at.step;
    SubStep sub{at, by, static_cast<std::int64_t>(active_.size()), 0, 0, T == kEnd};
    sub.step.active = {};
    auto report = [&] {  // with the bins in use now
      sub.bin_min = *std::min_element(bin_.begin(), bin_.end());
      sub.bin_max = *std::max_element(bin_.begin(), bin_.end());
      after(sub);
    };
    if (T == kEnd) {  // synchronised: every particle has just been kicked
      report();
      return sub.step;
    }
    // New steps for the active particles: a longer one only where the timeline is aligned to it.
    by = vote(at, active_);
    double shortest = inf;
    for (const std::uint32_t i : active_) shortest = std::min(shortest, dt_[i]);
    if (shortest < limits.dt_min) refuse_short_step(shortest, by, at, limits.dt_min);
    for (const std::uint32_t i : active_) {
      int b = bin_for(dt_[i]);
      while (T % ticks(b) != 0) ++b;
      bin_[i] = static_cast<std::int8_t>(b);
    }
    limit(T, limits.bin_limit);
    started = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static) if (active_.size() >= kThreaded)
    for (std::size_t k = 0; k < active_.size(); ++k) {
      const std::size_t i = active_[k];
      begin_[i] = T;
      end_[i] = T + ticks(bin_[i]);
      open(i);
    }
    integrated();
    report();
  }
}

void TimeBins::limit(std::int64_t T, int gap) {
  PhaseTimer timer(sim_.timings(), "timestep");
  sdk::Hydro* hydro = sim_.hydro();
  const sdk::NeighbourList* list = hydro ? hydro->neighbours() : nullptr;
  if (!list || list->size() != active_.size()) return;
  // A particle choosing a step: no more than `gap` bins below any neighbour's (active
  // neighbours count with the bins they have just chosen).
  const std::size_t na = active_.size();
#pragma omp parallel for schedule(static) if (active_.size() >= kThreaded)
  for (std::size_t k = 0; k < na; ++k) {
    const std::uint32_t i = active_[k];
    int b = bin_[i];
    for (std::int64_t s = list->offset[k]; s < list->offset[k + 1]; ++s) b = std::max(b, bin_[list->index[s]] - gap);
    wanted_[i] = static_cast<std::int8_t>(b);  // a higher bin stays aligned: T is on every finer grid
  }
  for (const std::uint32_t i : active_) bin_[i] = wanted_[i];
  // Inactive neighbours of a particle with a much shorter step wake up: serial, in row order.
  for (std::size_t k = 0; k < na; ++k) {
    const int need = bin_[active_[k]] - gap;
    for (std::int64_t s = list->offset[k]; s < list->offset[k + 1]; ++s) {
      const std::uint32_t j = list->index[s];
      if (end_[j] <= T || bin_[j] >= need) continue;  // active now, or close enough
      // End j's step at the next tick of bin `need`: its half kick and drift so far are
      // corrected to the shorter step (positions drifted with the old half-step velocity).
      const std::int64_t L = ticks(need), new_end = (T / L + 1) * L;
      const double change = 0.5 * static_cast<double>(new_end - end_[j]) * tick_;  // <= 0
      const double since = static_cast<double>(T - begin_[j]) * tick_;
      const double dv[3] = {change * a_.x[j], change * a_.y[j], change * a_.z[j]};
      for (int c = 0; c < 3; ++c) vh_[c][j] += dv[c];
      x_.x[j] += since * dv[0];
      x_.y[j] += since * dv[1];
      x_.z[j] += since * dv[2];
      for (auto& e : evolved_) e.half[j] += change * e.rate[j];
      end_[j] = new_end;
      bin_[j] = static_cast<std::int8_t>(need);
      predict(j, T);  // the velocity and values the next rates see, along the shorter step
    }
  }
}

}  // namespace ejecta::core
