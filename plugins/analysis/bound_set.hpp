#pragma once
// The particles gravitationally bound to the largest remnant (the seed's measurement: "the
// largest gravitationally bound mass", Appendix A: the frame of the lowest-potential particle,
// the sum of the masses with negative total energy).
//
// Seed method: compute every particle's potential phi_i (tree_potential.hpp), move to the frame
// of the particle with the lowest potential, v_ref = v_k with k = argmin phi, and count a
// particle bound when its total specific energy is negative:
//     e_i = |v_i - v_ref|^2 / 2 + phi_i < 0.
// Iterated variant: the potential and the frame are recomputed from the bound set alone (phi
// from the bound particles' mass, v_ref their centre-of-mass velocity) and the test repeated
// until the set stops changing. Unbound mass no longer deepens the well (escaping ejecta just
// outside the remnant add to phi in the seed method), and the frame is the remnant's, not one
// particle's. Removing mass only makes phi shallower, so the answer usually shrinks; the new
// frame can bind a few particles the first one did not.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/particles.hpp"
#include "pass_fields.hpp"

namespace ejecta::plugins::analysis {

struct BoundOptions {
  bool iterate = false;
  int max_iterations = 50;
  double theta = 0.5;     // tree opening angle for the potential (0: direct sum)
  double softening = 0;   // Plummer length when the store has no smoothing lengths [m]
  double G = sdk::constants::G;
};

struct BoundSet {
  std::vector<std::uint8_t> bound;   // per particle: 1 bound, 0 not
  double mass = 0.0;                 // [kg]
  std::size_t count = 0;
  double seed_mass = 0.0;            // the seed method's answer (the first pass) [kg]
  int iterations = 0;                // recomputations after the first pass (0: seed method)
  bool converged = true;             // the iteration stopped because the set stopped changing
  std::size_t frame_particle = 0;    // argmin phi of the first pass
  Eigen::Vector3d centre{0, 0, 0};   // centre of mass of the bound set [m]
  Eigen::Vector3d velocity{0, 0, 0}; // its velocity [m/s]
};

// Reads position, velocity, mass and (when present) smoothing_length. An empty store gives an
// empty set.
// tree: the simulation's octree over the same positions (AnalysisContext step.tree), or null.
BoundSet find_bound(const PassFields& fields, const BoundOptions& options, const sdk::Octree* tree = nullptr);

}  // namespace ejecta::plugins::analysis
