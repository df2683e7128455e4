#include "hcp_placer.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "placer_common.hpp"

namespace ejecta::plugins::placers {
namespace {

constexpr const char* kLabel = "placer.hcp";
// A guard against a typo (nodes_across: 60000) turning into an out-of-memory crash: 1e9 nodes
// are 24 GB of positions alone.
constexpr double kMaxNodes = 1.0e9;

// Lattice coordinates. A node sits at x = a d/2, y = b d/(2 sqrt 3), z = m d/sqrt 6 for
// integers (a, b, m), so that
//     Q = 12 |x|^2 / d^2 = 3 a^2 + b^2 + 2 m^2
// is an integer: membership of the sphere is decided in exact integer arithmetic, never by
// round-off, so the trimmed set keeps every symmetry of the lattice about its origin.
// Layers are the planes of one m (h = sqrt(2/3) d apart: two steps of m). In a layer the
// nodes form a triangular lattice of spacing d: b = t (mod 3) and a = (b - t)/3 + t + p (mod 2),
// where the offset t (in thirds of a1 + a2, a1 = (d, 0, 0), a2 = (d/2, sqrt(3) d/2, 0)) and
// the shift p (half of a1) place the layer relative to the origin. HCP stacking ABAB: the two
// kinds of layer alternate and differ in t by one third (B above the triangle centroids of A),
// every second layer repeats (the 2 neighbours at sqrt(8/3) d that FCC lacks).
struct Origin {
  int m_parity;            // layers at even or odd m
  std::array<int, 2> t;    // t of the layers with (m - m_parity)/2 even, odd
  int p;                   // 0 or 1
};

// The origins, named by their Wyckoff positions in P6_3/mmc. The first two are centres of
// inversion (an octahedral hole, midway between layers, and the midpoint of two neighbouring
// holes); the other three lie in a layer on a 3-fold axis with a mirror through the layer (a
// node; the points of the layer above a B node and above an octahedral hole). Each is
// symmetric enough that the centre of mass of the trimmed sphere is the origin.
constexpr std::array<Origin, 5> kOrigins{{
    {1, {2, 1}, 0},  // 2a: octahedral hole (nodes_across and boxes use this one)
    {1, {2, 1}, 1},  // 6g: midpoint of two octahedral holes
    {0, {0, 1}, 0},  // 2c: a node
    {0, {2, 0}, 0},  // 2d: in a layer, above and below a node of the next layers
    {0, {1, 2}, 0},  // 2b: in a layer, on an octahedral channel
}};

std::int64_t isqrt(std::int64_t v) {
  if (v <= 0) return 0;
  auto r = static_cast<std::int64_t>(std::sqrt(static_cast<double>(v)));
  while (r * r > v) --r;
  while ((r + 1) * (r + 1) <= v) ++r;
  return r;
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}
int mod(std::int64_t a, int b) { return static_cast<int>(((a % b) + b) % b); }

// The largest integer c = parity (mod 2) with c <= limit (limit >= 0; -1 when there is none),
// and how many of that parity have |c| <= limit.
std::int64_t largest_of_parity(std::int64_t limit, int parity) {
  return mod(limit, 2) == parity ? limit : limit - 1;
}
std::int64_t count_of_parity(std::int64_t limit, int parity) {
  if (limit < 0) return 0;
  return largest_of_parity(limit, parity) + 1;  // -c, -c + 2, ..., c: c + 1 of them (0 if c = -1)
}

// The layer at m: (t, p).
std::pair<int, int> layer(const Origin& o, std::int64_t m) {
  const std::int64_t k = floor_div(m - o.m_parity, 2);
  return {o.t[static_cast<std::size_t>(mod(k, 2))], o.p};
}

// Walks the rows of the lattice inside a region and hands each row to `row(m, b, parity,
// a_limit)` (the row's nodes are the a = parity (mod 2) with |a| <= a_limit). The region is
// given by the largest |m| and, per layer, by the rows it holds: `rows(m)` returns the
// largest |b|, and `a_limit(m, b)` the largest |a| (negative: none).
template <class Rows, class ALimit, class Row>
void for_each_row(const Origin& o, std::int64_t m_limit, Rows rows, ALimit a_limit, Row row) {
  const std::int64_t m_max = largest_of_parity(m_limit, o.m_parity);
  for (std::int64_t m = -m_max; m <= m_max; m += 2) {
    const auto [t, p] = layer(o, m);
    const std::int64_t b_max = rows(m);
    if (b_max < 0) continue;
    // The first b >= -b_max with b = t (mod 3).
    const std::int64_t b0 = -b_max + mod(t + b_max, 3);
    for (std::int64_t b = b0; b <= b_max; b += 3) {
      const std::int64_t lim = a_limit(m, b);
      if (lim < 0) continue;
      const int parity = mod((b - t) / 3 + t + p, 2);
      row(m, b, parity, lim);
    }
  }
}

// Sphere: the nodes with Q <= q.
template <class Row>
void for_each_row_in_sphere(const Origin& o, std::int64_t q, Row row) {
  if (q < 0) return;
  for_each_row(
      o, isqrt(q / 2), [q](std::int64_t m) { return isqrt(q - 2 * m * m); },
      [q](std::int64_t m, std::int64_t b) {
        const std::int64_t r = q - 2 * m * m - b * b;
        return r < 0 ? std::int64_t{-1} : isqrt(r / 3);  // 3 a^2 <= r  <=>  a^2 <= floor(r/3)
      },
      row);
}

std::int64_t count_in_sphere(std::int64_t q, const Origin& o) {
  std::int64_t total = 0;
  for_each_row_in_sphere(o, q, [&](std::int64_t, std::int64_t, int parity, std::int64_t lim) {
    total += count_of_parity(lim, parity);
  });
  return total;
}

struct Lattice {
  const Origin* origin = &kOrigins[0];
  std::int64_t q = 0;      // keep Q <= q
  double s = 0.0;          // 12 R^2 / d^2, with q <= s < (the next norm above q)
  std::int64_t count = 0;
};

// The lattice about origin o whose node count is closest to `target`. Counts grow with the
// threshold q, so a bisection on q brackets the target; s (equivalently d) is then put in the
// middle of the interval that gives the chosen count, so that no node sits on the surface.
Lattice closest_lattice(std::int64_t target, const Origin& o) {
  // count(q) ~ sqrt(2) (4 pi / 3) (q / 12)^{3/2}: start above that, double until bracketed.
  const double q_estimate =
      12.0 * std::pow(3.0 * static_cast<double>(target) / (4.0 * sdk::constants::pi * std::sqrt(2.0)), 2.0 / 3.0);
  auto hi = static_cast<std::int64_t>(2.0 * q_estimate) + 64;
  while (count_in_sphere(hi, o) < target) hi *= 2;
  std::int64_t lo = -1;  // count(lo) < target <= count(hi)
  while (hi - lo > 1) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (count_in_sphere(mid, o) >= target) hi = mid; else lo = mid;
  }
  Lattice best{&o, hi, 0.0, count_in_sphere(hi, o)};
  const std::int64_t below = lo >= 0 ? count_in_sphere(lo, o) : 0;
  if (below > 0 && target - below < best.count - target) best = {&o, lo, 0.0, below};

  // The plateau of q giving best.count: [first, next), first being the largest norm present.
  std::int64_t first = best.q;
  while (first > 0 && count_in_sphere(first - 1, o) == best.count) --first;
  std::int64_t next = best.q + 1;
  while (count_in_sphere(next, o) == best.count) ++next;
  best.q = first;
  best.s = 0.5 * static_cast<double>(first + next);
  return best;
}

// Positions of the nodes of a set of rows, in walk order (m, then b, then a ascending).
struct Emitter {
  double ux, uy, uz;  // d/2, d/(2 sqrt 3), d/sqrt 6
  std::vector<Eigen::Vector3d>* out;
  void operator()(std::int64_t m, std::int64_t b, int parity, std::int64_t lim) const {
    const std::int64_t a_max = largest_of_parity(lim, parity);
    const double y = static_cast<double>(b) * uy, z = static_cast<double>(m) * uz;
    for (std::int64_t a = -a_max; a <= a_max; a += 2) out->emplace_back(static_cast<double>(a) * ux, y, z);
  }
};
Emitter emitter(double d, std::vector<Eigen::Vector3d>& out) {
  return {0.5 * d, d / (2.0 * std::sqrt(3.0)), d / std::sqrt(6.0), &out};
}

// Largest integer strictly below x (x >= 0), so that a node exactly on a face is left out.
std::int64_t below(double x) { return static_cast<std::int64_t>(std::ceil(x)) - 1; }

// Box: the nodes with |a| < A, |b| < B, |m| < M: x, y, z strictly inside the half edges
// (A = L_x / d, B = sqrt(3) L_y / d, M = sqrt(3/2) L_z / d).
struct BoxLimits {
  double A, B, M;
};
BoxLimits box_limits(const Eigen::Vector3d& L, double d) {
  return {L.x() / d, std::sqrt(3.0) * L.y() / d, std::sqrt(1.5) * L.z() / d};
}
template <class Row>
void for_each_row_in_box(const BoxLimits& lim, Row row) {
  const std::int64_t a_lim = below(lim.A), b_lim = below(lim.B), m_lim = below(lim.M);
  if (a_lim < 0 || b_lim < 0 || m_lim < 0) return;
  for_each_row(
      kOrigins[0], m_lim, [b_lim](std::int64_t) { return b_lim; },
      [a_lim](std::int64_t, std::int64_t) { return a_lim; }, row);
}
std::int64_t count_in_box(const BoxLimits& lim) {
  std::int64_t total = 0;
  for_each_row_in_box(lim, [&](std::int64_t, std::int64_t, int parity, std::int64_t l) {
    total += count_of_parity(l, parity);
  });
  return total;
}

// The spacing where count(d) (non-increasing in d) changes between d_in (count c) and d_out.
double transition(const std::function<std::int64_t(double)>& count, std::int64_t c, double d_in,
                  double d_out) {
  for (int i = 0; i < 200 && std::abs(d_out - d_in) > 1e-14 * d_in; ++i) {
    const double mid = 0.5 * (d_in + d_out);
    if (count(mid) == c) d_in = mid; else d_out = mid;
  }
  return d_in;
}

// count = N for a box: the count closest to N (bisection on d), then d in the middle of the
// range of spacings that give it.
double box_spacing_for_count(const Eigen::Vector3d& L, std::int64_t N) {
  const auto count = [&L](double d) { return count_in_box(box_limits(L, d)); };
  const double d0 = std::cbrt(std::sqrt(2.0) * L.prod() / static_cast<double>(N));
  double small = d0, big = d0;  // count(small) >= N > count(big)
  while (count(small) < N) small *= 0.8;
  while (count(big) >= N) big *= 1.25;
  for (int i = 0; i < 200 && big - small > 1e-14 * small; ++i) {
    const double mid = 0.5 * (small + big);
    if (count(mid) >= N) small = mid; else big = mid;
  }
  const std::int64_t c_ge = count(small), c_lt = count(big);
  if (c_lt > 0 && N - c_lt < c_ge - N) {
    double out = big;  // the far end of c_lt's range: a spacing with fewer nodes
    while (count(out) == c_lt) out *= 1.25;
    return 0.5 * (big + transition(count, c_lt, big, out));
  }
  double out = small;
  while (count(out) == c_ge) out *= 0.8;
  return 0.5 * (small + transition(count, c_ge, small, out));
}

sdk::Placement place_box(const sdk::PlacementRequest& request) {
  const Eigen::Vector3d L = request.size;
  const double volume = L.prod();
  const double estimate = request.nodes_across > 0
                              ? std::sqrt(2.0) * volume / std::pow(L.x() / static_cast<double>(request.nodes_across), 3)
                              : static_cast<double>(request.count);
  if (estimate > kMaxNodes)
    throw sdk::InputError(std::string(kLabel) + ": the box would hold more than 1e9 nodes");
  const double d = request.nodes_across > 0 ? L.x() / static_cast<double>(request.nodes_across)
                                            : box_spacing_for_count(L, request.count);
  BoxLimits lim = box_limits(L, d);
  if (request.nodes_across > 0) lim.A = static_cast<double>(request.nodes_across);  // exactly
  const std::int64_t n = count_in_box(lim);
  if (n == 0)
    throw sdk::InputError(std::string(kLabel) + ": the box (" + sdk::format_number(L.x()) + " x " +
                          sdk::format_number(L.y()) + " x " + sdk::format_number(L.z()) +
                          " m) holds no node at spacing " + sdk::format_number(d) +
                          " m (an edge of about one spacing or less)");
  sdk::Placement out;
  out.spacing = d;
  out.positions.reserve(static_cast<std::size_t>(n));
  for_each_row_in_box(lim, emitter(d, out.positions));
  // The box and the lattice are both symmetric under x -> -x about the box's centre (an
  // octahedral hole): this only removes round-off.
  centre_on_mass(out.positions);
  return out;
}

}  // namespace

sdk::ParameterSchema HcpPlacer::schema() { return {}; }

sdk::Placement HcpPlacer::place(const sdk::PlacementRequest& request) const {
  validate_request(request, kLabel);
  if (request.shape == sdk::BodyShape::box) return place_box(request);
  const double R = request.radius;

  Lattice lattice;
  if (request.nodes_across > 0) {
    const auto n = request.nodes_across;
    if (std::sqrt(2.0) * sdk::constants::pi / 6.0 * std::pow(static_cast<double>(n), 3) > kMaxNodes)
      throw sdk::InputError(std::string(kLabel) + ": nodes_across = " + std::to_string(n) +
                            " would place more than 1e9 nodes");
    // |x| <= R = n d / 2 is Q <= 3 n^2; about the octahedral hole Q = 2 (mod 4) while 3 n^2 is
    // 0 or 3 (mod 4), so no node is on the surface. One node across: the sphere of radius d/2
    // about a hole holds no node (the nearest are at d / sqrt(2)); it gets the one node at its
    // centre instead (the lattice about a node).
    lattice = {n == 1 ? &kOrigins[2] : &kOrigins[0], 3 * n * n, 3.0 * static_cast<double>(n * n), 0};
  } else {
    const auto N = request.count;
    if (static_cast<double>(N) > kMaxNodes)
      throw sdk::InputError(std::string(kLabel) + ": count = " + std::to_string(N) + " is more than 1e9 nodes");
    const double d0 = std::cbrt(std::sqrt(2.0) * 4.0 * sdk::constants::pi * R * R * R / 3.0 / static_cast<double>(N));
    const auto miss = [N](const Lattice& l) { return std::llabs(l.count - N); };
    const auto drift = [R, d0](const Lattice& l) { return std::abs(R * std::sqrt(12.0 / l.s) - d0); };
    bool first = true;
    for (const Origin& o : kOrigins) {
      const Lattice l = closest_lattice(N, o);
      if (first || miss(l) < miss(lattice) || (miss(l) == miss(lattice) && drift(l) < drift(lattice)))
        lattice = l;
      first = false;
    }
  }

  sdk::Placement out;
  // R^2 = s d^2 / 12; for nodes_across, d = 2R/n as such (not through s and a square root).
  out.spacing = request.nodes_across > 0 ? 2.0 * R / static_cast<double>(request.nodes_across)
                                         : R * std::sqrt(12.0 / lattice.s);
  out.positions.reserve(static_cast<std::size_t>(count_in_sphere(lattice.q, *lattice.origin)));
  for_each_row_in_sphere(*lattice.origin, lattice.q, emitter(out.spacing, out.positions));
  // The trimmed lattice is symmetric about its origin, so this only removes round-off; kept so
  // that every placer in this library hands back positions centred on their centre of mass.
  centre_on_mass(out.positions);
  return out;
}

}  // namespace ejecta::plugins::placers
