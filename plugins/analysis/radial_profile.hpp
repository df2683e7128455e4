#pragma once
// analysis.radial-profile: density, pressure, internal energy and speed binned in radius about
// the bound remnant's centre of mass (the bound set of bound_set.hpp, seed method or iterated),
// with speeds in the remnant's frame. Bins are `bins` equal shells out to `max_radius` (default:
// the farthest bound particle). Table "profile": r_inner, r_outer, count, mass, shell_density
// (mass over shell volume), and the mass-weighted means density, pressure, internal_energy
// (those the store has), speed |v - v_c| and radial_velocity. Values: remnant_mass,
// half_mass_radius (of the bound set), central_density (the first bin's mean SPH density, or
// its shell density without hydro), max_radius.
#include "ejecta/sdk/analysis.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "bound_set.hpp"
#include "pass_fields.hpp"

namespace ejecta::plugins::analysis {

struct RadialProfileOptions {
  std::int64_t bins = 24;
  double max_radius = 0;  // [m]; 0: the farthest bound particle
  bool bound_only = true;
  BoundOptions remnant;   // how the bound set is found
};

class RadialProfile final : public sdk::Analysis {
 public:
  static constexpr const char* name = "radial-profile";
  static const sdk::Declarations<RadialProfileOptions>& declarations();
  explicit RadialProfile(const sdk::Parameters& p);

  sdk::AnalysisResult analyse(sdk::ParticleStore& store, const sdk::AnalysisContext& context) override;
  std::vector<std::string> value_names() const override;
  bool uses_index() const override { return true; }  // the remnant's bound set: the tree potential

 private:
  RadialProfileOptions options_;
  sdk::FieldCache<PassFields> fields_;
};

}  // namespace ejecta::plugins::analysis
