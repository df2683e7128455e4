#pragma once
#include <cstdint>
#include <limits>
#include <span>

#include "ejecta/sdk/component.hpp"

namespace ejecta::sdk {

// What the scheduler passes to every timestep criterion.
struct TimestepContext {
  StepInfo step;
  SceneInfo scene;
  double length_scale = 0.0;  // the resolution length of the active physics [m]
};

// A timestep criterion (kind "timestep", YAML section `timestep:` keyed by name). The step is
// the minimum of all votes; a criterion with nothing to say returns +infinity.
class EJECTA_API TimestepCriterion : public Component {
 public:
  static constexpr const char* kind = "timestep";
  ~TimestepCriterion() override;
  virtual double vote(const ParticleStore& store, const TimestepContext& ctx) = 0;
  // Individual time steps: lowers dt[i] to this criterion's step for particle i (dt holds one
  // entry per particle, +infinity or another criterion's vote on entry). Only the entries of
  // the particles in `active` (ascending; empty: all) are read by the scheduler, so a criterion
  // may skip the rest. The default applies the global vote to every particle, which is right
  // for criteria that are global by nature (the gravity-density step of a scene's density).
  virtual void vote_each(const ParticleStore& store, const TimestepContext& ctx,
                         std::span<const std::uint32_t> active, std::span<double> dt) {
    const double v = vote(store, ctx);
    if (active.empty())
      for (double& d : dt) d = d < v ? d : v;
    else
      for (const std::uint32_t i : active) dt[i] = dt[i] < v ? dt[i] : v;
  }
};

}  // namespace ejecta::sdk
