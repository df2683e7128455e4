#pragma once
#include <optional>
#include <span>

#include "ejecta/sdk/component.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/kernel.hpp"
#include "ejecta/sdk/particles.hpp"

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
// The fields a gravity solver reads and writes, for its FieldCache (particles.hpp): bound once
// per store layout, so compute() looks nothing up. smoothing_length is empty in a scene without
// one (it feeds Softening::fill when eps follows h).
struct GravityFields {
  ConstVec3Span position;
  std::span<const double> mass;
  std::span<const double> smoothing_length;
  Vec3Span acceleration;
  Vec3Span gravity_acceleration;
  std::span<double> potential;

  // The fields every solver declares (its declare_fields()).
  static void declare(ParticleStore& store) {
    store.declare(field::position);
    store.declare(field::mass);
    store.declare(field::acceleration);
    store.declare(field::gravity_acceleration);
    store.declare(field::potential);
  }
  void bind(ParticleStore& store) {
    position = store.get(field::position);
    mass = store.get(field::mass);
    if (store.has(field::smoothing_length)) smoothing_length = store.get(field::smoothing_length);
    acceleration = store.get(field::acceleration);
    gravity_acceleration = store.get(field::gravity_acceleration);
    potential = store.get(field::potential);
  }
};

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
  // True when compute() honours StepInfo::active (targets only the active particles, from
  // sources at every particle's current position); run.timesteps: individual needs it.
  virtual bool computes_subsets() const { return false; }
};

}  // namespace ejecta::sdk
