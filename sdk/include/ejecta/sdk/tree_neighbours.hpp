#pragma once
// Neighbour lists from the octree (octree.hpp): the simulation's one spatial index serves the
// SPH neighbour search as well as gravity and the analysis passes, so hydro builds no grid of
// its own (DESIGN.md, "Spatial index"). Implemented in the core, used by plugins through this
// header.
//
// The search is grouped, as a tree walk for gravity is: the tree's target groups (consecutive
// tree places, at most 32 particles) each walk the tree once for the box of their targets,
// collecting the leaves that box can reach (expanded by the group's largest radius, and for the
// symmetric list by each node's own largest radius); each target then tests the candidate
// leaves' particles, which lie contiguously in tree order, after a per-leaf box test of its
// own. Every pair is tested on the same positions the tree holds (its last build() or refit()),
// so call this after the tree has seen the current positions.
//
// Rows list their neighbours in tree order (ascending tree place), not by store index: the
// store is itself kept in Morton order (the scheduler re-sorts it), so the two mostly agree and
// the lists read memory forward. The lists are the same for any thread count.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "ejecta/sdk/domain.hpp"
#include "ejecta/sdk/export.hpp"
#include "ejecta/sdk/neighbours.hpp"
#include "ejecta/sdk/octree.hpp"

namespace ejecta::sdk {

class EJECTA_API TreeNeighbours {
 public:
  // Row per particle (rows empty) or row k for particle rows[k] (ascending store indices; the
  // active ones with individual time steps): every j != i with |x_i - x_j| < radius[i]. radius
  // is indexed by store index (size tree.size()); a zero radius gathers nothing. Along the
  // periodic axes of `domain` separations are taken to the nearest image, and a radius must
  // stay below half the box.
  void gather(const Octree& tree, std::span<const double> radius, std::span<const std::uint32_t> rows,
              NeighbourList& out, const Domain& domain = {});
  // The same rows with |x_i - x_j| < max(radius[i], radius[j]) (SPH forces: i sees j exactly
  // when j sees i).
  void symmetric(const Octree& tree, std::span<const double> radius, std::span<const std::uint32_t> rows,
                 NeighbourList& out, const Domain& domain = {});

  // Largest number of targets in one group walk.
  static constexpr int kGroupSize = 32;

 private:
  template <bool Symmetric, bool Periodic>
  void search(const Octree& tree, std::span<const double> radius, std::span<const std::uint32_t> rows,
              NeighbourList& out, const Domain& domain);

  std::vector<double> rt_;     // radius in tree order
  std::vector<double> reach_;  // per node: the largest radius of its particles
  std::vector<Octree::Group> groups_;
  std::uint64_t groups_build_ = 0;  // Octree::build_id() the groups were made for
  // The rows' tree places, grouped: group g's targets are targets_[tfirst_[g] .. tfirst_[g + 1]).
  std::vector<std::uint32_t> targets_, row_of_target_, tfirst_;
  // A growable buffer that does not zero what it adds (a row's room is written before it is
  // known how much of it is used).
  struct Buffer {
    std::unique_ptr<std::uint32_t[]> data;
    std::size_t size = 0, capacity = 0;
    void reserve_more(std::size_t extra);
  };
  // Per thread: the rows' entries (tree places) as found; per row: where they are.
  std::vector<Buffer> local_;
  std::vector<std::vector<std::uint32_t>> cand_;
  std::vector<std::uint32_t> row_thread_;
  std::vector<std::int64_t> row_begin_;
};

}  // namespace ejecta::sdk
