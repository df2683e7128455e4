#include "tree_potential.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ejecta/sdk/octree.hpp"

namespace ejecta::plugins::analysis {

std::vector<double> tree_potential(const PotentialRequest& r) {
  const std::size_t n = r.x.size();
  std::vector<double> phi(n, 0.0);
  std::vector<std::uint32_t> all;
  std::span<const std::uint32_t> src = r.sources;
  if (src.empty()) {
    all.resize(n);
    std::iota(all.begin(), all.end(), 0u);
    src = all;
  }
  const std::size_t ns = src.size();
  if (ns == 0 || n == 0) return phi;

  // The tree and, in its order, each place's particle and mass (0 for one that is no source).
  sdk::Octree own;
  const bool shared = r.tree && r.tree->size() == n;
  std::vector<double> tm;
  std::vector<std::uint32_t> tid;  // particle index of each place
  if (shared) {
    const auto order = r.tree->order();
    tm.assign(n, 0.0);
    tid.assign(order.begin(), order.end());
    if (r.sources.empty()) {
      for (std::size_t k = 0; k < n; ++k) tm[k] = r.mass[tid[k]];
    } else {
      const auto rank = r.tree->rank();
      for (const std::uint32_t i : src) tm[rank[i]] = r.mass[i];
    }
  } else {
    std::vector<double> sx(ns), sy(ns), sz(ns);
    for (std::size_t k = 0; k < ns; ++k) {
      sx[k] = r.x.x[src[k]];
      sy[k] = r.x.y[src[k]];
      sz[k] = r.x.z[src[k]];
    }
    own.build(sdk::ConstVec3Span(sx.data(), sy.data(), sz.data(), ns), 16);
    const auto order = own.order();
    tm.resize(ns);
    tid.resize(ns);
    for (std::size_t k = 0; k < ns; ++k) {
      tid[k] = src[order[k]];
      tm[k] = r.mass[tid[k]];
    }
  }
  const sdk::Octree& tree = shared ? *r.tree : own;
  const std::size_t places = tree.size();
  // Prefix sums of m, m x, m y, m z in tree order: a node's mass and centre in O(1).
  std::vector<double> cm(places + 1, 0.0), cx(places + 1, 0.0), cy(places + 1, 0.0), cz(places + 1, 0.0);
  for (std::size_t k = 0; k < places; ++k) {
    cm[k + 1] = cm[k] + tm[k];
    cx[k + 1] = cx[k] + tm[k] * tree.x()[k];
    cy[k + 1] = cy[k] + tm[k] * tree.y()[k];
    cz[k + 1] = cz[k] + tm[k] * tree.z()[k];
  }
  const std::size_t nodes = tree.nodes();
  std::vector<double> nm(nodes), nx(nodes), ny(nodes), nz(nodes), size(nodes);
  for (std::size_t a = 0; a < nodes; ++a) {
    const std::size_t b = tree.first(a), e = b + tree.count(a);
    nm[a] = cm[e] - cm[b];
    const double inv = nm[a] > 0 ? 1.0 / nm[a] : 0.0;
    nx[a] = (cx[e] - cx[b]) * inv;
    ny[a] = (cy[e] - cy[b]) * inv;
    nz[a] = (cz[e] - cz[b]) * inv;
    double extent = 0;
    for (int d = 0; d < 3; ++d) extent = std::max(extent, tree.box_hi(a)[d] - tree.box_lo(a)[d]);
    size[a] = std::max(tree.cell_side(a), extent);
  }
  const double theta2 = r.theta * r.theta;
  const double* tx = tree.x();
  const double* ty = tree.y();
  const double* tz = tree.z();

#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = r.x.x[i], yi = r.x.y[i], zi = r.x.z[i];
    const double e2 = r.eps.empty() ? 0.0 : r.eps[i] * r.eps[i];
    double sum = 0.0;  // sum_j m_j / sqrt(r^2 + eps^2)
    std::size_t a = 0;
    while (a < nodes) {
      const double dx = nx[a] - xi, dy = ny[a] - yi, dz = nz[a] - zi;
      const double d2 = dx * dx + dy * dy + dz * dz;
      const double* lo = tree.box_lo(a);
      const double* hi = tree.box_hi(a);
      const bool inside = xi >= lo[0] && xi <= hi[0] && yi >= lo[1] && yi <= hi[1] && zi >= lo[2] && zi <= hi[2];
      if (nm[a] == 0.0) {
        a = tree.next(a);  // no source in it
      } else if (!inside && size[a] * size[a] < theta2 * d2) {
        sum += nm[a] / std::sqrt(d2 + e2);
        a = tree.next(a);
      } else if (tree.is_leaf(a)) {
        const std::size_t b = tree.first(a), e = b + tree.count(a);
        for (std::size_t k = b; k < e; ++k) {
          if (tid[k] == i || tm[k] == 0.0) continue;
          const double ex = tx[k] - xi, ey = ty[k] - yi, ez = tz[k] - zi;
          const double q = ex * ex + ey * ey + ez * ez + e2;
          if (q > 0) sum += tm[k] / std::sqrt(q);
        }
        a = tree.next(a);
      } else {
        ++a;
      }
    }
    phi[i] = -r.G * sum;
  }
  return phi;
}

}  // namespace ejecta::plugins::analysis
