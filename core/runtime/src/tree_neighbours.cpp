// Neighbour lists from the octree (tree_neighbours.hpp).
#include "ejecta/sdk/tree_neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include <omp.h>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/simd_clones.hpp"

namespace ejecta::sdk {

namespace {

// Below this many targets the search runs on one thread (no fork and join for the handful of
// particles a sub-step of individual time steps may have active).
constexpr std::size_t kThreaded = 256;
// Candidates tested at a time, per leaf.
constexpr std::uint32_t kChunk = 64;

// The gap between [a0, a1] and [b0, b1] along one axis (0 when they overlap); along a periodic
// axis of length L the nearest of the images a + {-L, 0, L}.
template <bool Periodic>
inline double gap(double a0, double a1, double b0, double b1, bool periodic, double L) {
  double g = std::max({0.0, a0 - b1, b0 - a1});
  if constexpr (Periodic) {
    if (periodic) {
      g = std::min(g, std::max({0.0, a0 + L - b1, b0 - a1 - L}));
      g = std::min(g, std::max({0.0, a0 - L - b1, b0 - a1 + L}));
    }
  }
  return g;
}

// What one target's scan of its group's candidate leaves reads.
struct Scan {
  const Octree* tree;
  const double *tx, *ty, *tz, *rt, *reach;  // tree order; reach: per node (symmetric only)
  const Domain* domain;
  double L[3];
  bool per[3];
};

// The neighbours of the target at tree place p among the candidate leaves, written to `to` as
// tree places; returns how many. A leaf is skipped when its box lies beyond the radius from p.
template <bool Symmetric, bool Periodic>
inline __attribute__((always_inline)) std::size_t scan(const Scan& s, const std::uint32_t* cand, std::size_t ncand,
                                                       std::uint32_t p, std::uint32_t* to) {
  const Octree& tree = *s.tree;
  const double* __restrict tx = s.tx;
  const double* __restrict ty = s.ty;
  const double* __restrict tz = s.tz;
  const double* __restrict rt = s.rt;
  const double xp = tx[p], yp = ty[p], zp = tz[p], rp = rt[p];
  std::size_t found = 0;
  for (std::size_t a = 0; a < ncand; ++a) {
    const std::uint32_t c = cand[a];
    const double* blo = tree.box_lo(c);
    const double* bhi = tree.box_hi(c);
    const double gx = gap<Periodic>(blo[0], bhi[0], xp, xp, s.per[0], s.L[0]);
    const double gy = gap<Periodic>(blo[1], bhi[1], yp, yp, s.per[1], s.L[1]);
    const double gz = gap<Periodic>(blo[2], bhi[2], zp, zp, s.per[2], s.L[2]);
    double rc = rp;
    if constexpr (Symmetric) rc = std::max(rc, s.reach[c]);
    if (gx * gx + gy * gy + gz * gz >= rc * rc) continue;
    // In chunks: the separations and tests first, in a loop the compiler vectorises, then the
    // entries kept written out branch-free (the write always happens, the count advances only
    // for a neighbour).
    const std::uint32_t k1 = tree.first(c) + tree.count(c);
    for (std::uint32_t k0 = tree.first(c); k0 < k1; k0 += kChunk) {
      const std::uint32_t m = std::min<std::uint32_t>(kChunk, k1 - k0);
      std::int64_t keep[kChunk];
      for (std::uint32_t j = 0; j < m; ++j) {
        double dx = tx[k0 + j] - xp, dy = ty[k0 + j] - yp, dz = tz[k0 + j] - zp;
        if constexpr (Periodic) s.domain->nearest_image(dx, dy, dz);
        const double d2 = dx * dx + dy * dy + dz * dz;
        double r = rp;
        if constexpr (Symmetric) r = std::max(r, rt[k0 + j]);
        keep[j] = d2 < r * r;
      }
      if (p >= k0 && p < k0 + m) keep[p - k0] = 0;  // not itself
      for (std::uint32_t j = 0; j < m; ++j) {
        to[found] = k0 + j;
        found += static_cast<std::size_t>(keep[j]);
      }
    }
  }
  return found;
}

// scan() for the search's flavour, compiled for three x86-64 levels (EJECTA_SIMD_CLONES): the
// library is built for the baseline, where the distance tests run two at a time; the AVX-512
// clone tests eight. One indirect call per target.
EJECTA_SIMD_CLONES __attribute__((noinline)) std::size_t scan_target(bool symmetric, bool periodic, const Scan& s,
                                                                     const std::uint32_t* cand, std::size_t ncand,
                                                                     std::uint32_t p, std::uint32_t* to) {
  if (symmetric) return periodic ? scan<true, true>(s, cand, ncand, p, to) : scan<true, false>(s, cand, ncand, p, to);
  return periodic ? scan<false, true>(s, cand, ncand, p, to) : scan<false, false>(s, cand, ncand, p, to);
}

}  // namespace

void TreeNeighbours::Buffer::reserve_more(std::size_t extra) {
  if (size + extra <= capacity) return;
  const std::size_t grown = std::max(size + extra, 2 * capacity);
  std::unique_ptr<std::uint32_t[]> bigger(new std::uint32_t[grown]);
  std::copy(data.get(), data.get() + size, bigger.get());
  data = std::move(bigger);
  capacity = grown;
}

void TreeNeighbours::gather(const Octree& tree, std::span<const double> radius, std::span<const std::uint32_t> rows,
                            NeighbourList& out, const Domain& domain) {
  if (domain.any_periodic()) search<false, true>(tree, radius, rows, out, domain);
  else search<false, false>(tree, radius, rows, out, domain);
}

void TreeNeighbours::symmetric(const Octree& tree, std::span<const double> radius,
                               std::span<const std::uint32_t> rows, NeighbourList& out, const Domain& domain) {
  if (domain.any_periodic()) search<true, true>(tree, radius, rows, out, domain);
  else search<true, false>(tree, radius, rows, out, domain);
}

template <bool Symmetric, bool Periodic>
void TreeNeighbours::search(const Octree& tree, std::span<const double> radius, std::span<const std::uint32_t> rows,
                            NeighbourList& out, const Domain& domain) {
  const std::size_t n = tree.size();
  if (radius.size() != n)
    throw RuntimeError("TreeNeighbours: " + std::to_string(radius.size()) + " radii for a tree of " +
                       std::to_string(n) + " particles");
  const bool all = rows.empty();
  const std::size_t nrows = all ? n : rows.size();
  out.offset.assign(nrows + 1, 0);
  if (n == 0 || nrows == 0) {
    out.index.clear();
    return;
  }
  for (const std::uint32_t i : rows)
    if (i >= n) throw RuntimeError("TreeNeighbours: row " + std::to_string(i) + " of " + std::to_string(n) + " particles");

  const auto order = tree.order();
  const auto rank = tree.rank();
  const std::size_t nn = tree.nodes();
  const bool threaded = nrows >= kThreaded;

  // Radii in tree order, and per node the largest of them (leaves, then parents from their
  // children: children follow their parent, so a reverse sweep sees them first).
  rt_.resize(n);
  double widest = 0;
#pragma omp parallel for schedule(static) reduction(max : widest) if (n >= kThreaded)
  for (std::size_t k = 0; k < n; ++k) {
    rt_[k] = radius[order[k]];
    widest = std::max(widest, rt_[k]);
  }
  // Along a periodic axis a radius of half the box or more could reach two images of one
  // neighbour; the nearest-image separation would count it once and miss the other.
  for (int k = 0; k < 3; ++k)
    if (domain.periodic[k] && widest >= 0.5 * domain.length(k))
      throw RuntimeError("TreeNeighbours: a search radius of " + std::to_string(widest) +
                         " m reaches past half the periodic box along " + "xyz"[k] + " (" +
                         std::to_string(domain.length(k)) + " m)");
  if constexpr (Symmetric) {
    reach_.resize(nn);
    for (std::size_t nd = nn; nd-- > 0;) {
      double r = 0;
      if (tree.is_leaf(nd)) {
        for (std::uint32_t k = tree.first(nd), e = k + tree.count(nd); k < e; ++k) r = std::max(r, rt_[k]);
      } else {
        for (std::uint32_t ch = static_cast<std::uint32_t>(nd) + 1; ch < tree.next(nd); ch = tree.next(ch))
          r = std::max(r, reach_[ch]);
      }
      reach_[nd] = r;
    }
  }

  // Targets (tree places), bucketed by group; each keeps its row number.
  if (groups_build_ != tree.build_id() || groups_.empty()) {
    groups_ = tree.groups(kGroupSize);
    groups_build_ = tree.build_id();
  }
  targets_.clear();
  row_of_target_.clear();
  tfirst_.clear();
  if (all) {
    targets_.resize(n);
    row_of_target_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      targets_[k] = static_cast<std::uint32_t>(k);
      row_of_target_[k] = order[k];
    }
    for (const Octree::Group& g : groups_) tfirst_.push_back(g.first);
  } else {
    std::vector<std::uint64_t> placed(nrows);  // (place, row) packed, sorted by place
    for (std::size_t r = 0; r < nrows; ++r) placed[r] = (std::uint64_t{rank[rows[r]]} << 32) | r;
    std::sort(placed.begin(), placed.end());
    targets_.resize(nrows);
    row_of_target_.resize(nrows);
    std::size_t g = 0, last = groups_.size();  // the group of the previous target
    for (std::size_t t = 0; t < nrows; ++t) {
      const auto place = static_cast<std::uint32_t>(placed[t] >> 32);
      targets_[t] = place;
      row_of_target_[t] = static_cast<std::uint32_t>(placed[t] & 0xffffffffu);
      while (place >= groups_[g].first + groups_[g].count) ++g;
      if (g != last) tfirst_.push_back(static_cast<std::uint32_t>(t)), last = g;
    }
  }
  tfirst_.push_back(static_cast<std::uint32_t>(targets_.size()));
  const std::int64_t ngroups = static_cast<std::int64_t>(tfirst_.size()) - 1;

  const int max_threads = omp_get_max_threads();
  if (local_.size() < static_cast<std::size_t>(max_threads)) local_.resize(static_cast<std::size_t>(max_threads));
  if (cand_.size() < static_cast<std::size_t>(max_threads)) cand_.resize(static_cast<std::size_t>(max_threads));
  row_thread_.resize(nrows);
  row_begin_.resize(nrows);
  const double* tx = tree.x();
  const double* ty = tree.y();
  const double* tz = tree.z();
  const double* rt = rt_.data();
  const double* reach = Symmetric ? reach_.data() : nullptr;
  const double L[3] = {domain.length(0), domain.length(1), domain.length(2)};
  const bool per[3] = {domain.periodic[0], domain.periodic[1], domain.periodic[2]};
  const Scan scan_of{&tree, tx, ty, tz, rt, reach, &domain, {L[0], L[1], L[2]}, {per[0], per[1], per[2]}};

#pragma omp parallel if (threaded)
  {
    const int thread = omp_get_thread_num();
    auto& buf = local_[static_cast<std::size_t>(thread)];
    auto& cand = cand_[static_cast<std::size_t>(thread)];
    buf.size = 0;
#pragma omp for schedule(dynamic, 4)
    for (std::int64_t gi = 0; gi < ngroups; ++gi) {
      const std::uint32_t t0 = tfirst_[static_cast<std::size_t>(gi)], t1 = tfirst_[static_cast<std::size_t>(gi) + 1];
      // The targets' box and largest radius.
      double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
      double hi[3] = {-lo[0], -lo[1], -lo[2]};
      double rg = 0;
      for (std::uint32_t t = t0; t < t1; ++t) {
        const std::uint32_t p = targets_[t];
        lo[0] = std::min(lo[0], tx[p]), hi[0] = std::max(hi[0], tx[p]);
        lo[1] = std::min(lo[1], ty[p]), hi[1] = std::max(hi[1], ty[p]);
        lo[2] = std::min(lo[2], tz[p]), hi[2] = std::max(hi[2], tz[p]);
        rg = std::max(rg, rt[p]);
      }
      // The leaves within reach of the box: a node is skipped when its box is at least the
      // larger of the group's and (symmetric) its own largest radius away.
      cand.clear();
      for (std::size_t a = 0; a < nn;) {
        const double* blo = tree.box_lo(a);
        const double* bhi = tree.box_hi(a);
        const double gx = gap<Periodic>(blo[0], bhi[0], lo[0], hi[0], per[0], L[0]);
        const double gy = gap<Periodic>(blo[1], bhi[1], lo[1], hi[1], per[1], L[1]);
        const double gz = gap<Periodic>(blo[2], bhi[2], lo[2], hi[2], per[2], L[2]);
        double r = rg;
        if constexpr (Symmetric) r = std::max(r, reach[a]);
        if (gx * gx + gy * gy + gz * gz >= r * r) {
          a = tree.next(a);
        } else if (tree.is_leaf(a)) {
          cand.push_back(static_cast<std::uint32_t>(a));
          a = tree.next(a);
        } else {
          ++a;
        }
      }
      // Room for every candidate of every target: entries are written branch-free through a
      // pointer (the write always happens, the count advances only for a neighbour).
      std::size_t most = 0;
      for (const std::uint32_t c : cand) most += tree.count(c);
      for (std::uint32_t t = t0; t < t1; ++t) {
        const std::uint32_t p = targets_[t];
        const std::uint32_t row = row_of_target_[t];
        const std::size_t begin = buf.size;
        row_thread_[row] = static_cast<std::uint32_t>(thread);
        row_begin_[row] = static_cast<std::int64_t>(begin);
        if (!Symmetric && !(rt[p] > 0)) {
          out.offset[row + 1] = 0;
          continue;
        }
        buf.reserve_more(most);
        const std::size_t found =
            scan_target(Symmetric, Periodic, scan_of, cand.data(), cand.size(), p, buf.data.get() + begin);
        buf.size = begin + found;
        out.offset[row + 1] = static_cast<std::int64_t>(found);
      }
    }
  }
  std::partial_sum(out.offset.begin(), out.offset.end(), out.offset.begin());
  out.index.resize(static_cast<std::size_t>(out.offset.back()));  // not cleared first: no zero fill of what is kept
  // Into place, as store indices.
#pragma omp parallel for schedule(static) if (threaded)
  for (std::size_t row = 0; row < nrows; ++row) {
    const std::uint32_t* from = local_[row_thread_[row]].data.get() + row_begin_[row];
    std::uint32_t* to = out.index.data() + out.offset[row];
    const std::int64_t count = out.offset[row + 1] - out.offset[row];
    for (std::int64_t s = 0; s < count; ++s) to[s] = order[from[s]];
  }
}

}  // namespace ejecta::sdk
