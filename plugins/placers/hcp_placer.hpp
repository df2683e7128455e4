#pragma once
// placer.hcp: a hexagonal close packing trimmed to the sphere (the seed's method (d), section A:
// "The Hexagonal Close Packing arrangement, trimmed to a spherical shape by removing nodes
// outside a given radius, seems to work best. It guarantees equal distance between all 12
// immediate neighbors of a node").
//
// The lattice: triangular layers of spacing d stacked ABAB (true HCP, not the ABC stacking of
// FCC), the layers h = sqrt(2/3) d apart, each layer's nodes above the centroids of the
// triangles of the layer below. Every interior node has 12 neighbours at d, 6 at sqrt(2) d,
// 2 at sqrt(8/3) d (straight above and below, two layers away; FCC has none there), then 18 at
// sqrt(3) d. One node per d^3 / sqrt(2) of volume (packing fraction pi / sqrt(18) = 0.74).
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/placer.hpp"

namespace ejecta::plugins::placers {

class HcpPlacer final : public sdk::Placer {
 public:
  static constexpr const char* name = "hcp";
  static sdk::ParameterSchema schema();  // no parameters

  HcpPlacer() = default;
  explicit HcpPlacer(const sdk::Parameters& /*parameters*/) {}

  // Sphere, nodes_across = n: d = 2R/n, and the lattice origin (the body's centre) is an
  // octahedral hole, midway between two layers: there is no node at the centre (its six
  // nearest nodes form an octahedron at d / sqrt(2)). That point is a centre of inversion of
  // HCP, so the trimmed sphere is symmetric under x -> -x and its centre of mass is the origin
  // up to round-off; and no node of that lattice is ever exactly at distance n d / 2 = R from
  // it (12 |x|^2 / d^2 is 2 mod 4, 3 n^2 never is), so nodes with |x| < R are kept and none
  // sits on the surface. 60 across gives 159,876 nodes (sqrt(2) pi n^3 / 6 = 159,944). One
  // node across: the single node at the centre (a sphere of radius d/2 about a hole holds none).
  //
  // Sphere, count = N: d starts at the packing estimate (sqrt(2) 4 pi R^3 / 3 / N)^{1/3}; the
  // count inside the sphere is then made the closest to N that the lattice allows, with exact
  // integer counts (a bisection on the squared radius in lattice units) for each of five
  // symmetric origins (the octahedral hole above, the midpoint of two neighbouring holes, both
  // centres of inversion; a node, and the two other points of a layer on its 3-fold axes,
  // which have a mirror and a 3-fold axis, so their centre of mass is also the origin up to
  // round-off). Several origins are needed because the lattice's shells of equal radius hold up
  // to 24 or 48 nodes each: one origin alone misses N by up to ~5 % at a few hundred nodes.
  // With all five, the count is within 2.4 % of N for 100 <= N < 500 (median 0.4 %), 0.9 % for
  // 500 <= N < 2000 (median 0.13 %; 2000 gives 2004), 0.6 % up to 10^4 (median 0.04 %) and
  // 0.1 % above (160,000 gives 160,006). d is then put in the middle of the range of spacings
  // that give that count, so no node is on the surface.
  //
  // Either way only nodes with |x| < R are kept, the centre of mass is put at the origin (a
  // shift of round-off size) and Placement::spacing = d, the nearest-neighbour distance.
  // Deterministic: the same request gives the same nodes in the same order.
  //
  // Box: the same lattice (octahedral hole at the box's centre, layers normal to z, rows along
  // x) with the nodes strictly inside the box; nodes_across = n: d = L_x / n; count = N: the
  // spacing whose count is closest to N, in the middle of its range (counts step by whole rows
  // or layers there: a 1 m cube asked for 1000 gets 1020, a 3 x 1 x 1 m box asked for 3000
  // gets 3180). The faces lose about half a row or layer spacing each. The box is filled, but
  // does not tile periodically: the layer and row spacings (sqrt(2/3) d, sqrt(3)/2 d) do not
  // divide the edges, so a box and its periodic image meet with a seam (use grid for periodic
  // domains).
  sdk::Placement place(const sdk::PlacementRequest& request) const override;
};

}  // namespace ejecta::plugins::placers
