#pragma once
// The gravitational potential that a set of source particles makes at every particle, for the
// analysis passes (a particle's binding energy needs it; gravity solvers are not asked, so
// bound-mass works the same in a run, on a snapshot, and in a scene without self-gravity).
//
// Barnes-Hut monopole walk on the core's octree (sdk/octree.hpp), the simulation's own where the
// request names it (the sources weighed, the rest massless), else one built over the sources: a node
// of size s (the larger of its cell side and its box extent) at distance d from the target is
// taken whole when s < theta d and the target lies outside its box; otherwise it is opened.
// theta = 0 opens everything: the exact direct sum. The monopole error on the potential is of
// order (theta s / d)^2 / 2 of a node's term: at theta = 0.5 the potential is good to ~1e-3,
// far below what decides whether a particle is bound (tested against the direct sum).
//
// Softening: Plummer at the target's length, phi_i = -G sum_j m_j / sqrt(r_ij^2 + eps_i^2), so
// that coincident particles stay finite; with eps = h it changes the potential by at most
// ~G m_j / h per neighbour, a fraction ~N^(-2/3) of the body's G M / R. A target never counts
// itself (pass its index among the sources).
#include <cstdint>
#include <span>
#include <vector>

#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/particles.hpp"

namespace ejecta::plugins::analysis {

struct PotentialRequest {
  sdk::ConstVec3Span x;           // every particle
  std::span<const double> mass;   // every particle
  std::span<const double> eps;    // softening per target; empty: none
  // The sources, as particle indices; empty: every particle.
  std::span<const std::uint32_t> sources;
  double theta = 0.5;
  double G = 0.0;
  // The simulation's octree over x (StepInfo::tree), walked instead of a tree of the sources
  // built here; particles that are not sources weigh nothing in it. Null (or a tree of another
  // size): one is built over the sources.
  const sdk::Octree* tree = nullptr;
};

// Potential per unit mass [J/kg] at every particle.
std::vector<double> tree_potential(const PotentialRequest& request);

}  // namespace ejecta::plugins::analysis
