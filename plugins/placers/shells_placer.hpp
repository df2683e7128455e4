#pragma once
// placer.shells: concentric spherical shells of near-equal spacing (the seed's method (b),
// section A: "on spherical shells"), each shell a golden-spiral point set turned by its own
// random rotation so that the shells' spirals do not line up.
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/placer.hpp"

namespace ejecta::plugins::placers {

struct ShellsOptions {
  bool rotate = true;
};

class ShellsPlacer final : public sdk::Placer {
 public:
  static constexpr const char* name = "shells";
  static const sdk::Declarations<ShellsOptions>& declarations();

  ShellsPlacer() = default;
  explicit ShellsPlacer(const sdk::Parameters& parameters);

  // Spacing: nodes_across = n: d = 2R/n; count = N: d = R (4 pi / 3 / N)^{1/3}, one node per
  // d^3 of volume.
  //
  // Shells, from the outside in: shell k (k = 0, 1, ...) at radius R - (k + 1/2) d stands for
  // the layer of thickness d between R - k d and R - (k + 1) d, so the outermost shell is half a
  // spacing inside the surface (like the lattices' outer nodes) and the shells are d apart.
  // With R/d = K + f (K whole shells, 0 <= f < 1), the ball of radius f d left at the centre
  // gets the nodes its volume is worth (0 to 4): none, one node at the centre, or 2 to 4 nodes
  // (a pair, a triangle, a tetrahedron) at radius f d / 2. For an even n, f = 0 and the shells
  // sit at (j + 1/2) d; for an odd n, f = 1/2: one node at the centre and shells at j d.
  //
  // Node counts: the nodes inside radius r are worth C(r) = V(r) / d^3; a layer gets
  // round(C(outer)) - round(C(inner)) nodes (about 4 pi r^2 / d^2 + pi/3), so the rounding
  // never accumulates and the total is round(4 pi R^3 / 3 / d^3): exactly N for count = N,
  // round(pi n^3 / 6) for nodes_across = n (60 across: 113,097 nodes). A shell holds its nodes
  // on a golden spiral (z_i = 1 - (2i + 1)/n_k, azimuth i times the golden angle; Swinbank &
  // Purser 2006, QJRMS 132, 1769), or the regular pair, triangle or tetrahedron for 2 to 4.
  //
  // rotate (default true): each shell (and the central group) is turned by its own uniformly
  // random rotation (a random unit quaternion, Shoemake 1992, Graphics Gems III), drawn in
  // order from the centre out from std::mt19937_64 seeded with request.seed, so the same seed
  // gives the same nodes. rotate: false leaves every spiral with its pole on +z (aligned
  // shells, for comparisons). The centre of mass is then put at the origin: a spiral's own
  // centroid is off its centre by ~1e-4 of its radius, so the shells end up concentric about
  // the origin to within ~1e-3 d (~1e-5 d at 60 across). Placement::spacing = d.
  //
  // Box bodies are refused: shells fill spheres.
  sdk::Placement place(const sdk::PlacementRequest& request) const override;

 private:
  bool rotate_ = true;
};

}  // namespace ejecta::plugins::placers
