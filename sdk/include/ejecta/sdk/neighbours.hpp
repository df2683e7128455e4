#pragma once
// Neighbour search for particle methods (SPH), implemented in the core and used by plugins
// through this header. A uniform cell grid: build() bins the particles into cells of at least
// the side asked for (enlarged when the grid would have far more cells than particles), sorts
// their indices by cell (stably: store order inside a cell) and copies their positions in that
// order, so a query reads its candidates contiguously whatever the order of the store. A query
// visits every cell its search radius reaches, so any cell size gives the same lists (cells
// near the typical radius are fastest). The lists are compressed (CSR), built in parallel, with
// ascending indices, the same for any thread count.
//
// In a run, hydro searches the simulation's one octree instead (tree_neighbours.hpp); this grid
// serves tools (placement quality) and is the benchmark's reference. Nothing here reorders the
// store (the scheduler keeps it in the octree's Morton order: run.morton_resort); morton_keys()
// and morton_order() (below) give a Z-order a caller may apply with ParticleStore::permute.
#include <cstdint>
#include <span>
#include <vector>

#include "ejecta/sdk/domain.hpp"
#include "ejecta/sdk/export.hpp"
#include "ejecta/sdk/particles.hpp"

namespace ejecta::sdk {

// Neighbours of particle i: index[offset[i]] .. index[offset[i + 1] - 1], in the order of the
// search that made the list (NeighbourSearch: ascending index; TreeNeighbours: tree order).
// 64-bit offsets: pair counts pass 2^31 long before particle counts do.
struct NeighbourList {
  std::vector<std::int64_t> offset;  // size n + 1
  std::vector<std::uint32_t> index;
  std::size_t size() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::int64_t pairs() const { return offset.empty() ? 0 : offset.back(); }
};

class EJECTA_API NeighbourSearch {
 public:
  // Bins `x` into cells of side >= cell_size (enlarged if the grid would have far more cells
  // than particles). Call again whenever positions move. Along the periodic axes of `domain`
  // positions must lie in [lower, upper); separations are then taken to the nearest image
  // (Domain::nearest_image), and a search radius must stay below half the box.
  void build(ConstVec3Span x, double cell_size, const Domain& domain = {});

  // All j != i with |x_i - x_j| < radius[i] (a gather search: density by summation).
  void gather(ConstVec3Span x, std::span<const double> radius, NeighbourList& out) const;
  // All j != i with |x_i - x_j| < max(radius[i], radius[j]) (symmetric: SPH forces, so that
  // i sees j exactly when j sees i): the gather list united with its transpose. Any cell size
  // works; cells near the typical radius are fastest.
  void symmetric(ConstVec3Span x, std::span<const double> radius, NeighbourList& out) const;
  // The rows of symmetric() for the particles in `rows` only (ascending indices; individual
  // time steps: the active ones): row k lists every j != rows[k] with |x_i - x_j| <
  // max(radius[i], radius[j]), ascending, exactly as symmetric() would. In
  // open space each row is searched directly (cells are skipped unless they are within the
  // row's radius or hold a particle whose radius reaches the row), so the cost follows the
  // number of rows, not of particles; in a periodic box the full lists are built and the rows
  // copied.
  void symmetric(ConstVec3Span x, std::span<const double> radius, std::span<const std::uint32_t> rows,
                 NeighbourList& out) const;

  double cell_size() const { return cell_; }
  std::size_t cells() const { return static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]; }

 private:
  void query(ConstVec3Span x, std::span<const double> radius, NeighbourList& out) const;
  // The symmetric rows of rows[0..nr) (nullptr: every particle) in open space.
  void search_rows(ConstVec3Span x, std::span<const double> radius, const std::uint32_t* rows, std::size_t nr,
                   NeighbourList& out) const;
  template <bool Periodic>
  void scan(std::span<const double> radius, NeighbourList& out) const;
  double origin_[3] = {0, 0, 0};
  double width_[3] = {0, 0, 0};  // cell widths (periodic axes: the box divided evenly)
  Domain domain_;
  double cell_ = 0, max_radius_seen_ = 0;
  std::int64_t dims_[3] = {1, 1, 1};
  std::vector<std::int64_t> cell_start_;  // size cells + 1
  std::vector<std::uint32_t> sorted_;     // particle indices by cell
  std::vector<double> sx_, sy_, sz_;      // their positions, in the same (cell) order
  std::vector<std::uint32_t> rank_;       // particle index -> place in sorted_
  std::vector<std::uint32_t> cell_of_;    // build() scratch: each particle's cell
  // Scratch kept between queries (so one object serves one query at a time).
  mutable std::vector<std::vector<std::uint32_t>> local_;  // per-thread query buffers
  mutable NeighbourList gathered_;                         // symmetric(): the gather list
  mutable std::vector<std::int64_t> t_offset_, fill_;      // and its transpose
  mutable std::vector<std::uint32_t> t_index_;
  mutable NeighbourList all_;                              // symmetric() over rows: the full lists
  mutable std::vector<double> cell_reach_;                 // per cell: the largest radius in it
  mutable std::vector<double> block_reach_;                // per 4x4x4 block of cells: the same
  std::size_t n_ = 0;
};

// 63-bit Morton keys (21 bits per axis) of positions within their bounding box, and the order
// that sorts particles by them (new index -> old index, for ParticleStore::permute).
EJECTA_API std::vector<std::uint64_t> morton_keys(ConstVec3Span x);
EJECTA_API std::vector<std::size_t> morton_order(ConstVec3Span x);

}  // namespace ejecta::sdk
