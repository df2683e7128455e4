#pragma once
// gravity.octree: Barnes-Hut self-gravity on the core's octree (sdk/octree.hpp).
//
// Per step: take the simulation's one octree (StepInfo::tree; outside a run, a tree of its own,
// built or refitted per `rebuild_every` of the options), compute each node's mass, centre of
// mass, traceless quadrupole and largest softening bottom-up, then walk the tree once per
// *group* of nearby targets (a node of at most group_size particles): a node is accepted as a
// multipole when it passes the opening criterion for every point of the group's box, its
// particles are taken one by one when its leaf must be opened. The group's targets then sum
// the same interaction lists (gravity_sums.hpp, the loops gravity.direct runs), vectorised.
//
// Acceptance of node n by a group with box B (all three must hold):
//   geometric (Barnes & Hut 1986, with Barnes 1994's centre-of-mass offset): d > l / theta + delta,
//     d the distance from n's centre of mass to B, l = n's size (cell side, or its box extent if
//     particles have drifted out since the build), delta = |com - cell centre|;
//   or relative (Springel 2005, MNRAS 364, 1105, eq. 18): G M l^2 / d^4 <= alpha |a_old|, with
//     |a_old| the smallest previous gravitational acceleration in the group (geometric on the
//     first step, where there is none);
//   convergence: d > b_max, the largest distance of n's particles from its centre of mass;
//   softening: the gap between n's box and B exceeds support * max(eps) of both, so every pair
//     the multipole stands for is exactly Newtonian (kernel softening has compact support;
//     Plummer softening has none and is refused).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/gravity.hpp"
#include "ejecta/sdk/registrar.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "ejecta/sdk/softening.hpp"

namespace ejecta::plugins::gravity_octree {

enum class Criterion { geometric, relative };
// 1/r in the far-field sums: fast = the AVX-512 estimate and one Newton step where the CPU has
// AVX-512 (gravity_sums_avx512.hpp; relative error < 6e-9), exact = 1 / std::sqrt everywhere.
enum class InverseSqrt { fast, exact };

struct OctreeOptions {
  sdk::SofteningOptions softening;
  double theta = 0.5;
  Criterion criterion = Criterion::geometric;
  double alpha = 0.005;
  bool quadrupole = true;
  int group_size = 64;
  InverseSqrt inverse_sqrt = InverseSqrt::fast;
  // Only for a tree of its own, when the caller gives none (StepInfo::tree: a test, a
  // benchmark); in a run the core's index has run.tree_leaf_size and run.tree_rebuild_every.
  int leaf_size = 32;
  int rebuild_every = 1;
};

// Interactions of the last compute() (64-bit: counts of interactions pass 2^31 at a few 1e7
// particles).
struct OctreeStats {
  std::int64_t particle_interactions = 0;  // target-particle pairs
  std::int64_t node_interactions = 0;      // target-node (multipole) pairs
  std::int64_t nodes = 0;
  std::int64_t groups = 0;         // groups walked (those with an active particle)
  std::int64_t targets = 0;        // particles whose gravity was computed
  bool rebuilt = false;             // the tree in use was built (not refitted) for this step
  bool shared = false;              // the tree was the simulation's (StepInfo::tree)
};

// What the walk reads of a node, packed together (two cache lines per visit, not ten arrays).
struct WalkNode {
  double lo[3], hi[3];  // box
  double com[3];
  double r_open2;       // (l / theta + delta)^2
  double b_max2;        // (largest particle distance from com)^2
  double soft;          // support * largest eps
  double mass_l2;       // M l^2 (relative criterion)
  std::uint32_t next;
};

class OctreeGravity final : public sdk::Gravity {
 public:
  static constexpr const char* name = "octree";
  static const sdk::Declarations<OctreeOptions>& declarations();
  // The scene check the loader runs (sdk::SceneCheck): a tree needs a softening law with
  // compact support, so Plummer is refused with the remedy.
  static void check_scene(const sdk::Parameters& parameters, const sdk::SceneChoices& scene);

  explicit OctreeGravity(const sdk::Parameters& parameters);
  explicit OctreeGravity(const OctreeOptions& options);

  void bind(const sdk::GravityBindings& bindings) override;
  void declare_fields(sdk::ParticleStore& store) override;
  void setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) override;
  void compute(sdk::ParticleStore& store, const sdk::StepInfo& step) override;
  double softening_length() const override;
  // Individual time steps: the tree holds every particle at its current position; groups
  // without an active particle are skipped, and a group's walk serves its active members only.
  bool computes_subsets() const override { return true; }
  bool uses_index() const override { return true; }  // walks the simulation's octree
  std::string approximations() const override;

  const OctreeOptions& options() const { return options_; }
  // inverse_sqrt: fast is in effect (asked for, and the CPU has AVX-512).
  bool fast_inverse_sqrt() const { return estimate_; }
  const OctreeStats& last_stats() const { return stats_; }
  // The tree of the last compute(): the simulation's, or the solver's own.
  const sdk::Octree& tree() const { return tree_in_use_ ? *tree_in_use_ : own_tree_; }

 private:
  // Mass, centre of mass, quadrupole, largest eps and b_max of every node, bottom-up.
  void compute_moments();

  OctreeOptions options_;
  sdk::Softening softening_;
  std::optional<sdk::KernelTable> kernel_;
  bool set_up_ = false;
  sdk::FieldCache<sdk::GravityFields> fields_;  // resolved once per store layout

  sdk::Octree own_tree_;                      // without StepInfo::tree only
  const sdk::Octree* tree_in_use_ = nullptr;  // for the current compute()
  std::vector<sdk::Octree::Group> groups_;
  std::uint64_t groups_build_ = 0;            // Octree::build_id() of groups_
  // Tree order copies of the particle data: m, eps, (support eps)^2, tree index.
  std::vector<double> m_, eps_, rs2_, eps_by_particle_;
  std::vector<std::uint32_t> ids_;
  // Node moments (structure of arrays, node order).
  std::vector<double> mass_, cx_, cy_, cz_, qxx_, qyy_, qzz_, qxy_, qxz_, qyz_;
  std::vector<double> eps_max_, b_max_;
  std::vector<WalkNode> walk_;  // what the walk reads of each node, packed
  std::vector<std::uint8_t> active_;  // tree order: 1 for the particles StepInfo::active names
  bool estimate_ = false;             // inverse_sqrt: fast on an AVX-512 CPU
  OctreeStats stats_;
};

}  // namespace ejecta::plugins::gravity_octree
