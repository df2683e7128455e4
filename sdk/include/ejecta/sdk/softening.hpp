#pragma once
// Gravitational softening lengths, shared by the gravity solvers (and open to solvers written
// out of tree): the parameters they declare and the per-particle eps they resolve.
//
// eps comes from, in this order:
//   1. `softening` (a fixed length for every particle);
//   2. with `adaptive_softening: true` (kernel law, hydro scene): eps_i = softening_factor * h_i,
//      updated every step (default factor 1: gravity smoothed like the SPH density, Price &
//      Monaghan 2007, MNRAS 374, 1347). Off by default: without their correction terms for a
//      changing eps, the force is not the gradient of the potential and energy drifts;
//   3. otherwise softening_factor * the scene's smallest node spacing, fixed (default factor 1
//      for a kernel, 0.5 for Plummer; with the cubic spline, eps = 1 spacing has the central
//      potential of a Plummer eps of 0.71 spacing).
// A pair uses eps_ij = max(eps_i, eps_j) (gravity_sums.hpp).
#include <optional>
#include <span>
#include <string>

#include "ejecta/sdk/component.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/export.hpp"
#include "ejecta/sdk/kernel.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"

namespace ejecta::sdk {

// The keys G, softening, softening_factor and adaptive_softening.
struct SofteningOptions {
  double G = constants::G;
  std::optional<double> softening;  // a fixed eps [m]
  std::optional<double> factor;     // softening_factor
  bool adaptive = false;            // adaptive_softening
};

// Their declarations, for a solver to include in its own:
//   d.include(&MyOptions::softening, sdk::softening_declarations());
EJECTA_API const Declarations<SofteningOptions>& softening_declarations();

class EJECTA_API Softening {
 public:
  Softening() = default;
  // `label` names the solver in errors.
  Softening(const SofteningOptions& options, std::string label);

  double G() const { return G_; }
  // Fixes the law (kernel or Plummer) and the source of eps. Throws InputError when no eps can
  // be found (no `softening`, no spacing) or a kernel softening would get eps = 0.
  void setup(const std::optional<KernelTable>& kernel, const ParticleStore& store,
             const SceneInfo& scene);
  // Per-particle eps in particle order, for the current smoothing lengths: `smoothing_length`
  // is the store's field (read only when from_smoothing_length(); a solver keeps the span in a
  // FieldCache, see GravityFields), or the store to look it up in.
  void fill(std::span<const double> smoothing_length, std::span<double> eps);
  void fill(const ParticleStore& store, std::span<double> eps);
  // True when eps follows h (changes every step).
  bool from_smoothing_length() const { return from_h_; }
  // The fixed eps (from_smoothing_length() false), or the smallest eps of the last fill().
  double length() const { return length_; }
  // "cubic-spline softening, eps = 1 x h" for the run manifest.
  std::string describe(const std::optional<KernelTable>& kernel) const;

 private:
  std::string label_;
  double G_ = 0.0;
  std::optional<double> fixed_;
  std::optional<double> factor_;
  bool adaptive_ = false;
  bool from_h_ = false;
  double factor_in_use_ = 0.0;
  double length_ = 0.0;
};

}  // namespace ejecta::sdk
