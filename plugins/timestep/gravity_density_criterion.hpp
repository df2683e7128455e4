#pragma once
// timestep.gravity-density: the seed's gravity time step (A1),
//   dt = fraction * t_grav,   t_grav = (G rho)^(-1/2),
// with rho an average density. The seed notes it suits large structures and misleads once a
// sheet of ejecta mixes high and low densities (then A2, timestep.acceleration, is the one to use);
// `density_from` chooses which density stands for rho.
#include <optional>
#include <span>
#include <string>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "ejecta/sdk/timestep.hpp"

namespace ejecta::plugins::timestep {

enum class DensitySource {
  scene,    // the target's mean density at the start (SceneInfo::mean_density: the impact's
            // target, else the most massive body)
  maximum,  // the largest particle density now (field "density"; conservative)
  mean,     // the mass-weighted mean particle density now (field "density")
};

struct GravityDensityOptions {
  double fraction = 0.1;
  double G = sdk::constants::G;
  DensitySource source = DensitySource::scene;
  std::optional<double> density;  // a fixed rho [kg m^-3]; overrides `density_from`
};

// What a vote reads when the density comes from the particles, bound once per store layout
// (sdk::FieldCache): the mass only for the mass-weighted mean.
struct GravityDensityFields {
  std::span<const double> density, mass;
  void bind(const sdk::ParticleStore& store, DensitySource source);
};

class GravityDensityCriterion final : public sdk::TimestepCriterion {
 public:
  static constexpr const char* name = "gravity-density";
  static const sdk::Declarations<GravityDensityOptions>& declarations();

  explicit GravityDensityCriterion(const sdk::Parameters& parameters);
  explicit GravityDensityCriterion(const GravityDensityOptions& options) : options_(options) {}

  // Throws sdk::RuntimeError when the density it needs is missing, zero or not finite.
  double vote(const sdk::ParticleStore& store, const sdk::TimestepContext& ctx) override;
  const GravityDensityOptions& options() const { return options_; }

 private:
  GravityDensityOptions options_;
  sdk::FieldCache<GravityDensityFields> fields_;
};

}  // namespace ejecta::plugins::timestep
