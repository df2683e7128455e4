#pragma once
// The time loop: kick-drift-kick leapfrog; the step is the smallest vote of the active timestep
// criteria (the winner is logged), clipped to land exactly on output times and end_time;
// analysis passes on their cadence (those due at the end run before the last snapshot, so it
// carries their fields); snapshots and checkpoints; stop at end_time, max_steps, or when a
// pass's stop_when_steady value has settled.
#include <filesystem>
#include <optional>
#include <string>

#include "ejecta/core/simulation.hpp"

namespace ejecta::core {

struct RunResult {
  sdk::StepInfo last;
  std::string reason;  // "end_time", "max_steps" or "steady: <pass>.<value> ..."
};

class Scheduler {
 public:
  explicit Scheduler(Simulation& sim);
  // Runs from the initial conditions, or from `restart` (a checkpoint) when given.
  RunResult run(const std::optional<std::filesystem::path>& restart = std::nullopt);
  // Velocity damping dv/dt = -v / tau, applied after each closing kick as v *= exp(-dt/tau):
  // the settling runs of bodies.NAME.relax. 0 (the default): none.
  void set_damping(double tau) { damping_time_ = tau; }

 private:
  struct Vote {
    double dt;
    std::string by;
  };
  Vote choose_dt(const sdk::StepInfo& now) const;
  void write_snapshot(const sdk::StepInfo& now);
  void write_checkpoint(const sdk::StepInfo& now);
  // Runs the passes due now: those of `at` start or end as flagged, and with `cadence` those
  // whose every_steps / every_time falls due. Returns the reason to stop ("" to go on) when a
  // pass's stop_when_steady value has been steady over its interval.
  std::string run_analyses(const sdk::StepInfo& now, bool at_start, bool at_end, bool cadence);
  void check_finite(const sdk::StepInfo& now) const;
  io::CheckpointState state(const sdk::StepInfo& now) const;

  Simulation& sim_;
  double end_time_ = 0, snapshot_every_ = 0, dt_max_ = 0, dt_min_ = 0, damping_time_ = 0;
  std::int64_t max_steps_ = 0, checkpoint_every_ = 0;
  std::int64_t snapshot_index_ = 0;     // next snapshot file number
  std::int64_t snapshot_tick_ = 1;      // next snapshot time is tick * snapshot_every
  std::int64_t last_snapshot_step_ = -1;
  std::vector<std::int64_t> analysis_ticks_;  // per pass: next every_time tick
  // Per pass with stop_when_steady: (time, value) of its recent runs, back to one at least
  // steady_over old.
  std::vector<std::vector<std::pair<double, double>>> steady_history_;
  std::vector<std::int64_t> last_run_step_;  // per pass: the step it last ran at (-1: never)
};

}  // namespace ejecta::core
