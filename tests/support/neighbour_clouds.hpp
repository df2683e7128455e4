#pragma once
// Particle clouds and brute-force neighbour sets for the neighbour-search tests (the cell grid,
// test_neighbours.cpp, and the tree search, test_tree_neighbours.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "ejecta/sdk/domain.hpp"
#include "ejecta/sdk/neighbours.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/particles.hpp"

namespace neighbour_clouds {

using namespace ejecta::sdk;

struct Cloud {
  ParticleStore store;
  std::vector<double> radius;
};

inline Cloud make_cloud(std::size_t n, std::uint64_t seed, double spread = 1.0) {
  Cloud c;
  c.store.declare(field::position);
  c.store.resize(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-spread, spread), r(0.05, 0.15);
  auto x = c.store.vec3("position");
  for (std::size_t i = 0; i < n; ++i) {
    x.set(i, {u(rng), u(rng), u(rng)});
    c.radius.push_back(r(rng));
  }
  return c;
}

inline std::vector<std::set<std::uint32_t>> brute(ConstVec3Span x, const std::vector<double>& r, bool symmetric) {
  std::vector<std::set<std::uint32_t>> out(x.n);
  for (std::size_t i = 0; i < x.n; ++i)
    for (std::size_t j = 0; j < x.n; ++j) {
      if (i == j) continue;
      const double h = symmetric ? std::max(r[i], r[j]) : r[i];
      if ((x[i] - x[j]).squaredNorm() < h * h) out[i].insert(static_cast<std::uint32_t>(j));
    }
  return out;
}

// Particles uniform in the box [lower, upper) of `d` (along every axis, periodic or not), with
// radii in [r_lo, r_hi), plus four on the faces: at lower, and just below upper, where a search
// must wrap to find the neighbour on the far side.
inline Cloud make_box_cloud(std::size_t n, std::uint64_t seed, const Domain& d, double r_lo, double r_hi) {
  Cloud c;
  c.store.declare(field::position);
  c.store.resize(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> r(r_lo, r_hi);
  std::uniform_real_distribution<double> u[3] = {std::uniform_real_distribution<double>(d.lower[0], d.upper[0]),
                                                 std::uniform_real_distribution<double>(d.lower[1], d.upper[1]),
                                                 std::uniform_real_distribution<double>(d.lower[2], d.upper[2])};
  auto x = c.store.vec3("position");
  for (std::size_t i = 0; i < n; ++i) {
    x.set(i, {u[0](rng), u[1](rng), u[2](rng)});
    c.radius.push_back(r(rng));
  }
  const auto below = [](double up, double lo) { return std::nextafter(up, lo); };
  x.set(0, {d.lower[0], d.lower[1], d.lower[2]});
  x.set(1, {below(d.upper[0], d.lower[0]), below(d.upper[1], d.lower[1]), below(d.upper[2], d.lower[2])});
  x.set(2, {d.lower[0], below(d.upper[1], d.lower[1]), d.lower[2]});
  x.set(3, {below(d.upper[0], d.lower[0]), d.lower[1], below(d.upper[2], d.lower[2])});
  return c;
}

// Brute force O(n^2) with the nearest image along periodic axes, computed independently of
// Domain::nearest_image: the smallest of |dx|, |dx - L|, |dx + L|.
inline std::vector<std::set<std::uint32_t>> brute_periodic(ConstVec3Span x, const std::vector<double>& r, bool symmetric,
                                                    const Domain& d) {
  std::vector<std::set<std::uint32_t>> out(x.n);
  for (std::size_t i = 0; i < x.n; ++i)
    for (std::size_t j = 0; j < x.n; ++j) {
      if (i == j) continue;
      double r2 = 0;
      for (int k = 0; k < 3; ++k) {
        double dx = std::abs(x[j][k] - x[i][k]);
        if (d.periodic[k]) dx = std::min({dx, std::abs(dx - d.length(k)), std::abs(dx + d.length(k))});
        r2 += dx * dx;
      }
      const double h = symmetric ? std::max(r[i], r[j]) : r[i];
      if (r2 < h * h) out[i].insert(static_cast<std::uint32_t>(j));
    }
  return out;
}

inline Domain box(bool px, bool py, bool pz, Eigen::Vector3d lower, Eigen::Vector3d upper) {
  Domain d;
  d.periodic[0] = px;
  d.periodic[1] = py;
  d.periodic[2] = pz;
  for (int k = 0; k < 3; ++k) d.lower[k] = lower[k], d.upper[k] = upper[k];
  return d;
}

// The rows of `sub` (row k for particle rows[k]) are rows rows[k] of `full`, entry for entry.
inline void expect_rows_match(const NeighbourList& full, const std::vector<std::uint32_t>& rows,
                              const NeighbourList& sub, int threads) {
  ASSERT_EQ(sub.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::uint32_t i = rows[k];
    const std::vector<std::uint32_t> want(full.index.begin() + full.offset[i], full.index.begin() + full.offset[i + 1]);
    const std::vector<std::uint32_t> got(sub.index.begin() + sub.offset[k], sub.index.begin() + sub.offset[k + 1]);
    ASSERT_EQ(got, want) << "row of particle " << i << " with " << threads << " threads";
  }
}

// Every 211th and every 3rd particle from the 5th: a handful of rows (searched row by row) and
// a third of them (the threaded path).
inline std::vector<std::vector<std::uint32_t>> subsets(std::size_t n) {
  std::vector<std::vector<std::uint32_t>> out;
  for (std::size_t stride : {211u, 3u}) {
    std::vector<std::uint32_t> rows;
    for (std::size_t i = 5; i < n; i += stride) rows.push_back(static_cast<std::uint32_t>(i));
    out.push_back(rows);
  }
  return out;
}

}  // namespace neighbour_clouds
