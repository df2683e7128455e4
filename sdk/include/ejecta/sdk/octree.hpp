#pragma once
// The core's octree over particle positions, used by plugins through this header. In a run it
// is the simulation's one spatial index (StepInfo::tree), searched by hydro (tree_neighbours.hpp),
// octree gravity and the analysis passes' friends-of-friends clumps and tree potential. Particles are
// sorted by their 63-bit Morton key within the bounding cube, so every node owns a contiguous
// range of the sorted ("tree") order and a subtree is a contiguous range of nodes:
//
//   nodes are stored depth first: the children of node n (when it has any) start at n + 1, and
//   next(n) is the first node after n's subtree. A walk that opens a node steps to n + 1; one
//   that accepts it (or finishes a leaf) jumps to next(n). No stack, no pointers.
//
// Each node keeps its octree cell (centre and side, fixed at build) and the tight bounding box
// of its particles (recomputed by refit()). build() sorts and splits until a node holds at most
// leaf_size particles (or the keys run out: 21 levels); refit() keeps the order and topology and
// only recomputes positions in tree order and the boxes, for steps where particles moved a
// little (the cells are then only a guide: a particle may have left its cell, never its box).
// Tree-walk clients measure a node by max(cell side, box extent) so that stays safe.
//
// Deterministic: the sort is stable (ties in key keep the particle index order) and nothing
// depends on the thread count.
#include <cstdint>
#include <span>
#include <vector>

#include "ejecta/sdk/export.hpp"
#include "ejecta/sdk/particles.hpp"

namespace ejecta::sdk {

class EJECTA_API Octree {
 public:
  // Sorts the particles of `x` and builds the nodes. leaf_size >= 1.
  void build(ConstVec3Span x, int leaf_size);
  // New positions for the same particles (same count, same order): tree-order positions and
  // node boxes are recomputed; keys, order and cells are kept.
  void refit(ConstVec3Span x);

  std::size_t size() const { return order_.size(); }  // particles
  std::size_t nodes() const { return count_.size(); }
  int leaf_size() const { return leaf_size_; }
  // Unique to this build among every build in the process (0 before the first): a cache of
  // data derived from the topology (target groups) compares it. refit() keeps it.
  std::uint64_t build_id() const { return build_id_; }
  // How many trees build() has made in this process so far, all objects together (a test
  // counts the builds of a step: the simulation's one index should be the only one).
  static std::uint64_t builds();

  // Tree order: order()[k] is the particle index at place k; rank()[i] the place of particle i.
  std::span<const std::uint32_t> order() const { return order_; }
  std::span<const std::uint32_t> rank() const { return rank_; }
  // Positions in tree order (refreshed by build() and refit()).
  const double* x() const { return sx_.data(); }
  const double* y() const { return sy_.data(); }
  const double* z() const { return sz_.data(); }

  // --- nodes (depth first; node 0 is the root) ----------------------------------------------
  std::uint32_t first(std::size_t n) const { return first_[n]; }  // first particle (tree order)
  std::uint32_t count(std::size_t n) const { return count_[n]; }
  std::uint32_t next(std::size_t n) const { return next_[n]; }    // first node after the subtree
  bool is_leaf(std::size_t n) const { return next_[n] == n + 1; }
  int level(std::size_t n) const { return level_[n]; }            // root: 0
  // The octree cell: centre and side [m] (the root cell is the bounding cube of build()).
  const double* cell_centre(std::size_t n) const { return &centre_[3 * n]; }
  double cell_side(std::size_t n) const { return side_[n]; }
  // Tight bounding box of the node's particles at the last build() / refit().
  const double* box_lo(std::size_t n) const { return &lo_[3 * n]; }
  const double* box_hi(std::size_t n) const { return &hi_[3 * n]; }

  // Target groups for grouped tree walks: the largest nodes holding at most group_size
  // particles (leaves where a leaf is larger), consecutive siblings merged while the total
  // stays within group_size (in a uniform set node counts jump by 8 per level, so single nodes
  // would average group_size / 5). In tree order; together they cover every particle once.
  struct Group {
    std::uint32_t first_node = 0, last_node = 0;  // siblings first_node .. last_node (via next())
    std::uint32_t first = 0, count = 0;           // their particles, in tree order
  };
  std::vector<Group> groups(int group_size) const;

 private:
  void build_nodes(std::size_t begin, std::size_t end, int level, const double centre[3],
                   double side);
  void fit_boxes();

  int leaf_size_ = 8;
  std::uint64_t build_id_ = 0;
  std::vector<std::uint64_t> keys_;  // sorted
  std::vector<std::uint64_t> keys_scratch_;   // the radix sort's other buffers, kept between builds
  std::vector<std::uint32_t> order_scratch_;
  std::vector<std::uint32_t> order_, rank_;
  std::vector<double> sx_, sy_, sz_;
  std::vector<std::uint32_t> first_, count_, next_;
  std::vector<std::uint8_t> level_;
  std::vector<double> centre_, side_, lo_, hi_;
};

}  // namespace ejecta::sdk
