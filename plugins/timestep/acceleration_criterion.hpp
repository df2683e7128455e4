#pragma once
// timestep.acceleration: the seed's acceleration time step (A2),
//   dt = fraction * t_acc,   t_acc = sqrt(L / a_max),
// with L a length scale of the system and a_max the largest instantaneous acceleration of any
// node. The seed prefers it to the density-based gravity step (A1) once ejecta sheets mix high
// and low densities.
#include <optional>

#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "ejecta/sdk/timestep.hpp"

namespace ejecta::plugins::timestep {

struct AccelerationCriterionOptions {
  double fraction = 0.25;       // dimensionless, 0 < fraction <= 10
  std::optional<double> length; // L [m]; unset: TimestepContext::length_scale
};

// What a vote reads, bound once per store layout (sdk::FieldCache).
struct AccelerationFields {
  sdk::ConstVec3Span acceleration;
  void bind(const sdk::ParticleStore& store);
};

class AccelerationCriterion final : public sdk::TimestepCriterion {
 public:
  static constexpr const char* name = "acceleration";
  static const sdk::Declarations<AccelerationCriterionOptions>& declarations();

  explicit AccelerationCriterion(const sdk::Parameters& parameters);
  explicit AccelerationCriterion(const AccelerationCriterionOptions& options);

  void declare_fields(sdk::ParticleStore& store) override;
  // +infinity when no particle accelerates (a cold body at rest: no vote, never 0).
  // Throws sdk::RuntimeError when an acceleration is not finite, when no positive length scale
  // is known, or when the step would underflow to 0.
  double vote(const sdk::ParticleStore& store, const sdk::TimestepContext& ctx) override;
  void vote_each(const sdk::ParticleStore& store, const sdk::TimestepContext& ctx,
                 std::span<const std::uint32_t> active, std::span<double> dt) override;

  const AccelerationCriterionOptions& options() const { return options_; }
  // a_max and L of the last vote (for diagnostics).
  double last_max_acceleration() const { return last_a_max_; }
  double last_length() const { return last_length_; }

 private:
  AccelerationCriterionOptions options_;
  sdk::FieldCache<AccelerationFields> fields_;
  double last_a_max_ = 0.0;
  double last_length_ = 0.0;
};

}  // namespace ejecta::plugins::timestep
