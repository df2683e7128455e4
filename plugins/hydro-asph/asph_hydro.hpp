#pragma once
// hydro.asph: adaptive SPH with a tensor smoothing scale per particle ("classic" ASPH: Owen,
// Villumsen, Shapiro & Martel 1998, ApJS 116, 155; Owen 2010, 5th SPHERIC workshop; the scheme
// of the seed's SPHERAL runs, Appendix A). Each particle carries a symmetric positive-definite
// H (1/m): its kernel is W_i(r) = det(H_i) W(|H_i r|), an ellipsoid whose axes are the inverse
// eigenvalues of H. The hydrodynamic equations, the viscosity, the density options and the
// EOS batches are those of hydro.sph (plugins/hydro-sph/sph_loops.hpp: the same forms, written
// again here, since plugins share only the sdk), with the kernel gradients taken through H
// (asph_loops.hpp).
//
// H evolves in two parts, as SPHERAL's "IdealH" mode does:
//  * through the step, the scheduler integrates dH/dt from the velocity gradient (evolved field
//    smoothing_tensor, rate smoothing_tensor_rate): the symmetric dH/dt under which the kernel's
//    metric G = H H follows the flow, dG/dt = -(L^T G + G L), L = dv/dx; in the eigenbasis of
//    H (eigenvalues l_a), dH_ab/dt = -(l_a^2 L_ab + l_b^2 L_ba) / (l_a + l_b). (The brief form
//    dH/dt = -H L is this where H L is symmetric; its symmetric part alone would turn an
//    anisotropic H at half the rate of a solid-body rotation.)
//  * at the end of each step (the first constrain() after a compute(), for the particles that
//    have not moved since), H is replaced by the ideal H of the particle's neighbour
//    distribution measured in that compute() (h_evolution: ideal; asph_hydro.cpp).
// Eigenvalues are kept within [1 / h_max, 1 / h_min] and the smallest >= h_min_ratio x the
// largest; smoothing_length holds the volume-equivalent h = det(H)^(-1/3), and the density
// floor is seed A4's rho_min = m / h_max^3.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "asph_loops.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/hydro.hpp"
#include "ejecta/sdk/neighbours.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "ejecta/sdk/tree_neighbours.hpp"

namespace ejecta::plugins::asph {

// The smoothing tensor H (snapshots: SmoothingTensors, N x 6: xx, xy, xz, yy, yz, zz) and its rate.
extern const sdk::FieldSpec smoothing_tensor;
extern const sdk::FieldSpec smoothing_tensor_rate;
extern const sdk::FieldSpec kernel_ellipsoid;
extern const sdk::Field<double> longest_smoothing_axis;

struct AsphOptions {
  bool summation = false;
  double nodes_per_h = 2.01;  // target h / (m / rho)^(1/3) of the ideal H (SPHERAL's nPerh)
  int moment_power = 8;       // p of the ideal H's second moment (1: SPHERAL's)
  bool ideal = true;          // h_evolution: ideal (true) or integrate
  double h_max = 0.0;         // [m]; 0: h_max_factor x the initial node spacing
  double h_max_factor = 4.0;
  double h_min = 0.0;         // [m]
  double h_min_ratio = 0.1;   // smallest / largest eigenvalue of H
  int start_iterations = 10;  // ideal-H iterations on the initial positions (fresh starts)
  double alpha = 1.0, beta = 2.0;
  bool balsara = false;
  double xsph = 0.0;
};

struct AsphFields {
  sdk::ConstVec3Span x, v;
  sdk::Vec3Span acceleration, xsph;
  std::span<const double> m;
  std::span<const std::int64_t> material;
  std::span<double> rho, u, P, c, h, du, drho, vsig, balsara, divv;
  std::span<double> shortest, longest;  // 1 / lambda_max(H), 1 / lambda_min(H)
  std::span<double> H[6], dH[6], ellipsoid[6];  // xx, xy, xz, yy, yz, zz
  void bind(sdk::ParticleStore& store, const AsphOptions& options);
};

class AsphHydro final : public sdk::Hydro {
 public:
  static constexpr const char* name = "asph";
  static const sdk::Declarations<AsphOptions>& declarations();

  explicit AsphHydro(const sdk::Parameters& parameters);
  explicit AsphHydro(const AsphOptions& options);

  void bind(sdk::HydroBindings bindings) override;
  std::vector<sdk::EvolvedField> evolved_fields() const override;
  void declare_fields(sdk::ParticleStore& store) override;
  void setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) override;
  void constrain(sdk::ParticleStore& store) override;
  void compute(sdk::ParticleStore& store, const sdk::StepInfo& step) override;
  double smoothing_length() const override { return min_h_; }
  std::string drift_velocity() const override;
  bool computes_subsets() const override { return true; }
  bool uses_index() const override { return true; }
  const sdk::NeighbourList* neighbours() const override { return &list_; }
  std::string approximations() const override;

  const AsphOptions& options() const { return options_; }
  double h_max() const { return h_max_; }
  // Replaces every H by its ideal H on the current positions, `rounds` times or until no H
  // changes by more than `tolerance` (relative, largest eigenvalue of the change); returns the
  // rounds taken. setup() runs it on fresh starts (start_iterations); tests call it.
  int iterate_ideal_h(sdk::ParticleStore& store, int rounds, double tolerance);

 private:
  const sdk::Octree& tree_for(const sdk::StepInfo& step, sdk::ConstVec3Span x);
  // Per particle: the metric G = H H, det H and the search radius support / (smallest eigenvalue).
  void prepare(const AsphFields& f);
  AsphArrays arrays(const AsphFields& f);
  // H within the eigenvalue limits, h = det(H)^(-1/3), the density floor; min_h_.
  void limit_all(const AsphFields& f);

  AsphOptions options_;
  sdk::FieldCache<AsphFields> fields_;
  sdk::HydroBindings bindings_;
  sdk::Domain domain_;
  double h_max_ = 0.0, min_h_ = 0.0;
  sdk::TreeNeighbours search_;
  sdk::Octree own_tree_;
  sdk::NeighbourList list_;
  std::vector<std::vector<double>> eos_scratch_;
  std::vector<double> radius_, det_, g_[6];
  std::vector<double> dvdx_, zeroth_, second_;  // per particle, from the last compute()
  std::vector<double> ideal_;                   // 6 per particle: the ideal H of the last compute()
  std::vector<std::uint32_t> pending_rows_;     // whose ideal H the next constrain() applies
  std::vector<double> pending_x_;               // their positions then (x, y, z per row)
  bool pending_ = false, pending_all_ = false;
};

}  // namespace ejecta::plugins::asph
