#pragma once
// Helpers shared by the placer unit tests (tests/unit/test_*_placer.cpp): requests, and the
// measures every placer is held to (containment, centre of mass, nearest-neighbour spacing).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "ejecta/sdk/placer.hpp"

namespace ejecta::test::placer {

inline sdk::PlacementRequest across(double radius, std::int64_t n, std::uint64_t seed = 0) {
  sdk::PlacementRequest r;
  r.radius = radius;
  r.nodes_across = n;
  r.seed = seed;
  return r;
}
inline sdk::PlacementRequest counted(double radius, std::int64_t n, std::uint64_t seed = 0) {
  sdk::PlacementRequest r;
  r.radius = radius;
  r.count = n;
  r.seed = seed;
  return r;
}
inline sdk::PlacementRequest box(const Eigen::Vector3d& size, std::int64_t across_n, std::int64_t count = 0,
                                 std::uint64_t seed = 0) {
  sdk::PlacementRequest r;
  r.shape = sdk::BodyShape::box;
  r.size = size;
  r.nodes_across = across_n;
  r.count = count;
  r.seed = seed;
  return r;
}

inline double max_radius(const sdk::Placement& p) {
  double r = 0.0;
  for (const auto& x : p.positions) r = std::max(r, x.norm());
  return r;
}

inline Eigen::Vector3d centre(const sdk::Placement& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& x : p.positions) c += x;
  return c / static_cast<double>(p.positions.size());
}

// Smallest and largest nearest-neighbour distance over all nodes (O(N^2), fine for a few 1000).
inline std::pair<double, double> nearest_neighbour_range(const sdk::Placement& p) {
  double lo = 1e300, hi = 0.0;
  const auto& x = p.positions;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double best = 1e300;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i) best = std::min(best, (x[j] - x[i]).squaredNorm());
    lo = std::min(lo, std::sqrt(best));
    hi = std::max(hi, std::sqrt(best));
  }
  return {lo, hi};
}

}  // namespace ejecta::test::placer
