#pragma once
// The events of a run, published on the I/O bus.
#include <filesystem>
#include <string>
#include <vector>

#include "ejecta/core/io/checkpoint.hpp"
#include "ejecta/sdk/analysis.hpp"
#include "ejecta/sdk/component.hpp"

namespace ejecta::core {

class Simulation;

// Conserved quantities of the whole system, computed on the synchronised state.
struct Totals {
  double e_kin = 0, e_int = 0, e_pot = 0;
  double e_tot() const { return e_kin + e_int + e_pot; }
  double p[3] = {0, 0, 0};
  double l[3] = {0, 0, 0};
};

struct RunStarted {
  const Simulation& sim;
  bool restarted = false;
};
struct StepEnded {
  const Simulation& sim;
  sdk::StepInfo step;       // step number after the step, time after it, dt taken
  std::string limited_by;   // the criterion that set dt
  const Totals& totals;
  double wall_seconds = 0;  // since the run started
  // Particles whose rates were computed in the step (all of them with global steps), and the
  // range of time bins in use after it (individual steps; 0 and 0 with global steps).
  std::int64_t active = 0;
  int bin_min = 0, bin_max = 0;
  // Global steps: the updates the step would have cost had every particle taken its own step
  // (sum over particles of dt / own dt): what individual steps could at best make of it, with no
  // power-of-two rounding and no limiter. 0 with individual steps.
  double own_step_updates = 0;
};
struct SnapshotDue {
  const Simulation& sim;
  sdk::StepInfo step;
  std::int64_t index = 0;
};
struct CheckpointDue {
  const Simulation& sim;
  sdk::StepInfo step;
  io::CheckpointState& state;  // sinks add what they need to restore
};
struct Restored {
  const Simulation& sim;
  const io::CheckpointState& state;
};
struct AnalysisDone {
  const Simulation& sim;
  std::string pass;
  sdk::StepInfo step;
  sdk::AnalysisResult result;
};
struct RunEnded {
  const Simulation& sim;
  sdk::StepInfo step;
  std::string reason;  // "end_time", "max_steps", "steady: ...", "interrupted by SIGTERM", or the error
  bool ok = true;
  bool interrupted = false;  // stopped by a signal (interrupt.hpp); ok is then false
};

}  // namespace ejecta::core
