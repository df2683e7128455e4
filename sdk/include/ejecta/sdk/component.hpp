#pragma once
// The base of every component a plugin registers, and what a component is told at setup.
#include <cstdint>
#include <span>
#include <string>

#include "ejecta/sdk/domain.hpp"
#include "ejecta/sdk/export.hpp"
#include "ejecta/sdk/particles.hpp"

namespace ejecta::sdk {

class Octree;  // octree.hpp

// Facts about the scene that components may need at setup.
struct SceneInfo {
  double spacing = 0.0;       // smallest initial node spacing of any body [m]
  double total_mass = 0.0;    // [kg]
  double mean_density = 0.0;  // of the target body (below) [kg m^-3]
  double radius = 0.0;        // of the target body [m]
  double end_time = 0.0;      // [s]
  // The target: the impact's target, else the most massive body. Its index is the value of
  // the particle field "body" (BodyIDs) of its nodes; -1 when the scene has no bodies.
  int target_body = -1;
  double target_mass = 0.0;   // [kg]
  Domain domain;              // open space unless the scenario declares a periodic box
};

// Where the time loop stands when a component is asked for something.
struct StepInfo {
  std::int64_t step = 0;
  double time = 0.0;  // [s]
  double dt = 0.0;    // the step being taken, or the last one [s]
  // With individual time steps (run.timesteps: individual), the particles whose rates are
  // wanted at this time, ascending store indices: a Gravity or Hydro that computes_subsets()
  // adds accelerations and writes rates for these only (the scheduler zeroes their
  // accelerations alone; every other particle keeps what it has). Empty: every particle.
  std::span<const std::uint32_t> active;
  bool all_active() const { return active.empty(); }
  // The simulation's one spatial index (DESIGN.md): a Morton-ordered octree over every
  // particle's current position, built or refitted by the core once per rate evaluation
  // (run.tree_leaf_size, run.tree_rebuild_every) and before analysis passes run. Components
  // search through it (tree_neighbours.hpp, a tree walk) instead of building their own; null
  // when a caller outside a run (a test, a benchmark) provides none, and then a component
  // builds its own.
  const Octree* tree = nullptr;
};

class EJECTA_API Component {
 public:
  virtual ~Component();
  // Declare the particle fields this component reads or writes (before allocation).
  virtual void declare_fields(ParticleStore& /*store*/) {}
  // Called once every component of the scene has declared its fields, before anything is
  // written: throw InputError when a field this component reads is missing (a criterion that
  // needs a solver the scene does not have). The store is not allocated yet.
  virtual void check_fields(const ParticleStore& /*store*/) const {}
  // Called once per run, when the store is allocated and holds the initial conditions (or the
  // state of the checkpoint a run restarts from), before the first step. The core does not
  // change the store's layout during a run, but a component may be handed another store
  // (`ejecta analyze`, tests) and is not told again: keep spans in a FieldCache (particles.hpp),
  // which resolves them here or at first use and again when layout_version() changes.
  virtual void setup(ParticleStore& /*store*/, const SceneInfo& /*scene*/) {}
  // A one-line summary of any approximation in effect, for the run manifest ("" if none); the
  // manifest prefixes it with the component's kind and name.
  virtual std::string approximations() const { return {}; }
  // True when the component searches the simulation's one spatial index (StepInfo::tree): the
  // core builds the index only for a scene with such a component ("model only what a scene
  // requires").
  virtual bool uses_index() const { return false; }
};

}  // namespace ejecta::sdk
