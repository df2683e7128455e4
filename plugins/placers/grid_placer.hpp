#pragma once
// placer.grid: a simple cubic lattice trimmed to the sphere (the seed's method (a), section A:
// "on a rectangular grid"). It is the simplest placement and the one the seed warns about
// (artificial lattice symmetries in an impact); it stays as a baseline for comparisons.
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/placer.hpp"

namespace ejecta::plugins::placers {

class GridPlacer final : public sdk::Placer {
 public:
  static constexpr const char* name = "grid";
  static sdk::ParameterSchema schema();  // no parameters

  GridPlacer() = default;
  explicit GridPlacer(const sdk::Parameters& /*parameters*/) {}

  // nodes_across = n: spacing d = 2R/n, nodes at (k - (n-1)/2) d along each axis, so n nodes
  // span a diameter. count = N: d starts at (4 pi R^3 / 3 / N)^{1/3} and is then refined so
  // that the count inside the sphere is as close to N as the lattice allows (both the
  // node-centred and the cell-centred lattice are tried). Either way the lattice is symmetric
  // about the origin, only nodes with |x| <= R are kept (never one exactly on the surface), and
  // the centre of mass is put at the origin. Placement::spacing = d, the nearest-neighbour
  // distance. Deterministic: the same request gives the same nodes in the same order.
  // A box body gets a cell-centred lattice filling the box (which tiles periodic domains).
  sdk::Placement place(const sdk::PlacementRequest& request) const override;
};

}  // namespace ejecta::plugins::placers
