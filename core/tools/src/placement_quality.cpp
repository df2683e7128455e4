#include "ejecta/tools/placement_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <omp.h>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/neighbours.hpp"

namespace ejecta::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void fail(const std::string& what) { throw sdk::InputError("measure_placement: " + what); }

bool positive_finite(double v) { return v > 0 && std::isfinite(v); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Mean, rms about the mean, min and max of e over the nodes selected by `in`, summed in node
// order (so independent of the thread count that produced e).
template <class Select>
DensityErrorStats error_stats(const std::vector<double>& e, Select in) {
  DensityErrorStats s;
  double sum = 0.0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (!in(i)) continue;
    ++s.nodes;
    sum += e[i];
    s.min = std::min(s.min, e[i]);
    s.max = std::max(s.max, e[i]);
  }
  if (s.nodes == 0) return {0, kNaN, kNaN, kNaN, kNaN};
  s.bias = sum / static_cast<double>(s.nodes);
  double sq = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i)
    if (in(i)) sq += (e[i] - s.bias) * (e[i] - s.bias);
  s.scatter = std::sqrt(sq / static_cast<double>(s.nodes));
  return s;
}

}  // namespace

PlacementQuality measure_placement(const PlacementNodes& nodes, const sdk::KernelTable& kernel,
                                   const PlacementOptions& options) {
  const std::size_t n = nodes.position.size();
  if (n == 0) fail("no nodes");
  if (nodes.mass.size() != n) fail("masses and positions differ in length");
  if (!nodes.smoothing_length.empty() && nodes.smoothing_length.size() != n)
    fail("smoothing lengths and positions differ in length");
  if (!nodes.expected_density.empty() && nodes.expected_density.size() != n)
    fail("expected densities and positions differ in length");
  if (!positive_finite(nodes.radius)) fail("the body's radius must be positive, got " + std::to_string(nodes.radius));
  if (nodes.expected_density.empty() && !positive_finite(nodes.uniform_density))
    fail("no expected density (neither per node nor uniform)");
  if (!(options.bulk_fraction > 0 && options.bulk_fraction <= 1)) fail("bulk_fraction must lie in (0, 1]");
  if (options.profile_bins < 1) fail("profile_bins must be >= 1");
  const double eta = options.eta > 0 ? options.eta : kernel.eta();

  std::vector<double> rho_exp(n), h(n), r(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double m = nodes.mass[i];
    if (!positive_finite(m)) fail("node " + std::to_string(i) + " has mass " + std::to_string(m));
    rho_exp[i] = nodes.expected_density.empty() ? nodes.uniform_density : nodes.expected_density[i];
    if (!positive_finite(rho_exp[i]))
      fail("node " + std::to_string(i) + " has expected density " + std::to_string(rho_exp[i]));
    if (!nodes.smoothing_length.empty()) {
      h[i] = nodes.smoothing_length[i];
    } else {
      if (!(eta > 0)) fail("no smoothing lengths given and the kernel recommends no eta");
      h[i] = eta * std::cbrt(m / rho_exp[i]);
    }
    if (!positive_finite(h[i])) fail("node " + std::to_string(i) + " has smoothing length " + std::to_string(h[i]));
    const double dx = nodes.position.x[i] - nodes.centre.x(), dy = nodes.position.y[i] - nodes.centre.y(),
                 dz = nodes.position.z[i] - nodes.centre.z();
    r[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
  }

  // One gather within the kernel support gives the density sum, the neighbour count and (for
  // all but isolated nodes) the nearest neighbour.
  std::vector<double> reach(n);
  for (std::size_t i = 0; i < n; ++i) reach[i] = kernel.support() * h[i];
  sdk::NeighbourSearch search;
  search.build(nodes.position, 0.5 * median(reach));
  sdk::NeighbourList list;
  search.gather(nodes.position, reach, list);

  const sdk::ConstVec3Span x = nodes.position;
  std::vector<double> e(n), nn(n);
  std::vector<std::int64_t> count(n);
  kernel.dispatch([&](auto p) {
    constexpr int P = decltype(p)::value;
    const double w0 = kernel.w_q<P>(0.0);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      const double inv_h = 1.0 / h[i];
      double sum = nodes.mass[i] * w0;  // the self term
      double closest2 = std::numeric_limits<double>::infinity();
      for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
        const std::uint32_t j = list.index[static_cast<std::size_t>(k)];
        const double dx = x.x[j] - x.x[i], dy = x.y[j] - x.y[i], dz = x.z[j] - x.z[i];
        const double d2 = dx * dx + dy * dy + dz * dz;
        closest2 = std::min(closest2, d2);
        sum += nodes.mass[j] * kernel.w_q<P>(std::sqrt(d2) * inv_h);
      }
      const double rho = sum * (inv_h * inv_h * inv_h);
      e[i] = rho / rho_exp[i] - 1.0;
      count[i] = list.offset[i + 1] - list.offset[i];
      nn[i] = std::sqrt(closest2);  // +inf: none within the support (found below)
    }
  });

  // Nodes with no neighbour within their support (strays): widen their search until one
  // turns up. The radius doubles, so a few rounds reach across any body.
  {
    std::vector<double> wide(n, 0.0);
    double diagonal2 = 0.0;
    {
      double lo[3] = {x.x[0], x.y[0], x.z[0]}, hi[3] = {lo[0], lo[1], lo[2]};
      for (std::size_t i = 0; i < n; ++i) {
        const double c[3] = {x.x[i], x.y[i], x.z[i]};
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
      }
      for (int k = 0; k < 3; ++k) diagonal2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
    }
    const double diagonal = std::sqrt(diagonal2);
    bool pending = n > 1;
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(nn[i])) wide[i] = 2.0 * reach[i];
    while (pending) {
      pending = false;
      double widest = 0.0;
      for (std::size_t i = 0; i < n; ++i) widest = std::max(widest, wide[i]);
      if (widest == 0.0) break;
      sdk::NeighbourSearch far;
      far.build(x, 0.5 * widest);
      sdk::NeighbourList found;
      far.gather(x, wide, found);
      for (std::size_t i = 0; i < n; ++i) {
        if (wide[i] == 0.0) continue;
        double closest2 = std::numeric_limits<double>::infinity();
        for (std::int64_t k = found.offset[i]; k < found.offset[i + 1]; ++k) {
          const std::uint32_t j = found.index[static_cast<std::size_t>(k)];
          const double dx = x.x[j] - x.x[i], dy = x.y[j] - x.y[i], dz = x.z[j] - x.z[i];
          closest2 = std::min(closest2, dx * dx + dy * dy + dz * dz);
        }
        if (std::isfinite(closest2)) {
          nn[i] = std::sqrt(closest2);
          wide[i] = 0.0;
        } else if (wide[i] > 2.0 * diagonal) {
          wide[i] = 0.0;  // cannot happen with n > 1 (the diagonal reaches every node); a guard
        } else {
          wide[i] *= 2.0;
          pending = true;
        }
      }
    }
  }

  PlacementQuality q;
  q.nodes = static_cast<std::int64_t>(n);

  // Spacing (node order sums).
  {
    std::int64_t k = 0;
    double sum = 0.0;
    q.spacing_min = std::numeric_limits<double>::infinity();
    q.spacing_max = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(nn[i])) {
        ++k;
        sum += nn[i];
        q.spacing_min = std::min(q.spacing_min, nn[i]);
        q.spacing_max = std::max(q.spacing_max, nn[i]);
      }
    if (k == 0) {
      q.spacing_mean = q.spacing_cv = q.spacing_min = q.spacing_max = kNaN;
    } else {
      q.spacing_mean = sum / static_cast<double>(k);
      double sq = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(nn[i])) sq += (nn[i] - q.spacing_mean) * (nn[i] - q.spacing_mean);
      q.spacing_cv = std::sqrt(sq / static_cast<double>(k)) / q.spacing_mean;
    }
  }

  // Neighbour counts.
  {
    std::int64_t total = 0;
    q.neighbours_min = std::numeric_limits<std::int64_t>::max();
    q.neighbours_max = 0;
    for (std::size_t i = 0; i < n; ++i) {
      total += count[i];
      q.neighbours_min = std::min(q.neighbours_min, count[i]);
      q.neighbours_max = std::max(q.neighbours_max, count[i]);
    }
    q.neighbours_mean = static_cast<double>(total) / static_cast<double>(n);
    double sq = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = static_cast<double>(count[i]) - q.neighbours_mean;
      sq += d * d;
    }
    q.neighbours_std = std::sqrt(sq / static_cast<double>(n));
    double hs = 0.0;
    for (std::size_t i = 0; i < n; ++i) hs += h[i];
    q.h_mean = hs / static_cast<double>(n);
  }

  // Density errors by region and the radial profile.
  const double R = nodes.radius;
  q.bulk = error_stats(e, [&](std::size_t i) { return r[i] < options.bulk_fraction * R; });
  q.surface = error_stats(e, [&](std::size_t i) { return R - r[i] < h[i]; });
  q.all = error_stats(e, [](std::size_t) { return true; });
  const int bins = options.profile_bins;
  q.profile.resize(static_cast<std::size_t>(bins));
  std::vector<double> sums(static_cast<std::size_t>(bins), 0.0), radii(static_cast<std::size_t>(bins), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor(r[i] / R * bins)), 0, bins - 1));
    ++q.profile[b].nodes;
    sums[b] += e[i];
    radii[b] += r[i] / R;
  }
  for (int b = 0; b < bins; ++b) {
    RadialBin& bin = q.profile[static_cast<std::size_t>(b)];
    const double count = static_cast<double>(bin.nodes);
    bin.r_lo = static_cast<double>(b) / bins;
    bin.r_hi = static_cast<double>(b + 1) / bins;
    bin.mean_radius = bin.nodes > 0 ? radii[static_cast<std::size_t>(b)] / count : kNaN;
    bin.mean_error = bin.nodes > 0 ? sums[static_cast<std::size_t>(b)] / count : kNaN;
  }
  return q;
}

PlacementQuality measure_placement(const std::vector<Eigen::Vector3d>& positions, std::span<const double> mass,
                                   std::span<const double> smoothing_length,
                                   std::span<const double> expected_density, const Eigen::Vector3d& centre,
                                   double radius, const sdk::KernelTable& kernel, const PlacementOptions& options) {
  std::vector<double> px(positions.size()), py(positions.size()), pz(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    px[i] = positions[i].x();
    py[i] = positions[i].y();
    pz[i] = positions[i].z();
  }
  PlacementNodes nodes;
  nodes.position = sdk::ConstVec3Span(px.data(), py.data(), pz.data(), positions.size());
  nodes.mass = mass;
  nodes.smoothing_length = smoothing_length;
  nodes.expected_density = expected_density;
  nodes.centre = centre;
  nodes.radius = radius;
  return measure_placement(nodes, kernel, options);
}

double mass_fraction_radius(sdk::ConstVec3Span position, std::span<const double> mass, const Eigen::Vector3d& centre,
                            double fraction) {
  const std::size_t n = position.size();
  if (n == 0 || mass.size() != n) throw sdk::InputError("mass_fraction_radius: positions and masses differ in length or are empty");
  if (!(fraction > 0 && fraction <= 1)) throw sdk::InputError("mass_fraction_radius: the fraction must lie in (0, 1]");
  std::vector<std::pair<double, double>> rm(n);  // (r, m)
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = position.x[i] - centre.x(), dy = position.y[i] - centre.y(), dz = position.z[i] - centre.z();
    rm[i] = {std::sqrt(dx * dx + dy * dy + dz * dz), mass[i]};
    total += mass[i];
  }
  std::sort(rm.begin(), rm.end());
  const double target = fraction * total;
  double sum = 0.0;
  for (const auto& [ri, mi] : rm) {
    sum += mi;
    // A relative slack of 1e-12 so that round-off in the running sum cannot skip the node at
    // which the fraction is reached exactly (10 equal masses, fraction 0.9).
    if (sum >= target * (1.0 - 1e-12)) return ri;
  }
  return rm.back().first;
}

namespace {

struct Moments {
  double mass = 0.0, v_rms = 0.0, rms_radius = 0.0, r90 = 0.0;
};

Moments moments(const BodyState& s, const char* which) {
  const std::size_t n = s.position.size();
  const std::string label = std::string("settling: the ") + which + " state";
  if (n == 0) throw sdk::InputError(label + " has no nodes");
  if (s.velocity.size() != n || s.mass.size() != n)
    throw sdk::InputError(label + ": positions, velocities and masses differ in length");
  Moments out;
  Eigen::Vector3d xc = Eigen::Vector3d::Zero(), vc = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    out.mass += s.mass[i];
    xc += s.mass[i] * s.position[i];
    vc += s.mass[i] * s.velocity[i];
  }
  if (!positive_finite(out.mass)) throw sdk::InputError(label + " has total mass " + std::to_string(out.mass));
  xc /= out.mass;
  vc /= out.mass;
  double v2 = 0.0, r2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    v2 += s.mass[i] * (s.velocity[i] - vc).squaredNorm();
    r2 += s.mass[i] * (s.position[i] - xc).squaredNorm();
  }
  out.v_rms = std::sqrt(v2 / out.mass);
  out.rms_radius = std::sqrt(r2 / out.mass);
  out.r90 = mass_fraction_radius(s.position, s.mass, xc, 0.9);
  return out;
}

}  // namespace

SettlingMetrics settling(const BodyState& initial, const BodyState& final_state, double radius) {
  if (!positive_finite(radius)) throw sdk::InputError("settling: the body's radius must be positive, got " + std::to_string(radius));
  const Moments a = moments(initial, "initial");
  const Moments b = moments(final_state, "final");
  SettlingMetrics m;
  m.mass = b.mass;
  m.v_esc = std::sqrt(2.0 * sdk::constants::G * b.mass / radius);
  m.v_rms_initial = a.v_rms;
  m.v_rms = b.v_rms;
  m.v_rms_over_v_esc = b.v_rms / m.v_esc;
  m.rms_radius_initial = a.rms_radius;
  m.rms_radius_final = b.rms_radius;
  m.radius_drift = a.rms_radius > 0 ? b.rms_radius / a.rms_radius - 1.0 : kNaN;
  m.r90_initial = a.r90;
  m.r90_final = b.r90;
  m.r90_drift = a.r90 > 0 ? b.r90 / a.r90 - 1.0 : kNaN;
  return m;
}

}  // namespace ejecta::core
