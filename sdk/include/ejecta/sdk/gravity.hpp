#pragma once
#include <optional>

#include "ejecta/sdk/component.hpp"
#include "ejecta/sdk/kernel.hpp"

namespace ejecta::sdk {

// What the core hands a gravity solver before declare_fields(): the softening law the scene
// chose with physics.gravity.softening_kernel (a core key, like physics.hydro.kernel).
struct GravityBindings {
  // The kernel whose mass distribution softens each particle (kernel-consistent softening:
  // with hydro, by default the hydro kernel itself). Unset: Plummer softening.
  std::optional<KernelTable> softening_kernel;
};

// Self-gravity (kind "gravity", YAML physics.gravity.solver). compute() adds the gravitational
// acceleration to the "acceleration" field (which the scheduler zeroes before the rates are
// gathered), writes it alone to "gravity_acceleration" and the specific potential to
// "potential".
class EJECTA_API Gravity : public Component {
 public:
  static constexpr const char* kind = "gravity";
  ~Gravity() override;
  // Called once, before declare_fields(). Throws InputError for a softening law the solver
  // cannot use (the octree needs compact support).
  virtual void bind(const GravityBindings& bindings) = 0;
  virtual void compute(ParticleStore& store, const StepInfo& step) = 0;
  // The softening length in effect [m] (a length scale for timestep criteria; the smallest
  // one when it varies from particle to particle); 0 if not yet known (before setup()).
  virtual double softening_length() const = 0;
};

}  // namespace ejecta::sdk
