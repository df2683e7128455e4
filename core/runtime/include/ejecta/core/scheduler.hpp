#pragma once
// The time loop: kick-drift-kick leapfrog; the step is the smallest vote of the active timestep
// criteria (the winner is logged), clipped to land exactly on output times and end_time;
// analysis passes on their cadence (those due at the end run before the last snapshot, so it
// carries their fields); snapshots and checkpoints; stop at end_time, max_steps, or when a
// pass's stop_when_steady value has settled. After the initial conditions and after every step,
// a guard checks the state (check_state) and stops the run, naming the particle, field, step,
// time, value and the last good snapshot, on a non-finite or non-physical value.
// With run.timesteps: individual each step above is a block of time-bin sub-steps instead
// (TimeBins, core/runtime/src/time_bins.hpp); the guard and the diagnostics see every sub-step,
// the passes, snapshots and checkpoints the block ends.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ejecta/core/io/run_context.hpp"
#include "ejecta/core/simulation.hpp"

namespace ejecta::core {

class TimeBins;

struct RunResult {
  sdk::StepInfo last;
  std::string reason;  // "end_time", "max_steps", "steady: <pass>.<value> ..." or "interrupted by SIGTERM"
  int signal = 0;      // the signal that interrupted the run (interrupt.hpp), or 0
};

class Scheduler {
 public:
  explicit Scheduler(Simulation& sim);
  ~Scheduler();
  // Runs from the initial conditions, or from `restart` (a checkpoint) when given. A failure
  // (sdk::RuntimeError: the guard, a criterion, a component) is published as RunEnded with
  // ok = false, so that the sinks flush and the manifest says why, and then rethrown.
  RunResult run(const std::optional<std::filesystem::path>& restart = std::nullopt);
  // Velocity damping dv/dt = -v / tau, applied after each closing kick as v *= exp(-dt/tau):
  // the settling runs of bodies.NAME.relax. 0 (the default): none.
  void set_damping(double tau) { damping_time_ = tau; }
  // How the settling runs (bodies.NAME.relax) write their output (progress lines, manifest).
  void set_run_context(const io::RunContext& context) { context_ = context; }

 private:
  struct Vote {
    double dt;
    std::string by;
  };
  // The time loop; `now` follows the state, so that run() can tell the sinks where it failed.
  RunResult run_steps(const std::optional<std::filesystem::path>& restart, sdk::StepInfo& now);
  Vote choose_dt(const sdk::StepInfo& now) const;
  // Global steps: sum over particles of dt / (the particle's own step, from every criterion's
  // vote_each and dt_max), the updates a step of dt would have cost had each particle taken its
  // own step (events.hpp, StepEnded::own_step_updates).
  double own_step_updates(const sdk::StepInfo& now, double dt);
  void write_snapshot(const sdk::StepInfo& now);
  void write_checkpoint(const sdk::StepInfo& now);
  // Runs the passes due now: those of `at` start or end as flagged, and with `cadence` those
  // whose every_steps / every_time falls due. Returns the reason to stop ("" to go on) when a
  // pass's stop_when_steady value has been steady over its interval.
  std::string run_analyses(const sdk::StepInfo& now, bool at_start, bool at_end, bool cadence,
                           std::int64_t previous_step = -1);
  // The per-step guard's view of the store: raw pointers, resolved once per run by bind_guard()
  // (the store's layout does not change inside run()), so check_state() allocates nothing.
  struct GuardFields {
    std::size_t n = 0;
    const std::int64_t* id = nullptr;
    const double* mass = nullptr;
    const double* vec[9] = {};                 // position, velocity, acceleration: x, y, z each
    const double* density = nullptr;           // with hydro: must be > 0
    const double* smoothing_length = nullptr;  // with hydro: must be > 0
    std::vector<const double*> evolved;        // the hydro's other evolved scalars (u): finite
    std::vector<std::string> evolved_names;
  };
  void bind_guard();
  // One pass over the fields: positions, velocities, accelerations, evolved scalars finite; mass
  // >= 0; with hydro, density and smoothing length finite and > 0. Throws sdk::RuntimeError
  // naming the first bad particle (index and id), the field, the step, the time, the value and
  // the last good snapshot (every snapshot is written after this check, so all on disk passed it).
  void check_state(const sdk::StepInfo& now) const;
  [[noreturn]] void report_bad_state(const sdk::StepInfo& now) const;
  io::CheckpointState state(const sdk::StepInfo& now) const;

  Simulation& sim_;
  io::RunContext context_;
  bool individual_ = false;          // run.timesteps: individual
  int bin_limit_ = 2;                // timestep.bin_limit
  std::unique_ptr<TimeBins> bins_;   // its integrator (time_bins.hpp)
  std::vector<double> own_dt_;       // global steps: each particle's own step (own_step_updates)
  double end_time_ = 0, snapshot_every_ = 0, dt_max_ = 0, dt_min_ = 0, damping_time_ = 0;
  std::int64_t max_steps_ = 0, checkpoint_every_ = 0;
  std::int64_t snapshot_index_ = 0;     // next snapshot file number
  std::int64_t snapshot_tick_ = 1;      // next snapshot time is tick * snapshot_every
  std::int64_t last_snapshot_step_ = -1;
  double last_snapshot_time_ = -1;      // < 0: unknown (a restart from an older checkpoint)
  GuardFields guard_;
  std::vector<std::int64_t> analysis_ticks_;  // per pass: next every_time tick
  // Per pass with stop_when_steady: (time, value) of its recent runs, back to one at least
  // steady_over old.
  std::vector<std::vector<std::pair<double, double>>> steady_history_;
  std::vector<std::int64_t> last_run_step_;  // per pass: the step it last ran at (-1: never)
};

}  // namespace ejecta::core
