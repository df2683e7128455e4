#pragma once
// analysis.bound-mass: how much stays gravitationally bound (bound_set.hpp; the seed's method,
// or the iterated variant). Values: bound_mass [kg], bound_fraction (of the total mass),
// bound_fraction_of_target (M_bound / M_target; above 1 when the remnant keeps impactor
// material), target_bound_fraction (the share of the target's own mass that stays bound),
// bound_count, iterations, converged, seed_bound_fraction (the first pass's answer). The
// particle field "bound" (BoundFlags in snapshots) marks the bound particles.
#include "ejecta/sdk/analysis.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "bound_set.hpp"
#include "pass_fields.hpp"

namespace ejecta::plugins::analysis {

class BoundMass final : public sdk::Analysis {
 public:
  static constexpr const char* name = "bound-mass";
  static const sdk::Declarations<BoundOptions>& declarations();
  explicit BoundMass(const sdk::Parameters& p);

  void declare_fields(sdk::ParticleStore& store) override;
  sdk::AnalysisResult analyse(sdk::ParticleStore& store, const sdk::AnalysisContext& context) override;
  std::vector<std::string> value_names() const override;
  bool uses_index() const override { return true; }  // the tree potential walks it
  std::string approximations() const override;

 private:
  BoundOptions options_;
  sdk::FieldCache<PassFields> fields_;
  sdk::FieldCache<OutputField> flag_;
};

}  // namespace ejecta::plugins::analysis
