#pragma once
// Hydrodynamics (kind "hydro", YAML physics.hydro.solver). The core hands the solver the kernel
// the scenario names and the EOS of every material once, before declare_fields(); each step it
// calls compute(), which adds the hydrodynamic acceleration to "acceleration" (zeroed by the
// scheduler first) and writes the rates of the evolved fields.
//
// Time integration belongs to the scheduler: the solver lists the fields it evolves (internal
// energy, density when it integrates the continuity equation, a smoothing tensor) with their rate
// fields, and the scheduler advances them with the velocities in the same kick-drift-kick
// step: half kick, predicted value at the end of the step for compute(), closing half kick
// from the half-step value. After each update it calls constrain(), where the solver applies
// its floors and ties the smoothing length to the density.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ejecta/sdk/component.hpp"
#include "ejecta/sdk/eos.hpp"
#include "ejecta/sdk/kernel.hpp"
#include "ejecta/sdk/neighbours.hpp"

namespace ejecta::sdk {

// d(value)/dt = rate, both names of fields the solver declares, of one type: real, or vec3 or
// symtensor (integrated component by component: hydro.asph evolves its smoothing tensor H so).
struct EvolvedField {
  std::string value;
  std::string rate;
};

struct HydroBindings {
  KernelTable kernel;                            // physics.hydro.kernel
  std::vector<std::shared_ptr<const Eos>> eos;   // indexed by the "material" field
  std::vector<std::string> material_names;       // same order, for messages
};

class EJECTA_API Hydro : public Component {
 public:
  static constexpr const char* kind = "hydro";
  ~Hydro() override;
  // Called once, before declare_fields().
  virtual void bind(HydroBindings bindings) = 0;
  // The fields the scheduler integrates (valid after bind()).
  virtual std::vector<EvolvedField> evolved_fields() const = 0;
  // After the scheduler has changed positions or evolved fields: apply floors (rho_min, u_min),
  // smoothing lengths from densities, and so on. Also called once after setup().
  virtual void constrain(ParticleStore& /*store*/) {}
  // Adds the hydro acceleration and writes the rates, pressures, sound speeds, smoothing
  // lengths and signal speeds for the state in the store.
  virtual void compute(ParticleStore& store, const StepInfo& step) = 0;
  // The smallest smoothing length in effect [m] (a length scale for timestep criteria), known
  // from setup() on.
  virtual double smoothing_length() const = 0;
  // A vec3 field the scheduler adds to the velocity when it drifts positions (XSPH); "" for none.
  virtual std::string drift_velocity() const { return {}; }
  // True when compute() honours StepInfo::active: accelerations, rates and signal speeds are
  // written for the active particles only, from every neighbour's current (predicted) state.
  virtual bool computes_subsets() const { return false; }
  // The symmetric neighbour lists of the last compute(), one row per particle it computed (in
  // StepInfo::active order, or every particle), or nullptr. The time-bin limiter reads them:
  // a particle's neighbours may not take steps more than four times longer than its own
  // (Saitoh & Makino 2009).
  virtual const NeighbourList* neighbours() const { return nullptr; }
};

// P and c_s of every particle through its material's EOS: one batch call per material (the
// whole arrays at once when there is a single material; otherwise gathered into `scratch`).
inline void evaluate_eos_by_material(const std::vector<std::shared_ptr<const Eos>>& eos,
                                     std::span<const std::int64_t> material, std::span<const double> density,
                                     std::span<const double> internal_energy, std::span<double> pressure,
                                     std::span<double> sound_speed, std::vector<std::vector<double>>& scratch) {
  const std::size_t n = density.size();
  if (eos.empty()) throw RuntimeError("hydro: the scene defines no materials, so no EOS can give pressures");
  if (eos.size() == 1) {
    for (std::size_t i = 0; i < n; ++i)
      if (material[i] != 0)
        throw RuntimeError("hydro: particle index " + std::to_string(i) + " has material " + std::to_string(material[i]) +
                           " but the scene defines one material");
    eos[0]->evaluate(density, internal_energy, pressure, sound_speed);
    return;
  }
  scratch.resize(5);
  std::vector<std::vector<std::size_t>> members(eos.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t k = material[i];
    if (k < 0 || static_cast<std::size_t>(k) >= eos.size())
      throw RuntimeError("hydro: particle index " + std::to_string(i) + " has material " + std::to_string(k) +
                         ", outside the scene's " + std::to_string(eos.size()) + " materials");
    members[static_cast<std::size_t>(k)].push_back(i);
  }
  for (std::size_t k = 0; k < eos.size(); ++k) {
    const auto& idx = members[k];
    if (idx.empty()) continue;
    for (int a = 0; a < 4; ++a) scratch[a].resize(idx.size());
    for (std::size_t t = 0; t < idx.size(); ++t) {
      scratch[0][t] = density[idx[t]];
      scratch[1][t] = internal_energy[idx[t]];
    }
    eos[k]->evaluate(scratch[0], scratch[1], scratch[2], scratch[3]);
    for (std::size_t t = 0; t < idx.size(); ++t) {
      pressure[idx[t]] = scratch[2][t];
      sound_speed[idx[t]] = scratch[3][t];
    }
  }
}

}  // namespace ejecta::sdk
