#pragma once
// gravity.direct: the exact softened pairwise sum, O(N^2). It is the reference every other
// gravity solver (the octree) is measured against, so it trades speed for exactness only where
// the physics asks for it: the one approximation is the softening, named in the run manifest.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/gravity.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "ejecta/sdk/softening.hpp"

namespace ejecta::plugins::gravity_direct {

class DirectGravity final : public sdk::Gravity {
 public:
  // The registered name and the parameters it declares (`physics.gravity` in YAML).
  static constexpr const char* name = "direct";
  static sdk::ParameterSchema schema();

  // From the resolved parameters (every declared name present, defaults filled in).
  explicit DirectGravity(const sdk::Parameters& parameters);

  // Any softening: a kernel (compact support) or Plummer.
  void bind(const sdk::GravityBindings& bindings) override;
  void declare_fields(sdk::ParticleStore& store) override;
  void setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) override;
  void compute(sdk::ParticleStore& store, const sdk::StepInfo& step) override;
  // eps [m] once setup() has resolved it (the smallest when it follows h); 0 before.
  double softening_length() const override;
  bool computes_subsets() const override { return true; }
  std::string approximations() const override;

  // Pair interactions evaluated by the last compute(): N (N - 1), 64-bit (counts of pairs
  // overflow 32 bits at N ~ 46,000).
  std::int64_t last_pair_count() const { return last_pair_count_; }

 private:
  sdk::Softening softening_;
  std::optional<sdk::KernelTable> kernel_;  // unset: Plummer
  bool set_up_ = false;

  // Resolved once per layout (setup(), or compute() after a resize): no lookup per step or pair.
  sdk::FieldCache<sdk::GravityFields> fields_;
  std::vector<double> eps_, rs2_;  // per particle: eps and (support eps)^2

  std::int64_t last_pair_count_ = 0;
};

}  // namespace ejecta::plugins::gravity_direct
