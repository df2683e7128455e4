#include "grid_placer.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/log.hpp"
#include "placer_common.hpp"

namespace ejecta::plugins::placers {
namespace {

constexpr const char* kLabel = "placer.grid";
// A guard against a typo (nodes_across: 60000) turning into an out-of-memory crash: 1e9 nodes
// are 24 GB of positions alone.
constexpr double kMaxNodes = 1.0e9;

// The lattice is worked in doubled coordinates c = 2 x / d, which are integers: all even for
// the node-centred lattice (a node at the origin), all odd for the cell-centred one (the
// origin in the middle of a cell). Both are symmetric under c -> -c, so the trimmed sphere
// has its centre of mass at the origin exactly. A node is kept when |c|^2 <= q, with q an
// integer threshold: exact integer arithmetic, so membership never depends on round-off.
enum class Parity { even, odd };

std::int64_t isqrt(std::int64_t v) {
  if (v <= 0) return 0;
  auto r = static_cast<std::int64_t>(std::sqrt(static_cast<double>(v)));
  while (r * r > v) --r;
  while ((r + 1) * (r + 1) <= v) ++r;
  return r;
}

// Number of integers c of the given parity with c^2 <= r.
std::int64_t count_1d(std::int64_t r, Parity p) {
  if (r < 0) return 0;
  const std::int64_t m = isqrt(r);
  return p == Parity::even ? 2 * (m / 2) + 1 : 2 * ((m + 1) / 2);
}

// Largest integer of the given parity whose square is <= r (or -1 when there is none).
std::int64_t max_coordinate(std::int64_t r, Parity p) {
  std::int64_t m = isqrt(r);
  if ((m % 2 == 0) != (p == Parity::even)) --m;
  return m;
}

// Number of lattice nodes with |c|^2 <= q.
std::int64_t count_nodes(std::int64_t q, Parity p) {
  if (q < 0) return 0;
  const std::int64_t cmax = max_coordinate(q, p);
  std::int64_t total = 0;
  for (std::int64_t cx = -cmax; cx <= cmax; cx += 2) {
    const std::int64_t rx = q - cx * cx;
    const std::int64_t cymax = max_coordinate(rx, p);
    for (std::int64_t cy = -cymax; cy <= cymax; cy += 2) total += count_1d(rx - cy * cy, p);
  }
  return total;
}

struct Lattice {
  Parity parity = Parity::even;
  std::int64_t q = 0;    // keep |c|^2 <= q
  double s = 0.0;        // (2R/d)^2, with q <= s < (next norm above q)
  std::int64_t count = 0;
};

// The lattice of one parity whose node count is closest to `target`. Counts grow with the
// threshold q, so a bisection on q brackets the target; the spacing is then put in the middle
// of the interval of q (equivalently of d) that gives the chosen count, so no node sits on
// the surface.
Lattice closest_lattice(std::int64_t target, Parity p) {
  // count(q) ~ (pi/6) q^{3/2}: start above that and double until the target is bracketed.
  const double q_estimate = std::cbrt(6.0 * static_cast<double>(target) / sdk::constants::pi);
  auto hi = static_cast<std::int64_t>(2.0 * q_estimate * q_estimate) + 16;
  while (count_nodes(hi, p) < target) hi *= 2;
  std::int64_t lo = -1;  // count_nodes(lo) < target <= count_nodes(hi)
  while (hi - lo > 1) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (count_nodes(mid, p) >= target) hi = mid; else lo = mid;
  }
  Lattice best{p, hi, 0.0, count_nodes(hi, p)};
  const std::int64_t below = lo >= 0 ? count_nodes(lo, p) : 0;
  if (below > 0 && target - below < best.count - target) best = {p, lo, 0.0, below};

  // The plateau of q giving best.count: [first, next).
  std::int64_t first = best.q;
  while (first > 0 && count_nodes(first - 1, p) == best.count) --first;
  std::int64_t next = best.q + 1;
  while (count_nodes(next, p) == best.count) ++next;
  best.s = 0.5 * static_cast<double>(first + next);
  return best;
}

// A box: a cell-centred lattice, n_k nodes along edge k at -L_k/2 + (i + 1/2) L_k / n_k. Side
// by side, boxes tile space and wrap around periodic boundaries without a seam. The spacing
// is L_x / nodes_across (or (V / count)^{1/3}); each edge holds the whole number of nodes
// nearest to L_k / d, so an edge that is not a multiple of d gets a slightly different
// spacing along it (logged when over 1 %).
sdk::Placement place_box(const sdk::PlacementRequest& request) {
  const Eigen::Vector3d L = request.size;
  const double volume = L.prod();
  const double d = request.nodes_across > 0 ? L.x() / static_cast<double>(request.nodes_across)
                                            : std::cbrt(volume / static_cast<double>(request.count));
  std::int64_t n[3];
  double total = 1;
  for (int k = 0; k < 3; ++k) {
    n[k] = std::max<std::int64_t>(1, std::llround(L[k] / d));
    total *= static_cast<double>(n[k]);
  }
  if (total > kMaxNodes)
    throw sdk::InputError(std::string(kLabel) + ": the box would hold more than 1e9 nodes");
  for (int k = 0; k < 3; ++k) {
    const double dk = L[k] / static_cast<double>(n[k]);
    if (std::abs(dk / d - 1.0) > 0.01)
      sdk::log::warn(std::string(kLabel) + ": box edge " + std::to_string(k) + " (" + std::to_string(L[k]) +
                     " m) is not a multiple of the spacing " + std::to_string(d) + " m; its nodes are " +
                     std::to_string(dk) + " m apart");
  }
  sdk::Placement out;
  out.spacing = std::cbrt(volume / total);
  out.positions.reserve(static_cast<std::size_t>(total));
  auto coord = [&](int k, std::int64_t i) {
    return (static_cast<double>(2 * i + 1 - n[k]) * 0.5) * (L[k] / static_cast<double>(n[k]));
  };
  for (std::int64_t i = 0; i < n[0]; ++i)
    for (std::int64_t j = 0; j < n[1]; ++j)
      for (std::int64_t k = 0; k < n[2]; ++k) out.positions.emplace_back(coord(0, i), coord(1, j), coord(2, k));
  return out;
}

}  // namespace

sdk::ParameterSchema GridPlacer::schema() { return {}; }

sdk::Placement GridPlacer::place(const sdk::PlacementRequest& request) const {
  validate_request(request, kLabel);
  if (request.shape == sdk::BodyShape::box) return place_box(request);
  const double R = request.radius;

  Lattice lattice;
  if (request.nodes_across > 0) {
    const auto n = request.nodes_across;
    if (sdk::constants::pi / 6.0 * std::pow(static_cast<double>(n), 3) > kMaxNodes)
      throw sdk::InputError(std::string(kLabel) + ": nodes_across = " + std::to_string(n) +
                            " would place more than 1e9 nodes");
    // d = 2R/n; node k at (k - (n-1)/2) d, i.e. c = 2k - (n-1): odd c for even n.
    lattice.parity = n % 2 == 0 ? Parity::odd : Parity::even;
    lattice.q = n * n;  // |c|^2 <= n^2 is |x| <= R; by parity, |c|^2 == n^2 never happens
    lattice.s = static_cast<double>(n * n);
  } else {
    const auto N = request.count;
    if (static_cast<double>(N) > kMaxNodes)
      throw sdk::InputError(std::string(kLabel) + ": count = " + std::to_string(N) +
                            " is more than 1e9 nodes");
    // d0 = (4 pi R^3 / 3 / N)^{1/3}, one node per cell of the sphere's volume; the bisection
    // on the threshold refines it to the count closest to N.
    const double d0 = std::cbrt(4.0 * sdk::constants::pi * R * R * R / 3.0 / static_cast<double>(N));
    const Lattice even = closest_lattice(N, Parity::even);
    const Lattice odd = closest_lattice(N, Parity::odd);
    const auto miss = [N](const Lattice& l) { return std::llabs(l.count - N); };
    const auto drift = [R, d0](const Lattice& l) { return std::abs(2.0 * R / std::sqrt(l.s) - d0); };
    lattice = (miss(odd) < miss(even) || (miss(odd) == miss(even) && drift(odd) < drift(even)))
                  ? odd
                  : even;
  }

  const double d = 2.0 * R / std::sqrt(lattice.s);
  const double half = 0.5 * d;  // x = c d / 2
  sdk::Placement out;
  out.spacing = d;
  out.positions.reserve(static_cast<std::size_t>(count_nodes(lattice.q, lattice.parity)));
  const std::int64_t q = lattice.q;
  const Parity p = lattice.parity;
  const std::int64_t cmax = max_coordinate(q, p);
  for (std::int64_t cx = -cmax; cx <= cmax; cx += 2) {
    const std::int64_t rx = q - cx * cx;
    const std::int64_t cymax = max_coordinate(rx, p);
    for (std::int64_t cy = -cymax; cy <= cymax; cy += 2) {
      const std::int64_t czmax = max_coordinate(rx - cy * cy, p);
      for (std::int64_t cz = -czmax; cz <= czmax; cz += 2)
        out.positions.emplace_back(static_cast<double>(cx) * half, static_cast<double>(cy) * half,
                                   static_cast<double>(cz) * half);
    }
  }
  // The lattice is symmetric, so this only removes round-off; kept so that every placer in
  // this library hands back positions centred on their centre of mass.
  centre_on_mass(out.positions);
  return out;
}

}  // namespace ejecta::plugins::placers
