#pragma once
// hydro.sph: standard (isotropic) smoothed particle hydrodynamics with the choices of the
// seed's study (Appendix A): density by the continuity equation (or by summation), symmetric
// momentum and energy equations, Monaghan artificial viscosity with an optional Balsara switch,
// optional XSPH, and smoothing lengths tied to the density, h = eta (m / rho)^(1/3), limited by
// h_min and h_max with the density floor rho_min = m / h_max^3 (seed A4). The pair loops live
// in sph_loops.hpp.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/hydro.hpp"
#include "ejecta/sdk/neighbours.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/tree_neighbours.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "sph_loops.hpp"

namespace ejecta::plugins::sph {

struct SphOptions {
  bool summation = false;      // density: summation instead of the continuity equation
  double eta = 0.0;            // h / (m / rho)^(1/3); 0: the kernel's recommended value
  double h_max = 0.0;          // [m]; 0: h_max_factor x the initial node spacing
  double h_max_factor = 4.0;
  double h_min = 0.0;          // [m]
  double alpha = 1.0, beta = 2.0;
  bool balsara = false;
  double xsph = 0.0;
};

// The fields the solver reads and writes, bound once per store layout (sdk::FieldCache); those
// the options leave out (balsara, velocity_divergence, density_rate, the XSPH velocity) stay empty.
struct SphFields {
  sdk::ConstVec3Span x, v;
  sdk::Vec3Span acceleration, xsph;
  std::span<const double> m;
  std::span<const std::int64_t> material;
  std::span<double> rho, u, P, c, h, du, drho, vsig, balsara, divv;
  void bind(sdk::ParticleStore& store, const SphOptions& options);
};

class SphHydro final : public sdk::Hydro {
 public:
  static constexpr const char* name = "sph";
  static const sdk::Declarations<SphOptions>& declarations();

  explicit SphHydro(const sdk::Parameters& parameters);
  explicit SphHydro(const SphOptions& options);

  void bind(sdk::HydroBindings bindings) override;
  std::vector<sdk::EvolvedField> evolved_fields() const override;
  void declare_fields(sdk::ParticleStore& store) override;
  void setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) override;
  void constrain(sdk::ParticleStore& store) override;
  void compute(sdk::ParticleStore& store, const sdk::StepInfo& step) override;
  double smoothing_length() const override { return min_h_; }
  std::string drift_velocity() const override;
  bool computes_subsets() const override { return true; }
  bool uses_index() const override { return true; }  // neighbours from the simulation's octree
  const sdk::NeighbourList* neighbours() const override { return &list_; }
  std::string approximations() const override;

  const SphOptions& options() const { return options_; }
  double h_max() const { return h_max_; }
  double eta() const { return eta_; }

 private:
  // The tree to search: the simulation's one index (StepInfo::tree), else one of its own
  // (outside a run: tests, benchmarks), built on the current positions.
  const sdk::Octree& tree_for(const sdk::StepInfo& step, sdk::ConstVec3Span x);
  // Summation density, for the `active` particles (empty: all).
  void solve_smoothing_lengths(sdk::ParticleStore& store, std::span<const std::uint32_t> active,
                               const sdk::Octree& tree);
  void tie_h_to_density(sdk::ParticleStore& store);         // continuity density
  SphArrays arrays(const SphFields& f) const;

  SphOptions options_;
  sdk::FieldCache<SphFields> fields_;
  sdk::HydroBindings bindings_;
  sdk::Domain domain_;
  double eta_ = 0.0, h_max_ = 0.0, min_h_ = 0.0;
  sdk::TreeNeighbours search_;
  sdk::Octree own_tree_;  // without StepInfo::tree only
  sdk::NeighbourList list_;
  std::vector<std::vector<double>> eos_scratch_;
  std::vector<double> radius_;
};

}  // namespace ejecta::plugins::sph
