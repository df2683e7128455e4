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
#include "ejecta/sdk/parameters.hpp"
#include "bound_set.hpp"
#include "pass_fields.hpp"

namespace ejecta::plugins::analysis {

class RadialProfile final : public sdk::Analysis {
 public:
  static constexpr const char* name = "radial-profile";
  static sdk::ParameterSchema schema();
  explicit RadialProfile(const sdk::Parameters& p);

  sdk::AnalysisResult analyse(sdk::ParticleStore& store, const sdk::AnalysisContext& context) override;
  std::vector<std::string> value_names() const override;

 private:
  BoundOptions options_;
  std::int64_t bins_ = 24;
  double max_radius_ = 0;  // 0: the farthest bound particle
  bool bound_only_ = true;
  sdk::FieldCache<PassFields> fields_;
};

}  // namespace ejecta::plugins::analysis
