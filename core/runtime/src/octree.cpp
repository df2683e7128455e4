#include "ejecta/sdk/octree.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "ejecta/sdk/error.hpp"
#include "morton.hpp"

namespace ejecta::sdk {

namespace {

constexpr int kMaxLevel = core::morton::bits_per_axis;  // 21 splits exhaust the key

// Stable LSD radix sort of (key, index) by key, 8 bits per pass; a pass whose byte is the same
// for every key is skipped (the top byte holds only 7 key bits, the low bytes often nothing
// useful for small N). O(N) per pass, no comparisons: ~3 ms for 2e5 particles, where
// std::stable_sort takes ~15.
// keys2 and index2 are scratch, kept by the caller between sorts (a tree is built every step).
void radix_sort(std::vector<std::uint64_t>& keys, std::vector<std::uint32_t>& index, std::vector<std::uint64_t>& keys2,
                std::vector<std::uint32_t>& index2) {
  const std::size_t n = keys.size();
  keys2.resize(n);
  index2.resize(n);
  for (int pass = 0; pass < 8; ++pass) {
    const int shift = 8 * pass;
    std::array<std::size_t, 257> start{};
    for (std::size_t i = 0; i < n; ++i) ++start[((keys[i] >> shift) & 0xff) + 1];
    if (std::any_of(start.begin() + 1, start.end(), [n](std::size_t c) { return c == n; })) continue;
    for (int b = 0; b < 256; ++b) start[b + 1] += start[b];
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t dst = start[(keys[i] >> shift) & 0xff]++;
      keys2[dst] = keys[i];
      index2[dst] = index[i];
    }
    keys.swap(keys2);
    index.swap(index2);
  }
}

std::atomic<std::uint64_t> g_builds{0};

}  // namespace

std::uint64_t Octree::builds() { return g_builds.load(); }

void Octree::build(ConstVec3Span x, int leaf_size) {
  if (leaf_size < 1) throw RuntimeError("Octree::build: leaf_size must be >= 1, got " + std::to_string(leaf_size));
  if (x.n > std::numeric_limits<std::uint32_t>::max() - 1)
    throw RuntimeError("Octree: more than 2^32 - 2 particles in one process");
  leaf_size_ = leaf_size;
  build_id_ = ++g_builds;
  const std::size_t n = x.n;
  first_.clear();
  count_.clear();
  next_.clear();
  level_.clear();
  centre_.clear();
  side_.clear();
  order_.resize(n);
  rank_.resize(n);
  keys_.resize(n);
  sx_.resize(n);
  sy_.resize(n);
  sz_.resize(n);
  if (n == 0) {
    lo_.clear();
    hi_.clear();
    return;
  }

  // The bounding cube: the bounding box's centre, its largest extent (a point set gets a unit
  // cube so that the cell sides stay positive).
  double lo[3], hi[3];
  const double* c[3] = {x.x, x.y, x.z};
  for (int k = 0; k < 3; ++k) {
    double l = c[k][0], h = c[k][0];
#pragma omp parallel for reduction(min : l) reduction(max : h) schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      l = std::min(l, c[k][i]);
      h = std::max(h, c[k][i]);
    }
    if (!std::isfinite(l) || !std::isfinite(h))
      throw RuntimeError("Octree::build: a position is not finite (NaN or inf)");
    lo[k] = l;
    hi[k] = h;
  }
  double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  double centre[3];
  for (int k = 0; k < 3; ++k) centre[k] = 0.5 * (lo[k] + hi[k]);
  if (!(side > 0)) side = std::max(1.0, std::abs(centre[0]) + std::abs(centre[1]) + std::abs(centre[2]));
  side *= 1.0 + 1e-12;  // the largest coordinate maps inside the last cell, not past it

  const double cells = double(1u << kMaxLevel);
  const double scale = cells / side;
  const double origin[3] = {centre[0] - 0.5 * side, centre[1] - 0.5 * side, centre[2] - 0.5 * side};
  const std::uint64_t top = (1u << kMaxLevel) - 1;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t key = 0;
    for (int k = 0; k < 3; ++k) {
      const double q = (c[k][i] - origin[k]) * scale;
      const std::uint64_t cell = q <= 0 ? 0 : std::min<std::uint64_t>(static_cast<std::uint64_t>(q), top);
      key |= core::morton::spread3(cell) << k;
    }
    keys_[i] = key;
    order_[i] = static_cast<std::uint32_t>(i);
  }
  radix_sort(keys_, order_, keys_scratch_, order_scratch_);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) rank_[order_[k]] = static_cast<std::uint32_t>(k);

  // About 2N / leaf_size nodes for a uniform set; reserve so the build never reallocates twice.
  const std::size_t guess = 2 * n / static_cast<std::size_t>(leaf_size) + 16;
  first_.reserve(guess);
  count_.reserve(guess);
  next_.reserve(guess);
  level_.reserve(guess);
  centre_.reserve(3 * guess);
  side_.reserve(guess);
  build_nodes(0, n, 0, centre, side);
  refit(x);
}

// Appends the node for sorted particles [begin, end) in the cell (centre, side) at `level`,
// then its children depth first.
void Octree::build_nodes(std::size_t begin, std::size_t end, int level, const double centre[3],
                         double side) {
  const std::size_t node = count_.size();
  first_.push_back(static_cast<std::uint32_t>(begin));
  count_.push_back(static_cast<std::uint32_t>(end - begin));
  next_.push_back(0);
  level_.push_back(static_cast<std::uint8_t>(level));
  centre_.insert(centre_.end(), centre, centre + 3);
  side_.push_back(side);
  if (end - begin > static_cast<std::size_t>(leaf_size_) && level < kMaxLevel) {
    // The keys share their top 3 * level bits; the next three pick the child octant.
    const int shift = 3 * (kMaxLevel - 1 - level);
    const double quarter = 0.25 * side;
    std::size_t b = begin;
    for (std::uint64_t digit = 0; digit < 8 && b < end; ++digit) {
      const auto it = std::partition_point(keys_.begin() + static_cast<std::ptrdiff_t>(b),
                                           keys_.begin() + static_cast<std::ptrdiff_t>(end),
                                           [&](std::uint64_t k) { return ((k >> shift) & 7) <= digit; });
      const std::size_t e = static_cast<std::size_t>(it - keys_.begin());
      if (e > b) {
        const double child[3] = {centre[0] + (digit & 1 ? quarter : -quarter),
                                 centre[1] + (digit & 2 ? quarter : -quarter),
                                 centre[2] + (digit & 4 ? quarter : -quarter)};
        build_nodes(b, e, level + 1, child, 0.5 * side);
      }
      b = e;
    }
  }
  next_[node] = static_cast<std::uint32_t>(count_.size());
}

void Octree::refit(ConstVec3Span x) {
  if (x.n != order_.size())
    throw RuntimeError("Octree::refit: " + std::to_string(x.n) + " positions for a tree of " +
                       std::to_string(order_.size()) + " particles; build() again");
  const std::size_t n = x.n;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order_[k];
    sx_[k] = x.x[i];
    sy_[k] = x.y[i];
    sz_[k] = x.z[i];
  }
  fit_boxes();
}

void Octree::fit_boxes() {
  const std::size_t nn = count_.size();
  lo_.assign(3 * nn, 0.0);
  hi_.assign(3 * nn, 0.0);
  const double* s[3] = {sx_.data(), sy_.data(), sz_.data()};
  // Leaves from their particles (in parallel), then every other node from its children,
  // deepest first: children always follow their parent, so a reverse sweep sees them first.
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t nd = 0; nd < nn; ++nd) {
    if (!is_leaf(nd)) continue;
    for (int k = 0; k < 3; ++k) {
      double l = std::numeric_limits<double>::infinity(), h = -l;
      for (std::uint32_t p = first_[nd], e = first_[nd] + count_[nd]; p < e; ++p) {
        l = std::min(l, s[k][p]);
        h = std::max(h, s[k][p]);
      }
      lo_[3 * nd + k] = l;
      hi_[3 * nd + k] = h;
    }
  }
  for (std::size_t nd = nn; nd-- > 0;) {
    if (is_leaf(nd)) continue;
    double l[3], h[3];
    for (int k = 0; k < 3; ++k) {
      l[k] = std::numeric_limits<double>::infinity();
      h[k] = -l[k];
    }
    for (std::uint32_t ch = static_cast<std::uint32_t>(nd) + 1; ch < next_[nd]; ch = next_[ch])
      for (int k = 0; k < 3; ++k) {
        l[k] = std::min(l[k], lo_[3 * ch + k]);
        h[k] = std::max(h[k], hi_[3 * ch + k]);
      }
    for (int k = 0; k < 3; ++k) {
      lo_[3 * nd + k] = l[k];
      hi_[3 * nd + k] = h[k];
    }
  }
}

std::vector<Octree::Group> Octree::groups(int group_size) const {
  std::vector<Group> out;
  const std::size_t nn = count_.size();
  const std::uint32_t limit = static_cast<std::uint32_t>(std::max(group_size, 1));
  for (std::size_t nd = 0; nd < nn;) {
    if (is_leaf(nd) || count_[nd] <= limit) {
      const auto node = static_cast<std::uint32_t>(nd);
      // The next sibling of a node is next(node) at the same level (depth-first layout).
      if (!out.empty()) {
        Group& g = out.back();
        if (next_[g.last_node] == node && level_[g.last_node] == level_[node] && g.count + count_[nd] <= limit) {
          g.last_node = node;
          g.count += count_[nd];
          nd = next_[nd];
          continue;
        }
      }
      out.push_back({node, node, first_[nd], count_[nd]});
      nd = next_[nd];
    } else {
      ++nd;
    }
  }
  return out;
}

}  // namespace ejecta::sdk
