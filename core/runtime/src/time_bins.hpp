#pragma once
// Individual time steps (run.timesteps: individual): power-of-two time bins on an integer
// timeline, kick-drift-kick per bin, as in GADGET-2 (Springel 2005, MNRAS 364, 1105, section 5)
// and SWIFT.
//
// The run is cut into blocks. A block starts with every particle synchronised (full-step
// velocities, accelerations and rates at the block's start time t0) and ends synchronised again,
// at t0 + Delta, clipped to dt_max, the next snapshot time and end_time, so snapshots, analyses
// and checkpoints fall on block ends and see the state global steps would give them. Delta is
// the step, among 17 quantiles of the particles' votes, that needs fewest rate evaluations per
// unit time (block_length): with Delta the slowest particle's step, a bulk whose steps are just
// below it would lose half of them to the power-of-two rounding. Inside a block the time is an integer tick T in
// [0, 2^50]; a particle in bin (rung) r takes steps of 2^(50 - r) ticks = Delta / 2^r, the
// largest that is no longer than the step its criteria ask for (seed A1, A2 and the Courant
// step, per particle: TimestepCriterion::vote_each).
//
// Each sub-step goes from T to the next tick at which any particle's step ends:
//   drift   every particle: x += v_half dT (leapfrog positions are exact for any dT), and the
//           velocity and evolved scalars (u, rho) the forces see are predicted to the new time
//           from the half-step values and the last rates: v = v_half + a (T - T_mid);
//   rates   for the particles whose step ends now (StepInfo::active) only, from every
//           neighbour's drifted and predicted state;
//   kick    those particles: closing half kick with the new rates, a new bin from their votes
//           (a longer step only where the timeline is aligned to it), opening half kick.
// The limiter (Saitoh & Makino 2009, ApJ 697, L99): no particle's bin may be more than
// timestep.bin_limit (2) below a hydro neighbour's (steps at most four times longer), both ways: a particle choosing a
// step is held to its neighbours', and an inactive neighbour of a particle with a much shorter
// step is woken: its step is cut to end at the next tick of the bin it must be in (its opening
// kick and drift are corrected to the shorter step), so a shock entering a quiet region wakes
// it within one of the shocked particles' steps.
//
// Deterministic and independent of the thread count: every loop is per particle, the limiter's
// scatter runs serially, and the only reductions are exact (min, max). A checkpoint is written
// at a block end, where the state is that of global steps, so a restart continues bit for bit.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "ejecta/core/simulation.hpp"

namespace ejecta::core {

// The refusals of a bad vote and of a step below timestep.dt_min_fraction x run.end_time,
// worded the same for global and individual steps (the scheduler uses them too).
[[noreturn]] void refuse_vote(const std::string& criterion, double dt, const sdk::StepInfo& at);
[[noreturn]] void refuse_short_step(double dt, const std::string& by, const sdk::StepInfo& at, double dt_min);

// The arrays of a hydro's evolved fields (Hydro::evolved_fields), one entry per component: a
// real field gives one, a vec3 field three and a symtensor six (hydro.asph's smoothing tensor),
// each paired with the same component of its rate field. Throws sdk::RuntimeError when a value
// and its rate differ in type or either is an integer field.
struct EvolvedArray {
  double* value;
  const double* rate;
  std::string name;  // the value field's name (for messages)
};
std::vector<EvolvedArray> evolved_arrays(sdk::ParticleStore& store, const sdk::Hydro& hydro);

// What one sub-step reports (for diagnostics.csv and the progress line).
struct SubStep {
  sdk::StepInfo step;        // step number and time after it, dt = the drift just taken
  std::string limited_by;    // the criterion behind the shortest new step this sub-step
  std::int64_t active = 0;   // particles whose rates were computed
  int bin_min = 0, bin_max = 0;
  bool block_end = false;    // every particle is synchronised
};

class TimeBins {
 public:
  static constexpr int kMaxBin = 50;  // ticks per block: 2^kMaxBin

  explicit TimeBins(Simulation& sim);
  // The limits of a block: the longest step, the smallest allowed one (below it the run stops)
  // and where the block must end at the latest (the next output time or end_time: `cap`, and
  // `cap_by` its name; the block then ends exactly there).
  struct Limits {
    double dt_max = std::numeric_limits<double>::infinity();
    double dt_min = 0;
    double cap = std::numeric_limits<double>::infinity();  // latest end time of the block
    std::string cap_by;                                    // "output" or "end_time"
    double damping_time = 0;                               // settling runs: v *= exp(-dt / tau)
    int bin_limit = 2;  // timestep.bin_limit: largest bin difference between hydro neighbours
  };
  // Runs one block from the synchronised state `now`; calls `after` once per sub-step (the
  // scheduler's guard and StepEnded) and returns the state at the block's end.
  sdk::StepInfo run_block(const sdk::StepInfo& now, const Limits& limits,
                          const std::function<void(const SubStep&)>& after);

 private:
  // Lowers dt[i] to every criterion's vote for the particles in `active` (empty: all); returns
  // the name of the criterion that gave the smallest step among them.
  std::string vote(const sdk::StepInfo& now, std::span<const std::uint32_t> active);
  int bin_for(double dt) const;  // the smallest bin whose step Delta / 2^bin is <= dt
  // Velocity and evolved scalars of particle i predicted to tick T from its half-step values:
  // v = v_half + a (T - T_mid), the state the rates read.
  void predict(std::size_t i, std::int64_t T);
  // The block length (no longer than `longest`) that needs fewest rate evaluations for the
  // steps in dt_.
  double block_length(double longest) const;
  static std::int64_t ticks(int bin) { return std::int64_t{1} << (kMaxBin - bin); }
  // The limiter, after the sub-step's rates: bins of the active particles held within `gap` of
  // their neighbours', and inactive neighbours woken.
  void limit(std::int64_t T, int gap);
  void bind();

  Simulation& sim_;
  std::size_t n_ = 0;
  double delta_ = 0, tick_ = 0;  // the block's length and one tick [s]
  std::vector<double> dt_;       // per particle: the step its criteria ask for
  std::vector<std::int8_t> bin_, wanted_;
  std::vector<std::int64_t> begin_, end_;  // per particle: ticks of its step's start and end
  std::vector<std::uint32_t> active_;
  // Half-step values: velocity (x, y, z) and each evolved scalar.
  std::vector<double> vh_[3];
  struct Evolved {
    double* value;
    const double* rate;
    std::vector<double> half;
  };
  std::vector<Evolved> evolved_;
  sdk::Vec3Span x_, v_, a_, drift_extra_;
};

}  // namespace ejecta::core
