// The Sedov-Taylor shock radius and its measurement from a particle set (sedov.hpp).
#include "ejecta/core/verification/sedov.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::core::verification {

double sedov_shock_radius(double energy, double density, double time, double xi0) {
  if (!(energy > 0.0) || !(density > 0.0) || !(time >= 0.0) || !(xi0 > 0.0) || !std::isfinite(energy) ||
      !std::isfinite(density) || !std::isfinite(time) || !std::isfinite(xi0))
    throw sdk::InputError("Sedov shock radius: needs energy > 0, density > 0, time >= 0 and xi0 > 0, got E = " +
                          format_real(energy) + " J, rho = " + format_real(density) + " kg/m^3, t = " +
                          format_real(time) + " s, xi0 = " + format_real(xi0));
  return xi0 * std::pow(energy * time * time / density, 0.2);
}

RadialProfile radial_density_profile(std::span<const double> radius, std::span<const double> density,
                                     double bin_width) {
  if (!(bin_width > 0.0) || !std::isfinite(bin_width))
    throw sdk::InputError("radial density profile: the bin width must be > 0, got " + format_real(bin_width));
  if (radius.size() != density.size())
    throw sdk::InputError("radial density profile: " + std::to_string(radius.size()) + " radii but " +
                          std::to_string(density.size()) + " densities");
  RadialProfile p;
  p.bin_width = bin_width;
  double r_max = 0.0;
  for (double r : radius)
    if (std::isfinite(r)) r_max = std::max(r_max, r);
  const auto bins = static_cast<std::size_t>(r_max / bin_width) + 1;
  std::vector<double> sum(bins, 0.0);
  p.count.assign(bins, 0);
  for (std::size_t i = 0; i < radius.size(); ++i) {
    if (!std::isfinite(radius[i]) || radius[i] < 0.0 || !std::isfinite(density[i])) continue;
    const auto k = std::min(bins - 1, static_cast<std::size_t>(radius[i] / bin_width));
    sum[k] += density[i];
    ++p.count[k];
  }
  p.mean_density.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) p.mean_density[k] = p.count[k] ? sum[k] / p.count[k] : 0.0;
  return p;
}

ShockRadius measure_shock_radius(std::span<const double> radius, std::span<const double> density,
                                 double bin_width) {
  if (radius.empty()) throw sdk::InputError("shock radius: no particles");
  const RadialProfile p = radial_density_profile(radius, density, bin_width);
  ShockRadius s;
  bool found = false;
  for (std::size_t k = 0; k < p.mean_density.size(); ++k)
    if (p.count[k] > 0 && (!found || p.mean_density[k] > s.peak_density)) {
      s.bin = k;
      s.peak_density = p.mean_density[k];
      found = true;
    }
  if (!found) throw sdk::InputError("shock radius: no particle has a finite radius and density");
  s.radius = p.centre(s.bin);
  const std::size_t k = s.bin;
  if (k == 0 || k + 1 >= p.mean_density.size() || p.count[k - 1] == 0 || p.count[k + 1] == 0) return s;
  // Vertex of the parabola through (c - w, d-), (c, d0), (c + w, d+): c + w (d- - d+) / (2 (d- - 2 d0 + d+)).
  const double dm = p.mean_density[k - 1], d0 = p.mean_density[k], dp = p.mean_density[k + 1];
  const double curvature = dm - 2.0 * d0 + dp;
  if (!(curvature < 0.0)) return s;  // flat top: no vertex to refine to
  const double offset = std::clamp(0.5 * (dm - dp) / curvature, -0.5, 0.5);
  s.radius += offset * bin_width;
  s.refined = true;
  return s;
}

}  // namespace ejecta::core::verification
