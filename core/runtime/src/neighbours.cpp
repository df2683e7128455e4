#include "ejecta/sdk/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <omp.h>

#include "ejecta/sdk/error.hpp"
#include "morton.hpp"

namespace ejecta::sdk {

namespace {

struct Box {
  double lo[3], hi[3];
};

Box bounding_box(ConstVec3Span x) {
  Box b{{0, 0, 0}, {0, 0, 0}};
  if (x.n == 0) return b;
  const double* c[3] = {x.x, x.y, x.z};
  for (int k = 0; k < 3; ++k) {
    double lo = c[k][0], hi = c[k][0];
#pragma omp parallel for reduction(min : lo) reduction(max : hi) schedule(static)
    for (std::size_t i = 0; i < x.n; ++i) {
      lo = std::min(lo, c[k][i]);
      hi = std::max(hi, c[k][i]);
    }
    b.lo[k] = lo;
    b.hi[k] = hi;
  }
  return b;
}

using core::morton::spread3;

// Rows 0 .. rows - 1 of `out`, filled in parallel: each thread takes a contiguous block of rows
// and appends their entries to a buffer of its own (kept between calls in `local`: reallocating,
// and page-faulting, ~n x 64 entries per query cost a quarter of the search time); the blocks
// are then copied into place in row order, so the lists are the same for any thread count.
// row(k, buf) appends row k's entries to buf.
template <class Row>
void fill_rows(std::size_t rows, std::vector<std::vector<std::uint32_t>>& local, NeighbourList& out, bool threaded,
               const Row& row) {
  const int max_threads = omp_get_max_threads();
  if (local.size() < static_cast<std::size_t>(max_threads)) local.resize(static_cast<std::size_t>(max_threads));
  std::vector<std::size_t> block(static_cast<std::size_t>(max_threads) + 1, rows);
  out.offset.assign(rows + 1, 0);
  int used = 1;
#pragma omp parallel if (threaded)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single
    used = nt;
    const std::size_t lo = rows * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
    const std::size_t hi = rows * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
    block[static_cast<std::size_t>(t)] = lo;
    auto& buf = local[static_cast<std::size_t>(t)];
    buf.clear();
    for (std::size_t k = lo; k < hi; ++k) {
      const std::size_t first = buf.size();
      row(k, buf);
      out.offset[k + 1] = static_cast<std::int64_t>(buf.size() - first);
    }
  }
  block[static_cast<std::size_t>(used)] = rows;
  std::partial_sum(out.offset.begin(), out.offset.end(), out.offset.begin());
  out.index.resize(static_cast<std::size_t>(out.offset.back()));
#pragma omp parallel for schedule(static, 1) if (threaded)
  for (int t = 0; t < used; ++t)
    std::copy(local[static_cast<std::size_t>(t)].begin(), local[static_cast<std::size_t>(t)].end(),
              out.index.begin() + out.offset[block[static_cast<std::size_t>(t)]]);
}

}  // namespace

void NeighbourSearch::build(ConstVec3Span x, double cell_size, const Domain& domain) {
  if (!(cell_size > 0) || !std::isfinite(cell_size))
    throw RuntimeError("NeighbourSearch::build: cell size must be positive and finite, got " +
                       std::to_string(cell_size));
  if (x.n > std::numeric_limits<std::uint32_t>::max())
    throw RuntimeError("NeighbourSearch: more than 2^32 particles in one process");
  n_ = x.n;
  domain_ = domain;
  Box b = bounding_box(x);
  for (int k = 0; k < 3; ++k)
    if (domain.periodic[k]) b.lo[k] = domain.lower[k], b.hi[k] = domain.upper[k];
  // Enlarge the cells until there are at most ~4 cells per particle (scattered particles, such
  // as escaping ejecta, would otherwise ask for an enormous, almost empty grid).
  cell_ = cell_size;
  const double max_cells = std::max<double>(64.0, 4.0 * static_cast<double>(n_));
  for (;;) {
    double total = 1;
    for (int k = 0; k < 3; ++k) total *= std::floor((b.hi[k] - b.lo[k]) / cell_) + 1;
    if (total <= max_cells) break;
    cell_ *= 1.25;
  }
  for (int k = 0; k < 3; ++k) {
    origin_[k] = b.lo[k];
    if (domain.periodic[k]) {
      // Whole cells tile the periodic length: as many as fit, each at least cell_ wide.
      const double L = domain.length(k);
      dims_[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(L / cell_)));
      width_[k] = L / static_cast<double>(dims_[k]);
    } else {
      dims_[k] = static_cast<std::int64_t>(std::floor((b.hi[k] - b.lo[k]) / cell_)) + 1;
      width_[k] = cell_;
    }
  }
  const std::size_t ncell = cells();
  // Scratch kept between builds: a build per step (per sub-step with individual time steps)
  // would otherwise page in fresh arrays every time.
  std::vector<std::uint32_t>& cell_of = cell_of_;
  cell_of.resize(n_);
  const double* c[3] = {x.x, x.y, x.z};
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n_; ++i) {
    std::int64_t idx[3];
    for (int k = 0; k < 3; ++k)
      idx[k] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((c[k][i] - origin_[k]) / width_[k])), 0,
                                        dims_[k] - 1);
    cell_of[i] = static_cast<std::uint32_t>(idx[0] + dims_[0] * (idx[1] + dims_[1] * idx[2]));
  }
  // Counting sort by cell: stable, so particles keep their store order inside a cell.
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n_; ++i) ++cell_start_[cell_of[i] + 1];
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  sorted_.resize(n_);
  std::vector<std::int64_t>& fill = fill_;
  fill.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n_; ++i) sorted_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  sx_.resize(n_), sy_.resize(n_), sz_.resize(n_), rank_.resize(n_);
#pragma omp parallel for schedule(static)
  for (std::size_t s = 0; s < n_; ++s) {
    const std::uint32_t i = sorted_[s];
    sx_[s] = x.x[i], sy_[s] = x.y[i], sz_[s] = x.z[i];
    rank_[i] = static_cast<std::uint32_t>(s);
  }
}

void NeighbourSearch::query(ConstVec3Span x, std::span<const double> radius, NeighbourList& out) const {
  if (x.n != n_ || radius.size() != n_)
    throw RuntimeError("NeighbourSearch: query over " + std::to_string(x.n) + " particles and " +
                       std::to_string(radius.size()) + " radii, but the grid was built for " + std::to_string(n_));
  double rmax = 0;
  for (double r : radius) rmax = std::max(rmax, r);
  for (int k = 0; k < 3; ++k)
    if (domain_.periodic[k] && !(2.0 * rmax < domain_.length(k)))
      throw RuntimeError(std::string("neighbour search: a search radius of ") + std::to_string(rmax) +
                         " m reaches past half the periodic box along " + "xyz"[k] + " (" +
                         std::to_string(domain_.length(k)) +
                         " m): a particle would meet two images of one neighbour; enlarge the box or lower h_max");
  out.offset.assign(n_ + 1, 0);
  if (domain_.any_periodic()) scan<true>(radius, out);
  else scan<false>(radius, out);
}

// One pass, one row per particle (fill_rows: the same lists for any thread count). Candidates
// are read from the coordinates copied in cell order at build time (contiguous within a cell),
// not through the particle index.
template <bool Periodic>
void NeighbourSearch::scan(std::span<const double> radius, NeighbourList& out) const {
  fill_rows(n_, local_, out, true, [&](std::size_t i, std::vector<std::uint32_t>& buf) {
      const std::size_t first = buf.size();
      const double reach = radius[i];
      if (reach > 0) {  // a zero radius gathers nothing (particles left out of a query)
        const double xi = sx_[rank_[i]], yi = sy_[rank_[i]], zi = sz_[rank_[i]];
        const double reach2 = reach * reach;
        // Per axis: open (clamped to the grid), wrapped (a visited cell's image is known from
        // its unwrapped index, so the shift is added per cell), or spanned whole (a periodic
        // axis with fewer cells than the search needs: every cell once, and the nearest image
        // taken per candidate). Not a clamp in the last case: a range such as [-1, 0] over 2
        // cells must still visit cell 1, the image of -1.
        enum Mode { open, wrapped, whole };
        std::int64_t lo[3], hi[3];
        Mode mode[3];
        const double p[3] = {xi, yi, zi};
        for (int k = 0; k < 3; ++k) {
          lo[k] = static_cast<std::int64_t>(std::floor((p[k] - reach - origin_[k]) / width_[k]));
          hi[k] = static_cast<std::int64_t>(std::floor((p[k] + reach - origin_[k]) / width_[k]));
          if (!domain_.periodic[k]) {
            mode[k] = open;
            lo[k] = std::max<std::int64_t>(0, lo[k]);
            hi[k] = std::min<std::int64_t>(dims_[k] - 1, hi[k]);
          } else if (hi[k] - lo[k] + 1 >= dims_[k]) {
            mode[k] = whole;
            lo[k] = 0;
            hi[k] = dims_[k] - 1;
          } else {
            mode[k] = wrapped;
          }
        }
        // Cell index along axis k of unwrapped index c, and the shift that brings its
        // particles next to particle i.
        auto cell_of_axis = [&](std::int64_t c, int k, double& shift) {
          shift = 0;
          if (mode[k] != wrapped) return c;
          const std::int64_t w = ((c % dims_[k]) + dims_[k]) % dims_[k];
          shift = static_cast<double>((c - w) / dims_[k]) * domain_.length(k);
          return w;
        };
        const bool any_whole = Periodic && (mode[0] == whole || mode[1] == whole || mode[2] == whole);
        for (std::int64_t oz = lo[2]; oz <= hi[2]; ++oz) {
          double shz;
          const std::int64_t cz = cell_of_axis(oz, 2, shz);
          for (std::int64_t oy = lo[1]; oy <= hi[1]; ++oy) {
            double shy;
            const std::int64_t row = dims_[0] * (cell_of_axis(oy, 1, shy) + dims_[1] * cz);
            const double ry = yi - shy, rz = zi - shz;
            for (std::int64_t ox = lo[0]; ox <= hi[0]; ++ox) {
              double shx;
              const std::int64_t cell = cell_of_axis(ox, 0, shx) + row;
              const double rx = xi - shx;
              const std::int64_t e = cell_start_[cell + 1];
              if (any_whole) {
                for (std::int64_t s = cell_start_[cell]; s < e; ++s) {
                  double dx = sx_[s] - rx, dy = sy_[s] - ry, dz = sz_[s] - rz;
                  if (mode[0] == whole) dx = domain_.nearest(dx, 0);
                  if (mode[1] == whole) dy = domain_.nearest(dy, 1);
                  if (mode[2] == whole) dz = domain_.nearest(dz, 2);
                  if (dx * dx + dy * dy + dz * dz < reach2 && sorted_[s] != i) buf.push_back(sorted_[s]);
                }
              } else {
                for (std::int64_t s = cell_start_[cell]; s < e; ++s) {
                  const double dx = sx_[s] - rx, dy = sy_[s] - ry, dz = sz_[s] - rz;
                  if (dx * dx + dy * dy + dz * dz < reach2 && sorted_[s] != i) buf.push_back(sorted_[s]);
                }
              }
            }
          }
        }
        std::sort(buf.begin() + static_cast<std::ptrdiff_t>(first), buf.end());
      }
  });
}

void NeighbourSearch::gather(ConstVec3Span x, std::span<const double> radius, NeighbourList& out) const {
  query(x, radius, out);
}

// The symmetric list is the gather list united with its transpose: j is i's neighbour when
// |x_i - x_j| < radius[i] (gathered) or < radius[j] (i is in j's gather list). Cells need not
// be as wide as the largest radius, so a few large smoothing lengths do not slow everyone down.
void NeighbourSearch::symmetric(ConstVec3Span x, std::span<const double> radius, NeighbourList& out) const {
  // (search_rows over every particle gives the same lists, 5 % faster with cells of one search
  // radius, but 1.5x slower with the half-radius cells hydro.sph uses: its per-cell tests cost
  // more than the gather's plain loops over ~125 cells per row.)
  NeighbourList& g = gathered_;  // buffers kept between calls
  query(x, radius, g);
  const std::size_t n = g.size();
  // Transpose: row j lists every i that gathered j, ascending because i runs ascending.
  std::vector<std::int64_t>& t_offset = t_offset_;
  t_offset.assign(n + 1, 0);
  for (std::uint32_t j : g.index) ++t_offset[j + 1];
  std::partial_sum(t_offset.begin(), t_offset.end(), t_offset.begin());
  std::vector<std::uint32_t>& t_index = t_index_;
  t_index.resize(g.index.size());
  {
    std::vector<std::int64_t>& fill = fill_;
    fill.assign(t_offset.begin(), t_offset.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::int64_t s = g.offset[i]; s < g.offset[i + 1]; ++s) t_index[fill[g.index[s]]++] = static_cast<std::uint32_t>(i);
  }
  // Union of two ascending rows, counted then filled (a fixed order for any thread count).
  out.offset.assign(n + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t *a = g.index.data() + g.offset[i], *ae = g.index.data() + g.offset[i + 1];
      const std::uint32_t *b = t_index.data() + t_offset[i], *be = t_index.data() + t_offset[i + 1];
      std::uint32_t* dst = pass == 1 ? out.index.data() + out.offset[i] : nullptr;
      std::int64_t count = 0;
      while (a != ae || b != be) {
        std::uint32_t v;
        if (b == be || (a != ae && *a < *b)) v = *a++;
        else if (a == ae || *b < *a) v = *b++;
        else v = *a++, ++b;
        if (dst) dst[count] = v;
        ++count;
      }
      if (!dst) out.offset[i + 1] = count;
    }
    if (pass == 0) {
      std::partial_sum(out.offset.begin(), out.offset.end(), out.offset.begin());
      out.index.resize(static_cast<std::size_t>(out.offset.back()));
    }
  }
}

void NeighbourSearch::symmetric(ConstVec3Span x, std::span<const double> radius,
                                std::span<const std::uint32_t> rows, NeighbourList& out) const {
  const std::size_t nr = rows.size();
  // A periodic box: the full lists, then the rows copied out.
  if (domain_.any_periodic()) {
    symmetric(x, radius, all_);
    out.offset.assign(nr + 1, 0);
    for (std::size_t k = 0; k < nr; ++k) out.offset[k + 1] = out.offset[k] + all_.offset[rows[k] + 1] - all_.offset[rows[k]];
    out.index.resize(static_cast<std::size_t>(out.offset.back()));
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < nr; ++k)
      std::copy(all_.index.begin() + all_.offset[rows[k]], all_.index.begin() + all_.offset[rows[k] + 1],
                out.index.begin() + out.offset[k]);
    return;
  }
  search_rows(x, radius, rows.data(), nr, out);
}

// Open space: each row searched directly for every j with |x_i - x_j| < max(r_i, r_j), out to
// the largest radius anywhere, skipping blocks of cells (then cells) that neither r_i nor any
// radius inside them can bridge. One pass, no transpose and no merge.
void NeighbourSearch::search_rows(ConstVec3Span x, std::span<const double> radius, const std::uint32_t* rows,
                                  std::size_t nr, NeighbourList& out) const {
  if (x.n != n_ || radius.size() != n_)
    throw RuntimeError("NeighbourSearch: query over " + std::to_string(x.n) + " particles and " +
                       std::to_string(radius.size()) + " radii, but the grid was built for " + std::to_string(n_));
  // Per cell, the largest radius of its particles, and per block of 4 x 4 x 4 cells the largest
  // of those: a row looks as far as the largest radius anywhere, but skips whole blocks (then
  // cells) that neither its own radius nor any radius inside them can bridge.
  constexpr std::int64_t B = 4;
  const std::size_t ncell = cells();
  cell_reach_.assign(ncell, 0.0);
  const std::int64_t bd[3] = {(dims_[0] + B - 1) / B, (dims_[1] + B - 1) / B, (dims_[2] + B - 1) / B};
  block_reach_.assign(static_cast<std::size_t>(bd[0] * bd[1] * bd[2]), 0.0);
  double rmax = 0;
  for (std::int64_t cz = 0; cz < dims_[2]; ++cz)
    for (std::int64_t cy = 0; cy < dims_[1]; ++cy)
      for (std::int64_t cx = 0; cx < dims_[0]; ++cx) {
        const auto c = static_cast<std::size_t>(cx + dims_[0] * (cy + dims_[1] * cz));
        double r = 0;
        for (std::int64_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s)
          r = std::max(r, radius[sorted_[static_cast<std::size_t>(s)]]);
        cell_reach_[c] = r;
        double& b = block_reach_[static_cast<std::size_t>(cx / B + bd[0] * (cy / B + bd[1] * (cz / B)))];
        b = std::max(b, r);
        rmax = std::max(rmax, r);
      }
  fill_rows(nr, local_, out, nr >= 256, [&](std::size_t k, std::vector<std::uint32_t>& buf) {  // few rows: one thread
      const std::uint32_t i = rows ? rows[k] : static_cast<std::uint32_t>(k);
      const std::size_t first = buf.size();
      const double ri = radius[i], reach = std::max(ri, rmax);
      const double p[3] = {x.x[i], x.y[i], x.z[i]};
      std::int64_t lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((p[a] - reach - origin_[a]) / width_[a])));
        hi[a] = std::min<std::int64_t>(dims_[a] - 1,
                                       static_cast<std::int64_t>(std::floor((p[a] + reach - origin_[a]) / width_[a])));
      }
      // Distance along axis a from the row's particle to the slab of cells c0 .. c1 (0 inside).
      auto gap = [&](std::int64_t c0, std::int64_t c1, int a) {
        const double l = origin_[a] + static_cast<double>(c0) * width_[a];
        const double u = origin_[a] + static_cast<double>(c1 + 1) * width_[a];
        return std::max({0.0, l - p[a], p[a] - u});
      };
      for (std::int64_t bz = lo[2] / B; bz <= hi[2] / B; ++bz)
        for (std::int64_t by = lo[1] / B; by <= hi[1] / B; ++by)
          for (std::int64_t bx = lo[0] / B; bx <= hi[0] / B; ++bx) {
            const std::int64_t c0[3] = {std::max(lo[0], bx * B), std::max(lo[1], by * B), std::max(lo[2], bz * B)};
            const std::int64_t c1[3] = {std::min(hi[0], bx * B + B - 1), std::min(hi[1], by * B + B - 1),
                                        std::min(hi[2], bz * B + B - 1)};
            const double gb[3] = {gap(c0[0], c1[0], 0), gap(c0[1], c1[1], 1), gap(c0[2], c1[2], 2)};
            const double rb = std::max(ri, block_reach_[static_cast<std::size_t>(bx + bd[0] * (by + bd[1] * bz))]);
            if (gb[0] * gb[0] + gb[1] * gb[1] + gb[2] * gb[2] >= rb * rb) continue;  // nothing here can be a neighbour
            for (std::int64_t oz = c0[2]; oz <= c1[2]; ++oz) {
              const double gz = gap(oz, oz, 2);
              for (std::int64_t oy = c0[1]; oy <= c1[1]; ++oy) {
                const double gy = gap(oy, oy, 1), gyz = gy * gy + gz * gz;
                const std::int64_t row = dims_[0] * (oy + dims_[1] * oz);
                for (std::int64_t ox = c0[0]; ox <= c1[0]; ++ox) {
                  const std::int64_t cell = ox + row;
                  const double gx = gap(ox, ox, 0), r = std::max(ri, cell_reach_[static_cast<std::size_t>(cell)]);
                  if (gx * gx + gyz >= r * r) continue;
                  for (std::int64_t s = cell_start_[cell]; s < cell_start_[cell + 1]; ++s) {
                    const std::uint32_t j = sorted_[static_cast<std::size_t>(s)];
                    const double dx = sx_[s] - p[0], dy = sy_[s] - p[1], dz = sz_[s] - p[2];
                    const double rr = std::max(ri, radius[j]);
                    if (dx * dx + dy * dy + dz * dz < rr * rr && j != i) buf.push_back(j);
                  }
                }
              }
            }
          }
      std::sort(buf.begin() + static_cast<std::ptrdiff_t>(first), buf.end());
  });
}

std::vector<std::uint64_t> morton_keys(ConstVec3Span x) {
  const Box b = bounding_box(x);
  double scale[3];
  for (int k = 0; k < 3; ++k) {
    const double w = b.hi[k] - b.lo[k];
    scale[k] = w > 0 ? (double((1u << 21) - 1)) / w : 0.0;
  }
  std::vector<std::uint64_t> keys(x.n);
  const double* c[3] = {x.x, x.y, x.z};
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < x.n; ++i) {
    std::uint64_t key = 0;
    for (int k = 0; k < 3; ++k) key |= spread3(static_cast<std::uint64_t>((c[k][i] - b.lo[k]) * scale[k])) << k;
    keys[i] = key;
  }
  return keys;
}

std::vector<std::size_t> morton_order(ConstVec3Span x) {
  const auto keys = morton_keys(x);
  std::vector<std::size_t> order(x.n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  return order;
}

}  // namespace ejecta::sdk
