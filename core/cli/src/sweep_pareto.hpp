#pragma once
// The Pareto front of `ejecta sweep`: the settings no other setting beats on both cost and error.
// A pure function of its points, tested directly (tests/integration/test_sweep.cpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

namespace ejecta::cli::sweep {

struct CostError {
  double cost = 0.0, error = 0.0;
};

// true for each point that no other point dominates. j dominates i when cost_j <= cost_i and
// error_j <= error_i with at least one of them strictly smaller; so equal points are both
// optimal. A point with a non-finite (or NaN) cost or error is never optimal and dominates
// nothing. O(n^2): sweeps have tens of runs.
inline std::vector<bool> pareto_optimal(const std::vector<CostError>& p) {
  auto finite = [](const CostError& c) { return std::isfinite(c.cost) && std::isfinite(c.error); };
  std::vector<bool> optimal(p.size(), false);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!finite(p[i])) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < p.size() && !dominated; ++j) {
      if (j == i || !finite(p[j])) continue;
      dominated = p[j].cost <= p[i].cost && p[j].error <= p[i].error &&
                  (p[j].cost < p[i].cost || p[j].error < p[i].error);
    }
    optimal[i] = !dominated;
  }
  return optimal;
}

// The optimal points' indices, cheapest first (then by error, then by index): along the front,
// the error falls as the cost rises.
inline std::vector<std::size_t> pareto_front(const std::vector<CostError>& p) {
  const std::vector<bool> optimal = pareto_optimal(p);
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (optimal[i]) front.push_back(i);
  std::stable_sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
    return p[a].cost != p[b].cost ? p[a].cost < p[b].cost : p[a].error < p[b].error;
  });
  return front;
}

}  // namespace ejecta::cli::sweep
