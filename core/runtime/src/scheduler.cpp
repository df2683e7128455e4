#include "ejecta/core/scheduler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ejecta/core/io/checkpoint.hpp"
#include "ejecta/core/io/snapshot.hpp"
#include "ejecta/core/interrupt.hpp"
#include "ejecta/core/settling.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/log.hpp"
#include "time_bins.hpp"

namespace ejecta::core {

namespace field = sdk::field;
namespace fs = std::filesystem;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

Scheduler::~Scheduler() = default;

Scheduler::Scheduler(Simulation& sim) : sim_(sim) {
  const Scenario& s = sim_.scenario();
  end_time_ = s.run.real("end_time");
  max_steps_ = s.run.integer("max_steps");
  checkpoint_every_ = s.run.integer("checkpoint_every");
  snapshot_every_ = s.output.has("snapshot_every") ? s.output.real("snapshot_every") : 0.0;
  dt_max_ = s.timestep.has("dt_max") ? s.timestep.real("dt_max") : inf;
  dt_min_ = s.timestep.real("dt_min_fraction") * end_time_;
  bin_limit_ = static_cast<int>(s.timestep.integer("bin_limit"));
  individual_ = s.run.string("timesteps") == "individual";
  if (individual_) {
    // Every rate-producing component must be able to compute for a subset of the particles.
    auto refuse = [&](const std::string& what) {
      throw sdk::InputError("run.timesteps: individual: " + what +
                            " computes rates for every particle at once, not for the active ones of a time "
                            "bin; use run.timesteps: global with it");
    };
    if (sim_.gravity() && !sim_.gravity()->computes_subsets()) refuse("gravity." + s.gravity->name);
    if (sim_.hydro() && !sim_.hydro()->computes_subsets()) refuse("hydro." + s.hydro->name);
    bins_ = std::make_unique<TimeBins>(sim_);
  }
  analysis_ticks_.assign(sim_.analyses().size(), 1);
  steady_history_.assign(sim_.analyses().size(), {});
  last_run_step_.assign(sim_.analyses().size(), -1);
}

Scheduler::Vote Scheduler::choose_dt(const sdk::StepInfo& now) const {
  Vote best{dt_max_, "dt_max"};
  sdk::TimestepContext ctx{now, sim_.scene(), sim_.length_scale()};
  for (const auto& c : sim_.criteria()) {
    const double dt = c.criterion->vote(sim_.store(), ctx);
    if (std::isnan(dt) || dt <= 0.0) refuse_vote(c.name, dt, now);
    if (dt < best.dt) best = {dt, c.name};
  }
  // Land exactly on the next output time and on end_time.
  const double remaining = end_time_ - now.time;
  if (remaining <= best.dt) best = {remaining, "end_time"};
  if (snapshot_every_ > 0) {
    const double to_snap = static_cast<double>(snapshot_tick_) * snapshot_every_ - now.time;
    if (to_snap > 0 && to_snap < best.dt) best = {to_snap, "output"};
  }
  if (!std::isfinite(best.dt))
    throw sdk::RuntimeError("no timestep criterion gave a finite step at step " + std::to_string(now.step) +
                            ": add one under `timestep:` or set timestep.dt_max");
  // Clipping to an output time may leave a sliver; anything else this small is a failure.
  if (best.dt < dt_min_ && best.by != "output" && best.by != "end_time") refuse_short_step(best.dt, best.by, now, dt_min_);
  return best;
}

double Scheduler::own_step_updates(const sdk::StepInfo& now, double dt) {
  const std::size_t n = sim_.store().size();
  own_dt_.assign(n, dt_max_);
  const sdk::TimestepContext ctx{now, sim_.scene(), sim_.length_scale()};
  for (const auto& c : sim_.criteria()) c.criterion->vote_each(sim_.store(), ctx, {}, own_dt_);
  double sum = 0;  // serial: the same figure for any thread count
  for (const double own : own_dt_) sum += dt / own;
  return sum;
}

void Scheduler::bind_guard() {
  auto& store = sim_.store();
  GuardFields g;
  g.n = store.size();
  g.id = store.get(field::id).data();
  g.mass = store.get(field::mass).data();
  int k = 0;
  for (const sdk::Field<sdk::Vec3>* vec : {&field::position, &field::velocity, &field::acceleration}) {
    const auto f = store.get(*vec);
    g.vec[k++] = f.x, g.vec[k++] = f.y, g.vec[k++] = f.z;
  }
  if (sdk::Hydro* hydro = sim_.hydro()) {
    // Where a hydro solver runs, density (evolved or summed) and smoothing length are its state
    // and must stay positive; the SPH floors (rho_min = m / h_max^3, h <= h_max) keep them so,
    // so a zero or negative value means something upstream broke.
    if (store.has(field::density)) g.density = store.get(field::density).data();
    if (store.has(field::smoothing_length)) g.smoothing_length = store.get(field::smoothing_length).data();
    for (const auto& e : evolved_arrays(store, *hydro))
      if (e.name != field::density.name || !g.density) {
        g.evolved.push_back(e.value);
        g.evolved_names.push_back(e.name);
      }
  }
  guard_ = std::move(g);
}

void Scheduler::check_state(const sdk::StepInfo& now) const {
  PhaseTimer timer(sim_.timings(), "guard");
  const GuardFields& g = guard_;
  const std::size_t n = g.n;
  const double *x = g.vec[0], *y = g.vec[1], *z = g.vec[2], *vx = g.vec[3], *vy = g.vec[4], *vz = g.vec[5],
               *ax = g.vec[6], *ay = g.vec[7], *az = g.vec[8], *m = g.mass;
  // Density and smoothing length must be > 0 (a hydro with only one of the two: it is tested
  // twice). Without hydro the positivity tests fall on the mass with a floor of -inf, so they
  // add nothing to m >= 0. The first evolved scalar (u) joins the same pass.
  const double* rho = g.density ? g.density : g.smoothing_length;
  const double* h = g.smoothing_length ? g.smoothing_length : g.density;
  const double positive_floor = rho ? 0.0 : -inf;
  if (!rho) rho = h = m;
  const double* u = g.evolved.empty() ? m : g.evolved.front();
  // 0 * v is 0 for every finite v and NaN for an infinite or NaN one, so one sum per particle
  // tests every field for finiteness without a branch (a sum of the values themselves could
  // overflow); NaN fails every comparison, so `f == 0` and `v > 0` are false for it. The count is
  // a double because the loop then vectorises at the baseline x86-64 level (SSE2 has no 64-bit
  // integer compare). One pass over the arrays; threads only for large scenes, where the pass
  // costs more than a fork and join.
  double bad = 0;
#pragma omp parallel for schedule(static) reduction(+ : bad) if (n >= 16384)
  for (std::size_t i = 0; i < n; ++i) {
    const double f = 0.0 * x[i] + 0.0 * y[i] + 0.0 * z[i] + 0.0 * vx[i] + 0.0 * vy[i] + 0.0 * vz[i] + 0.0 * ax[i] +
                     0.0 * ay[i] + 0.0 * az[i] + 0.0 * m[i] + 0.0 * rho[i] + 0.0 * h[i] + 0.0 * u[i];
    bad += ((f == 0.0) & (m[i] >= 0.0) & (rho[i] > positive_floor) & (h[i] > positive_floor)) ? 0.0 : 1.0;
  }
  for (std::size_t k = 1; k < g.evolved.size(); ++k) {  // a hydro with more evolved scalars
    const double* e = g.evolved[k];
#pragma omp parallel for schedule(static) reduction(+ : bad) if (n >= 16384)
    for (std::size_t i = 0; i < n; ++i) bad += 0.0 * e[i] == 0.0 ? 0.0 : 1.0;
  }
  if (bad > 0) report_bad_state(now);
}

void Scheduler::report_bad_state(const sdk::StepInfo& now) const {
  // Off the hot path: find the first bad particle and name its first bad field, in the order
  // mass, position, velocity, acceleration, density, evolved scalars, smoothing length (a bad
  // mass or density makes the smoothing length bad too, so the cause comes first).
  const GuardFields& g = guard_;
  const auto& store = sim_.store();
  auto finite = [](double v) { return std::isfinite(v); };
  for (std::size_t i = 0; i < g.n; ++i) {
    std::string name, kind, value, rule;
    auto scalar = [&](const std::string& field_name, double v, bool ok, const char* must) {
      if (!name.empty() || (ok && finite(v))) return;
      name = field_name;
      kind = finite(v) ? "non-physical" : "non-finite";
      value = sdk::format_number(v) + " " + store.spec(field_name).dimension.si_unit();
      if (finite(v)) rule = must;
    };
    scalar(field::mass.name, g.mass[i], g.mass[i] >= 0.0, " (a mass must be >= 0)");
    for (int k = 0; k < 3 && name.empty(); ++k) {
      const double a = g.vec[3 * k][i], b = g.vec[3 * k + 1][i], c = g.vec[3 * k + 2][i];
      if (finite(a) && finite(b) && finite(c)) continue;
      name = k == 0 ? field::position.name : k == 1 ? field::velocity.name : field::acceleration.name;
      kind = "non-finite";
      value = "(" + sdk::format_number(a) + ", " + sdk::format_number(b) + ", " + sdk::format_number(c) + ") " +
              store.spec(name).dimension.si_unit();
    }
    if (g.density) scalar(field::density.name, g.density[i], g.density[i] > 0.0, " (a density must be > 0)");
    for (std::size_t e = 0; e < g.evolved.size(); ++e) scalar(g.evolved_names[e], g.evolved[e][i], true, "");
    if (g.smoothing_length)
      scalar(field::smoothing_length.name, g.smoothing_length[i], g.smoothing_length[i] > 0.0,
             " (a smoothing length must be > 0)");
    if (name.empty()) continue;
    std::ostringstream msg;
    msg << kind << " " << name << " of particle " << g.id[i] << " (index " << i << ") at step " << now.step
        << ", t = " << sdk::format_number(now.time) << " s: " << value << rule << "; the run stops here; ";
    if (snapshot_index_ == 0) {
      msg << "no snapshot was written before it";
    } else {
      msg << "the last good snapshot, " << io::snapshot_file_name(snapshot_index_ - 1) << " (step "
          << last_snapshot_step_;
      if (last_snapshot_time_ >= 0) msg << ", t = " << sdk::format_number(last_snapshot_time_) << " s";
      msg << "), is kept";
    }
    throw sdk::RuntimeError(msg.str());
  }
  throw sdk::RuntimeError("the state check failed at step " + std::to_string(now.step) +
                          " but no bad value was found again (a race on the particle arrays?)");
}

io::CheckpointState Scheduler::state(const sdk::StepInfo& now) const {
  io::CheckpointState st;
  st.step = now.step;
  st.time = now.time;
  st.reals["last_dt"] = now.dt;
  st.integers["snapshot_index"] = snapshot_index_;
  st.integers["snapshot_tick"] = snapshot_tick_;
  st.integers["last_snapshot_step"] = last_snapshot_step_;
  st.integers["index.resort_pending"] = sim_.resort_pending() ? 1 : 0;
  st.reals["last_snapshot_time"] = last_snapshot_time_;
  for (std::size_t a = 0; a < analysis_ticks_.size(); ++a) {
    const std::string key = std::to_string(a);
    st.integers["analysis_tick." + key] = analysis_ticks_[a];
    for (const auto& [k, v] : sim_.analyses()[a].pass->save()) st.reals["analysis_state." + key + "." + k] = v;
    std::ostringstream h;
    h.precision(17);
    for (const auto& [t, v] : steady_history_[a]) h << t << ' ' << v << '\n';
    if (!steady_history_[a].empty()) st.texts["analysis_steady." + key] = h.str();
  }
  st.texts["resolved_yaml"] = sim_.scenario().resolved_yaml;
  const sdk::SceneInfo& scene = sim_.scene();
  st.reals["scene.spacing"] = scene.spacing;
  st.reals["scene.total_mass"] = scene.total_mass;
  st.reals["scene.mean_density"] = scene.mean_density;
  st.reals["scene.radius"] = scene.radius;
  st.reals["scene.target_mass"] = scene.target_mass;
  st.integers["scene.target_body"] = scene.target_body;
  return st;
}

void Scheduler::write_snapshot(const sdk::StepInfo& now) {
  if (last_snapshot_step_ == now.step) return;
  PhaseTimer timer(sim_.timings(), "io");
  sim_.bus().publish(SnapshotDue{sim_, now, snapshot_index_});
  ++snapshot_index_;
  last_snapshot_step_ = now.step;
  last_snapshot_time_ = now.time;
}

void Scheduler::write_checkpoint(const sdk::StepInfo& now) {
  PhaseTimer timer(sim_.timings(), "io");
  io::CheckpointState st = state(now);
  sim_.bus().publish(CheckpointDue{sim_, now, st});
}

std::string Scheduler::run_analyses(const sdk::StepInfo& now, bool at_start, bool at_end, bool cadence,
                                    std::int64_t previous_step) {
  auto& passes = sim_.analyses();
  std::string stop;
  // The one index at the current positions, refitted once for every pass due now (and only
  // when one is).
  bool have_index = false;
  const sdk::Octree* index = nullptr;
  for (std::size_t a = 0; a < passes.size(); ++a) {
    const AnalysisSpec& spec = passes[a].spec;
    bool due = (at_start && (spec.at == "start" || spec.at == "both")) ||
               (at_end && (spec.at == "end" || spec.at == "both"));
    if (cadence) {
      // every_steps: due when a multiple of it was reached since the last call (every step
      // with global steps; individual steps call at block ends only).
      if (spec.every_steps > 0 && now.step / spec.every_steps > previous_step / spec.every_steps) due = true;
      if (spec.every_time > 0 && now.time >= static_cast<double>(analysis_ticks_[a]) * spec.every_time) {
        due = true;
        while (static_cast<double>(analysis_ticks_[a]) * spec.every_time <= now.time) ++analysis_ticks_[a];
      }
    }
    if (!due || last_run_step_[a] == now.step) continue;  // once per state: `both` and a cadence may coincide
    last_run_step_[a] = now.step;
    if (!have_index) index = sim_.index_now(), have_index = true;
    sdk::AnalysisResult result;
    {
      PhaseTimer timer(sim_.timings(), "analysis");
      sdk::AnalysisContext context{now, sim_.scene()};
      context.step.tree = index;  // the passes search the one index too
      result = passes[a].pass->analyse(sim_.store(), context);
    }
    for (const auto& w : result.warnings) sdk::log::warn("analysis." + spec.pass.name + ": " + w);
    if (!spec.stop_when_steady.empty() && cadence) {
      const auto it = std::find_if(result.values.begin(), result.values.end(),
                                   [&](const sdk::AnalysisValue& v) { return v.name == spec.stop_when_steady; });
      if (it == result.values.end())
        throw sdk::RuntimeError("analysis." + spec.pass.name + ".stop_when_steady: the pass gave no value '" +
                                spec.stop_when_steady + "' at step " + std::to_string(now.step));
      auto& h = steady_history_[a];
      h.emplace_back(now.time, it->value);
      // The latest record at least steady_over old: the window starts there.
      const double since = now.time - spec.steady_over;
      std::size_t start = h.size();
      for (std::size_t k = h.size(); k-- > 0;)
        if (h[k].first <= since) { start = k; break; }
      if (start < h.size()) {
        h.erase(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(start));
        double change = 0;
        for (const auto& [t, v] : h) change = std::max(change, std::abs(v - it->value));
        if (change < spec.steady_tolerance && stop.empty())
          stop = "steady: " + spec.pass.name + "." + spec.stop_when_steady + " = " + sdk::format_number(it->value) +
                 " changed by " + sdk::format_number(change) + " < " + sdk::format_number(spec.steady_tolerance) +
                 " over the last " + sdk::format_number(now.time - h.front().first) + " s";
      }
    }
    sim_.bus().publish(AnalysisDone{sim_, spec.pass.name, now, std::move(result)});
  }
  return stop;
}

RunResult Scheduler::run(const std::optional<fs::path>& restart) {
  sdk::StepInfo now;
  try {
    return run_steps(restart, now);
  } catch (const RunInterrupted& e) {
    try {
      sim_.bus().publish(RunEnded{sim_, now, e.what(), false, true});
    } catch (...) {
    }
    throw;
  } catch (const sdk::RuntimeError& e) {
    // The sinks hear how the run ended before the error goes on up: diagnostics.csv is flushed
    // with every good step, the manifest says "failed" and why, the progress line ends. The
    // snapshots on disk are those written before the failing step, each checked by the guard.
    try {
      sim_.bus().publish(RunEnded{sim_, now, e.what(), false});
    } catch (...) {  // a sink that cannot write now must not hide the error itself
    }
    throw;
  }
}

RunResult Scheduler::run_steps(const std::optional<fs::path>& restart, sdk::StepInfo& now) {
  auto& store = sim_.store();
  if (restart) {
    io::CheckpointState st;
    {
      PhaseTimer timer(sim_.timings(), "io");
      st = io::read_checkpoint(*restart, store);
    }
    now = {st.step, st.time, st.reals.count("last_dt") ? st.reals.at("last_dt") : 0.0, {}};
    snapshot_index_ = st.integers.at("snapshot_index");
    snapshot_tick_ = st.integers.at("snapshot_tick");
    last_snapshot_step_ = st.integers.at("last_snapshot_step");
    if (auto it = st.integers.find("index.resort_pending"); it != st.integers.end()) sim_.set_resort_pending(it->second != 0);
    if (auto it = st.reals.find("last_snapshot_time"); it != st.reals.end()) last_snapshot_time_ = it->second;
    for (std::size_t a = 0; a < analysis_ticks_.size(); ++a) {
      const std::string key = std::to_string(a);
      if (auto it = st.integers.find("analysis_tick." + key); it != st.integers.end()) analysis_ticks_[a] = it->second;
      const std::string prefix = "analysis_state." + key + ".";
      sdk::AnalysisState saved;
      for (auto it = st.reals.lower_bound(prefix); it != st.reals.end() && it->first.starts_with(prefix); ++it)
        saved[it->first.substr(prefix.size())] = it->second;
      sim_.analyses()[a].pass->restore(saved);
      if (auto it = st.texts.find("analysis_steady." + key); it != st.texts.end()) {
        std::istringstream h(it->second);
        for (double t, v; h >> t >> v;) steady_history_[a].emplace_back(t, v);
      }
    }
    sdk::SceneInfo scene = sim_.scene();
    auto real = [&](const char* key, double fallback) {
      auto it = st.reals.find(key);
      return it == st.reals.end() ? fallback : it->second;
    };
    scene.spacing = real("scene.spacing", scene.spacing);
    scene.total_mass = real("scene.total_mass", scene.total_mass);
    scene.mean_density = real("scene.mean_density", scene.mean_density);
    scene.radius = real("scene.radius", scene.radius);
    scene.target_mass = real("scene.target_mass", scene.target_mass);
    if (auto it = st.integers.find("scene.target_body"); it != st.integers.end())
      scene.target_body = static_cast<int>(it->second);
    sim_.restore_scene(scene);  // end_time stays the scenario's: a continuation may extend it
    sim_.setup_components();
    bind_guard();
    // The checkpoint holds the accelerations of its step: nothing is recomputed, so the
    // continued run is bit for bit the run that was not interrupted.
    sim_.bus().publish(Restored{sim_, st});
    check_state(now);  // a checkpoint is written after the guard; this catches a damaged one
    sim_.bus().publish(RunStarted{sim_, true});
    sdk::log::info("restarted from " + restart->string() + " at step " + std::to_string(now.step) +
                   ", t = " + sdk::format_number(now.time) + " s");
  } else {
    // The settling runs first (settling.hpp): each body that asks, alone in a run of its own.
    std::vector<SettledBody> settled(sim_.scenario().bodies.size());
    for (std::size_t b = 0; b < settled.size(); ++b)
      if (sim_.scenario().bodies[b].relax > 0) {
        PhaseTimer timer(sim_.timings(), "relaxation");
        settled[b] = settle_body(sim_, b, context_);
      }
    sim_.build_initial_conditions(std::move(settled));
    sim_.setup_components();
    bind_guard();
    sim_.compute_rates(now);
    check_state(now);  // before the first snapshot: a bad initial state writes none
    sim_.bus().publish(RunStarted{sim_, false});
    const Totals t0 = sim_.totals();
    sim_.bus().publish(StepEnded{sim_, now, "", t0, 0.0});
    sdk::AnalysisContext context{now, sim_.scene()};
    context.step.tree = sim_.index_now();
    for (auto& pass : sim_.analyses()) pass.pass->begin(store, context);
    run_analyses(now, true, false, false);
    write_snapshot(now);
  }

  const auto wall0 = std::chrono::steady_clock::now();
  std::string reason;
  auto x = store.get(field::position);
  auto v = store.get(field::velocity);
  auto a = store.get(field::acceleration);
  const std::size_t n = store.size();
  // Scalars the hydro evolves (u; rho with the continuity equation), kicked and predicted with
  // the velocities: `half` holds each at the half step between the two kicks.
  struct Evolved {
    double* value;
    const double* rate;
    std::vector<double> half;
  };
  std::vector<Evolved> evolved;
  std::vector<double> v_half_store(sim_.hydro() ? 3 * n : 0);
  const sdk::Vec3Span v_half{v_half_store.data(), v_half_store.data() + (v_half_store.empty() ? 0 : n),
                             v_half_store.data() + (v_half_store.empty() ? 0 : 2 * n), n};
  sdk::Hydro* hydro = sim_.hydro();
  if (hydro)
    for (const auto& e : evolved_arrays(store, *hydro)) evolved.push_back({e.value, e.rate, std::vector<double>(n)});
  const sdk::Domain domain = sim_.scene().domain;
  // XSPH: positions drift with v + dv, dv from the hydro solver.
  sdk::Vec3Span drift_extra;
  if (hydro && !hydro->drift_velocity().empty()) drift_extra = store.vec3(hydro->drift_velocity());
  // The reason the loop will stop after the current state, "" while it goes on.
  auto finished = [&]() -> std::string {
    if (now.time >= end_time_) return "end_time";
    if (now.step >= max_steps_) return "max_steps";
    return {};
  };
  bool ended = false;  // the end-of-run passes have run
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  while (true) {
    if (reason.empty()) reason = finished();
    if (!reason.empty()) break;
    const std::int64_t previous_step = now.step;
    // A step or block boundary: nothing holds per-particle state by store index, so the store
    // may be re-sorted into Morton order here (Simulation::resort_if_decayed).
    if (sim_.resort_if_decayed()) sdk::log::debug("step " + std::to_string(now.step) + ": store re-sorted into Morton order");
    if (individual_) {
      // One block of individual steps (time_bins.hpp), ending at the next output time or
      // end_time at the latest; the guard and the diagnostics see every sub-step.
      TimeBins::Limits limits;
      limits.dt_max = dt_max_;
      limits.dt_min = dt_min_;
      limits.cap = end_time_, limits.cap_by = "end_time";
      if (snapshot_every_ > 0) {
        const double next_snapshot = static_cast<double>(snapshot_tick_) * snapshot_every_;
        if (next_snapshot > now.time && next_snapshot < limits.cap) limits.cap = next_snapshot, limits.cap_by = "output";
      }
      limits.damping_time = damping_time_;
      limits.bin_limit = bin_limit_;
      now = bins_->run_block(now, limits, [&](const SubStep& sub) {
        check_state(sub.step);
        const Totals totals = sim_.totals();
        sim_.bus().publish(StepEnded{sim_, sub.step, sub.limited_by, totals, wall(), sub.active, sub.bin_min, sub.bin_max});
      });
    } else {
      Vote vote;
      double own_updates = 0;
      {
        PhaseTimer timer(sim_.timings(), "timestep");
        vote = choose_dt(now);
        own_updates = own_step_updates(now, vote.dt);
      }
      const double dt = vote.dt, half = 0.5 * dt;
      {
        PhaseTimer timer(sim_.timings(), "integrate");
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {  // kick, then drift
          v.x[i] += half * a.x[i];
          v.y[i] += half * a.y[i];
          v.z[i] += half * a.z[i];
          x.x[i] += dt * v.x[i];
          x.y[i] += dt * v.y[i];
          x.z[i] += dt * v.z[i];
        }
        if (drift_extra.x) {
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) {
            x.x[i] += dt * drift_extra.x[i];
            x.y[i] += dt * drift_extra.y[i];
            x.z[i] += dt * drift_extra.z[i];
          }
        }
        if (domain.any_periodic()) {
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) {
            x.x[i] = domain.wrap(x.x[i], 0);
            x.y[i] = domain.wrap(x.y[i], 1);
            x.z[i] = domain.wrap(x.z[i], 2);
          }
        }
        for (auto& e : evolved) {
          double* f = e.value;
          const double* r = e.rate;
          double* h = e.half.data();
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) {  // half kick, then the value predicted to t + dt
            h[i] = f[i] + half * r[i];
            f[i] = h[i] + half * r[i];
          }
        }
        if (hydro) {
          // Rates that depend on velocity (viscosity, du/dt, drho/dt) see v predicted to t + dt,
          // not the half-step value (Springel 2005, Gadget-2, section 4): energy exchange between
          // kinetic and internal energy is then time-centred. The closing kick starts again from
          // the half-step velocity kept here.
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) {
            v_half.x[i] = v.x[i], v_half.y[i] = v.y[i], v_half.z[i] = v.z[i];
            v.x[i] += half * a.x[i];
            v.y[i] += half * a.y[i];
            v.z[i] += half * a.z[i];
          }
          hydro->constrain(store);
        }
      }
      const double t_new = vote.by == "end_time" ? end_time_
                           : vote.by == "output" ? static_cast<double>(snapshot_tick_) * snapshot_every_
                                                 : now.time + dt;
      sdk::StepInfo next{now.step + 1, t_new, dt, {}};
      sim_.compute_rates(next);
      {
        PhaseTimer timer(sim_.timings(), "integrate");
        if (hydro) {
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) {  // closing kick from the half-step velocity
            v.x[i] = v_half.x[i] + half * a.x[i];
            v.y[i] = v_half.y[i] + half * a.y[i];
            v.z[i] = v_half.z[i] + half * a.z[i];
          }
        } else {
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) {  // closing kick
            v.x[i] += half * a.x[i];
            v.y[i] += half * a.y[i];
            v.z[i] += half * a.z[i];
          }
        }
        for (auto& e : evolved) {
          double* f = e.value;
          const double* r = e.rate;
          const double* h = e.half.data();
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) f[i] = h[i] + half * r[i];
        }
        if (damping_time_ > 0) {
          const double keep = std::exp(-dt / damping_time_);
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) {
            v.x[i] *= keep;
            v.y[i] *= keep;
            v.z[i] *= keep;
          }
        }
        if (hydro) hydro->constrain(store);
      }
      now = next;
      check_state(now);  // before the step's diagnostics, analyses, snapshot and checkpoint
      const Totals totals = sim_.totals();
      sim_.bus().publish(StepEnded{sim_, now, vote.by, totals, wall(), static_cast<std::int64_t>(n), 0, 0, own_updates});
    }
    // Passes due at the end run before the last snapshot is written, so it carries their
    // fields (the bound flag); a pass's steady value may end the run here.
    reason = finished();
    const std::string steady = run_analyses(now, false, !reason.empty(), true, previous_step);
    if (reason.empty() && !steady.empty()) {
      reason = steady;
      run_analyses(now, false, true, false);  // the end-of-run passes, on the state that stopped it
    }
    if (!reason.empty()) ended = true;
    if (snapshot_every_ > 0 && now.time >= static_cast<double>(snapshot_tick_) * snapshot_every_) {
      while (static_cast<double>(snapshot_tick_) * snapshot_every_ <= now.time) ++snapshot_tick_;
      write_snapshot(now);
    }
    // Due when a multiple of checkpoint_every was reached (individual steps: at the block's end).
    bool checkpointed = false;
    if (checkpoint_every_ > 0 && now.step / checkpoint_every_ > previous_step / checkpoint_every_) {
      write_checkpoint(now);
      checkpointed = true;
    }
    // A stop signal (interrupt.hpp): end here, at a step (block) boundary, with a checkpoint to
    // continue from. A run that has just reached its end finishes instead.
    if (const int sig = stop_signal(); sig != 0 && reason.empty()) {
      if (!checkpointed && damping_time_ == 0) write_checkpoint(now);  // a settling run is not continued
      reason = "interrupted by " + signal_name(sig);
      sim_.bus().publish(RunEnded{sim_, now, reason, false, true});
      return {now, reason, sig};
    }
  }
  if (!ended) run_analyses(now, false, true, false);  // a continued run that had nothing left to do
  write_snapshot(now);
  sim_.bus().publish(RunEnded{sim_, now, reason, true});
  return {now, reason};
}

}  // namespace ejecta::core
