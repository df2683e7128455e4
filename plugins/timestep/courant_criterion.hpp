#pragma once
// timestep.courant: the Courant step of SPH,
//   dt = factor * min_i h_i / v_sig,i,
// with h_i the smoothing length and v_sig,i = max_j (c_i + c_j - 3 min(0, v_ij . r_ij / |r_ij|))
// the largest pairwise signal speed over the neighbours (Monaghan 1997, J. Comput. Phys. 136,
// 298), which already carries the artificial viscosity's contribution. Both fields are written
// by the hydro solver (physics.hydro) in every compute(); this criterion only reads them.
#include <span>

#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "ejecta/sdk/timestep.hpp"

namespace ejecta::plugins::timestep {

struct CourantCriterionOptions {
  double factor = 0.3;  // Courant number C, dimensionless, 0 < C <= 1
};

// What a vote reads, bound once per store layout (sdk::FieldCache).
struct CourantFields {
  // The length crossed per step: the kernel's shortest axis where the hydro solver declares one
  // (sdk::field::shortest_smoothing_axis, hydro.asph), else the smoothing length.
  std::span<const double> smoothing_length, signal_speed;
  bool shortest_axis = false;
  void bind(const sdk::ParticleStore& store);
};

class CourantCriterion final : public sdk::TimestepCriterion {
 public:
  static constexpr const char* name = "courant";
  static const sdk::Declarations<CourantCriterionOptions>& declarations();

  explicit CourantCriterion(const sdk::Parameters& parameters);
  explicit CourantCriterion(const CourantCriterionOptions& options);

  // Declares nothing: smoothing_length and signal_speed belong to the hydro solver, and a
  // scene without one must be refused (setup), not given zero-filled fields.
  void declare_fields(sdk::ParticleStore& store) override;
  // Throws sdk::InputError when the store lacks smoothing_length or signal_speed (no hydro).
  void check_fields(const sdk::ParticleStore& store) const override;
  void setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) override;
  // Particles with v_sig = 0 (before the first hydro pass, or a cold ideal gas: the hydro's
  // v_sig starts at the particle's own c_s, so a particle without neighbours still votes h/c_s) do
  // not vote; +infinity when none does (the scheduler's "no vote", never 0).
  // A signal speed that is NaN, infinite or negative, or a voting particle whose smoothing
  // length is not finite and > 0, is an error, not a vote: throws sdk::RuntimeError naming the
  // first such particle (index, and id when the store has ids) with its h and v_sig, rather
  // than returning a NaN that the scheduler would only report without the culprit.
  // Also throws when the step underflows to 0.
  double vote(const sdk::ParticleStore& store, const sdk::TimestepContext& ctx) override;
  void vote_each(const sdk::ParticleStore& store, const sdk::TimestepContext& ctx,
                 std::span<const std::uint32_t> active, std::span<double> dt) override;
  std::string approximations() const override { return {}; }

  const CourantCriterionOptions& options() const { return options_; }
  // min_i h_i / v_sig,i of the last vote [s] (+infinity when no particle voted).
  double last_crossing_time() const { return last_crossing_time_; }

 private:
  CourantCriterionOptions options_;
  sdk::FieldCache<CourantFields> fields_;
  double last_crossing_time_ = 0.0;
};

}  // namespace ejecta::plugins::timestep
