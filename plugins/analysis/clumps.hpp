#pragma once
// analysis.clumps: friends-of-friends groups (Davis et al. 1985): two particles closer than the
// linking length b are in the same clump, and so, transitively, is everything linked to either.
// The range searches walk the core's octree (sdk/octree.hpp). b is `linking_length`, or
// `linking_factor` times the scene's initial node spacing: with b = 1.5 d, nodes of a condensed
// body (HCP neighbours at d and sqrt(2) d) link and a fragment separated by a gap wider than b
// does not. Clumps are spatial: whether one is bound is bound-mass's question.
//
// Values: clumps (how many have at least min_members), largest_mass and second_mass [kg] and
// their fractions of the total, largest_members. Table "fragments": one row per clump with at
// least min_members, largest first (rank, members, mass, fraction, cumulative fraction, centre,
// velocity): the fragment mass distribution. Field "clump" (ClumpIDs): the particle's rank, -1
// in a clump below min_members.
#include "ejecta/sdk/analysis.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "pass_fields.hpp"

namespace ejecta::plugins::analysis {

// The friends-of-friends labels: group[i] is the smallest particle index of i's group.
// tree: the simulation's octree over x (StepInfo::tree), searched instead of one built here;
// null (or a tree of another size): one is built.
std::vector<std::uint32_t> friends_of_friends(const sdk::ConstVec3Span& x, double linking_length,
                                              const sdk::Octree* tree = nullptr);

struct ClumpsOptions {
  double linking_length = 0;  // [m]; 0: unset, linking_factor x the scene's spacing
  double linking_factor = 1.5;
  std::int64_t min_members = 1;
};

class Clumps final : public sdk::Analysis {
 public:
  static constexpr const char* name = "clumps";
  static const sdk::Declarations<ClumpsOptions>& declarations();
  explicit Clumps(const sdk::Parameters& p);

  void declare_fields(sdk::ParticleStore& store) override;
  sdk::AnalysisResult analyse(sdk::ParticleStore& store, const sdk::AnalysisContext& context) override;
  std::vector<std::string> value_names() const override;
  bool uses_index() const override { return true; }  // friends of friends on it

 private:
  ClumpsOptions options_;
  sdk::FieldCache<PassFields> fields_;
  sdk::FieldCache<OutputField> rank_;
};

}  // namespace ejecta::plugins::analysis
