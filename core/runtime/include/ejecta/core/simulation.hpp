#pragma once
// A simulation: the particle store, the components a scenario names (and nothing else), the
// initial conditions, and the I/O bus. The Scheduler (scheduler.hpp) runs its time loop.
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ejecta/core/events.hpp"
#include "ejecta/core/io/event_bus.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/analysis.hpp"
#include "ejecta/sdk/gravity.hpp"
#include "ejecta/sdk/hydro.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/particles.hpp"
#include "ejecta/sdk/placer.hpp"
#include "ejecta/sdk/timestep.hpp"

namespace ejecta::core {

class PluginLoader;

// The settled state of a body (bodies.NAME.relax; settling.hpp): positions relative to its
// centre of mass, and every real field of the settling run's store but the masses.
struct SettledBody {
  std::vector<Eigen::Vector3d> positions;
  std::map<std::string, std::vector<double>> reals;
};

struct NamedCriterion {
  std::string name;
  std::shared_ptr<sdk::TimestepCriterion> criterion;
};
struct ScheduledAnalysis {
  AnalysisSpec spec;
  std::shared_ptr<sdk::Analysis> pass;
};
// A component in use, for the manifest.
struct UsedComponent {
  std::string kind, name, version, library;
};

class Simulation {
 public:
  // Runs the initial-conditions stage's first part on `scenario` (initial_conditions.hpp: EOS
  // instances, densities, structures, scene units, the impact geometry), creates the components
  // and declares their fields. Without run.restart, also places the nodes; otherwise the
  // scheduler restores the store from the checkpoint.
  Simulation(Scenario scenario, PluginLoader& loader);
  ~Simulation();

  const Scenario& scenario() const { return scenario_; }
  sdk::ParticleStore& store() { return store_; }
  const sdk::ParticleStore& store() const { return store_; }
  const sdk::SceneInfo& scene() const { return scene_; }
  // On restart the scene comes from the checkpoint (the placers do not run again).
  void restore_scene(const sdk::SceneInfo& scene) { scene_ = scene; }
  io::EventBus& bus() { return bus_; }
  const std::filesystem::path& output_dir() const { return output_dir_; }

  sdk::Gravity* gravity() const { return gravity_.get(); }
  sdk::Hydro* hydro() const { return hydro_.get(); }
  // The EOS of each material, in Scenario::materials order.
  const std::vector<std::shared_ptr<sdk::Eos>>& eos() const { return eos_; }
  const std::vector<NamedCriterion>& criteria() const { return criteria_; }
  std::vector<ScheduledAnalysis>& analyses() { return analyses_; }
  const std::vector<UsedComponent>& used_components() const { return used_; }
  // The plugin libraries this process has loaded ("model only what a scene requires": only those
  // whose components the scene names), for the manifest.
  const PluginLoader& loader() const { return loader_; }
  PluginLoader& loader() { return loader_; }
  std::vector<std::string> approximations() const;

  // Fills the store from the bodies' placements (equal node masses within a body); a body in
  // `settled` (one entry per body, empty for those not settled; settling.hpp) starts in its
  // settled state instead.
  void build_initial_conditions(std::vector<SettledBody> settled = {});
  // The nodes each body's placer gave (made in the constructor unless the run restarts, so a
  // refused placement, such as a node-mass mismatch, stops the run before anything is written).
  const std::vector<sdk::Placement>& placements() const { return placements_; }
  // The impactor's node mass over the target's (scenario().impact; 0 without one or on restart).
  double impact_node_mass_ratio() const { return impact_node_mass_ratio_; }
  // Tells every component the store is ready (again): spans are resolved here.
  void setup_components();
  // Zeroes the accelerations and gathers every physics component's rates (of the particles
  // step.active names, when it names any: individual time steps).
  // Builds (or refits) the one spatial index first and hands it to the components in
  // StepInfo::tree.
  void compute_rates(const sdk::StepInfo& step);
  Totals totals() const;

  // The one spatial index (DESIGN.md): a Morton-ordered octree over the store's positions,
  // leaf size run.tree_leaf_size, kept only when a component of the scene uses it
  // (Component::uses_index). update_index() rebuilds it on steps that are multiples of
  // run.tree_rebuild_every (by step number, so a run and its restart agree) and whenever it does
  // not match the store, and refits it otherwise; compute_rates() calls it. index_now() refits
  // it to the positions as they are (analysis passes, after the kicks). Both return null when
  // no component uses the index or a position is not finite (the guard then stops the run
  // with the particle named).
  const sdk::Octree* update_index(std::int64_t step);
  const sdk::Octree* index_now();
  // Counts for the manifest: builds and refits of the index, re-sorts of the store.
  std::int64_t index_builds() const { return index_builds_; }
  std::int64_t index_refits() const { return index_refits_; }
  std::int64_t resorts() const { return resorts_; }
  bool rates_use_index() const { return rates_use_index_; }
  bool passes_use_index() const { return passes_use_index_; }
  // With run.morton_resort, re-sorts the store into the index's Morton order when the last
  // build found locality decayed (more than a fifth of consecutive tree places more than 32
  // apart in the store). Call it only where nothing holds per-particle state by store index
  // (a step or block boundary, before the next rates). The order is that of the positions
  // then (a build of its own), and the index is rebuilt at the next update. True when it
  // re-sorted.
  bool resort_if_decayed();
  // Whether the last build asked for a re-sort, for the checkpoint (a restart then re-sorts
  // where the uninterrupted run would).
  bool resort_pending() const { return resort_pending_; }
  void set_resort_pending(bool pending) { resort_pending_ = pending; }
  // The resolution length offered to timestep criteria: the smallest smoothing length with
  // hydro, else the gravitational softening, else the node spacing.
  double length_scale() const;

  // Wall-clock seconds spent per phase ("gravity", "io", ...), for the manifest.
  std::map<std::string, double>& timings() { return timings_; }
  const std::map<std::string, double>& timings() const { return timings_; }

 private:
  void deposit_blast(const BodySpec& body, std::size_t first, std::size_t end);
  // Runs the placers and the radial remap; matches the impactor's node mass to the target's.
  void place_bodies();
  // Refuses (sdk::InputError) a scene whose nodes cannot fit in memory, before any is placed.
  void check_scene_memory() const;
  PluginLoader& loader_;
  std::vector<std::shared_ptr<sdk::Eos>> eos_;  // one per material (Scenario::materials)
  Scenario scenario_;
  sdk::ParticleStore store_;
  sdk::SceneInfo scene_;
  io::EventBus bus_;
  std::filesystem::path output_dir_;
  std::shared_ptr<sdk::Gravity> gravity_;
  std::shared_ptr<sdk::Hydro> hydro_;
  std::vector<NamedCriterion> criteria_;
  std::vector<ScheduledAnalysis> analyses_;
  std::vector<std::shared_ptr<sdk::Placer>> placers_;  // one per body
  std::vector<sdk::Placement> placements_;             // one per body (empty on restart)
  std::string impact_report_;  // the node-mass match, for the log
  double impact_node_mass_ratio_ = 0.0;
  std::vector<UsedComponent> used_;
  std::map<std::string, double> timings_;
  sdk::Octree index_;
  int tree_leaf_size_ = 32;
  std::int64_t tree_rebuild_every_ = 1;
  bool morton_resort_ = true;
  bool index_matches_store_ = false;  // false after a re-sort or a restore
  bool rates_use_index_ = false, passes_use_index_ = false;
  bool resort_pending_ = false;
  std::int64_t index_builds_ = 0, index_refits_ = 0, resorts_ = 0;
  // The fields compute_rates() and totals() read every step, resolved once per layout.
  struct RateFields {
    sdk::Vec3Span acceleration;
    void bind(sdk::ParticleStore& s) { acceleration = s.get(sdk::field::acceleration); }
  };
  struct TotalsFields {
    sdk::ConstVec3Span position, velocity;
    std::span<const double> mass, internal_energy, potential;  // empty where not declared
    void bind(const sdk::ParticleStore& s) {
      position = s.get(sdk::field::position);
      velocity = s.get(sdk::field::velocity);
      mass = s.get(sdk::field::mass);
      if (s.has(sdk::field::internal_energy)) internal_energy = s.get(sdk::field::internal_energy);
      if (s.has(sdk::field::potential)) potential = s.get(sdk::field::potential);
    }
  };
  sdk::FieldCache<RateFields> rate_fields_;
  mutable sdk::FieldCache<TotalsFields> totals_fields_;
};

// Measures a phase into Simulation::timings().
class PhaseTimer {
 public:
  PhaseTimer(std::map<std::string, double>& timings, std::string phase)
      : timings_(timings), phase_(std::move(phase)), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() {
    timings_[phase_] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::map<std::string, double>& timings_;
  std::string phase_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ejecta::core
