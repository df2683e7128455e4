#include "ejecta/sdk/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "ejecta/sdk/error.hpp"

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

// Spreads the low 21 bits of v so that two zero bits separate each.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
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
  std::vector<std::uint32_t> cell_of(n_);
  const double* c[3] = {x.x, x.y, x.z};
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n_; ++i) {
    std::int64_t idx[3];
    for (int k = 0; k < 3; ++k)
      idx[k] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((c[k][i] - origin_[k]) / width_[k])), 0,
                                        dims_[k] - 1);
    cell_of[i] = static_cast<std::uint32_t>(idx[0] + dims_[0] * (idx[1] + dims_[1] * idx[2]));
  }
  // Counting sort by cell: stable, so particles keep their (Morton) order inside a cell.
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n_; ++i) ++cell_start_[cell_of[i] + 1];
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  sorted_.resize(n_);
  std::vector<std::int64_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n_; ++i) sorted_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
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
  // Two passes (count, then fill) keep the lists in a fixed order whatever the thread count.
  for (int pass = 0; pass < 2; ++pass) {
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n_; ++i) {
      const double xi = x.x[i], yi = x.y[i], zi = x.z[i];
      const double reach = radius[i];
      if (!(reach > 0)) {  // a zero radius gathers nothing (particles left out of a query)
        if (pass == 0) out.offset[i + 1] = 0;
        continue;
      }
      std::int64_t lo[3], hi[3];
      bool wrap[3];
      const double p[3] = {xi, yi, zi};
      for (int k = 0; k < 3; ++k) {
        lo[k] = static_cast<std::int64_t>(std::floor((p[k] - reach - origin_[k]) / width_[k]));
        hi[k] = static_cast<std::int64_t>(std::floor((p[k] + reach - origin_[k]) / width_[k]));
        wrap[k] = false;
        if (!domain_.periodic[k]) {
          lo[k] = std::max<std::int64_t>(0, lo[k]);
          hi[k] = std::min<std::int64_t>(dims_[k] - 1, hi[k]);
        } else if (hi[k] - lo[k] + 1 >= dims_[k]) {
          // A periodic axis the search spans whole: every cell once, no wrapping. (Not a clamp of
          // [lo, hi]: a range such as [-1, 0] over 2 cells must still visit cell 1, the image of -1.)
          lo[k] = 0;
          hi[k] = dims_[k] - 1;
        } else {
          wrap[k] = true;  // fewer cells than the period: each visited once after wrapping
        }
      }
      auto cell_index = [&](std::int64_t c, int k) { return wrap[k] ? ((c % dims_[k]) + dims_[k]) % dims_[k] : c; };
      std::int64_t count = 0;
      std::uint32_t* dst = pass == 1 ? out.index.data() + out.offset[i] : nullptr;
      for (std::int64_t oz = lo[2]; oz <= hi[2]; ++oz)
        for (std::int64_t oy = lo[1]; oy <= hi[1]; ++oy)
          for (std::int64_t ox = lo[0]; ox <= hi[0]; ++ox) {
            const std::int64_t cell = cell_index(ox, 0) + dims_[0] * (cell_index(oy, 1) + dims_[1] * cell_index(oz, 2));
            for (std::int64_t s = cell_start_[cell]; s < cell_start_[cell + 1]; ++s) {
              const std::uint32_t j = sorted_[s];
              if (j == i) continue;
              double dx = x.x[j] - xi, dy = x.y[j] - yi, dz = x.z[j] - zi;
              domain_.nearest_image(dx, dy, dz);
              const double r2 = dx * dx + dy * dy + dz * dz;
              if (r2 < reach * reach) {
                if (dst) dst[count] = j;
                ++count;
              }
            }
          }
      if (dst) std::sort(dst, dst + count);
      else out.offset[i + 1] = count;
    }
    if (pass == 0) {
      std::partial_sum(out.offset.begin(), out.offset.end(), out.offset.begin());
      out.index.resize(static_cast<std::size_t>(out.offset.back()));
    }
  }
}

void NeighbourSearch::gather(ConstVec3Span x, std::span<const double> radius, NeighbourList& out) const {
  query(x, radius, out);
}

// The symmetric list is the gather list united with its transpose: j is i's neighbour when
// |x_i - x_j| < radius[i] (gathered) or < radius[j] (i is in j's gather list). Cells need not
// be as wide as the largest radius, so a few large smoothing lengths do not slow everyone down.
void NeighbourSearch::symmetric(ConstVec3Span x, std::span<const double> radius, NeighbourList& out) const {
  NeighbourList g;
  query(x, radius, g);
  const std::size_t n = g.size();
  // Transpose: row j lists every i that gathered j, ascending because i runs ascending.
  std::vector<std::int64_t> t_offset(n + 1, 0);
  for (std::uint32_t j : g.index) ++t_offset[j + 1];
  std::partial_sum(t_offset.begin(), t_offset.end(), t_offset.begin());
  std::vector<std::uint32_t> t_index(g.index.size());
  {
    std::vector<std::int64_t> fill(t_offset.begin(), t_offset.end() - 1);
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
