// The Sedov-Taylor shock radius and its measurement from a particle set (sedov.hpp).
#include "ejecta/tools/verification/sedov.hpp"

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

SedovProfile::SedovProfile(double gamma) : gamma_(gamma) {
  if (!(gamma > 1.0) || !(gamma < 2.0))
    throw sdk::InputError("Sedov profile: the closed-form solution needs 1 < gamma < 2, got gamma = " +
                          format_real(gamma));
  const double g = gamma;
  a_ = 5.0 * (g + 1.0) / 4.0;
  b_ = (g + 1.0) / (g - 1.0);
  c_ = 5.0 * g / 2.0;
  d_ = 5.0 * (g + 1.0) / (7.0 - g);
  e_ = (3.0 * g - 1.0) / 2.0;
  alpha0_ = 0.4;
  alpha2_ = -(g - 1.0) / (2.0 * g + 1.0);
  alpha1_ = 5.0 * g / (3.0 * g - 1.0) * (6.0 * (2.0 - g) / (25.0 * g) - alpha2_);
  alpha3_ = 3.0 / (2.0 * g + 1.0);
  alpha4_ = 5.0 * alpha1_ / (2.0 - g);
  alpha5_ = -2.0 / (2.0 - g);
  v0_ = 2.0 / (5.0 * g);
  v2_ = 4.0 / (5.0 * (g + 1.0));
  // xi(delta) rises monotonically from 0 to 1: bisect in log(delta) for each table point.
  constexpr std::size_t kIntervals = 4096;
  table_.resize(kIntervals + 1);
  const double log_hi = std::log(delta_max()), log_lo = log_hi - 700.0;
  for (std::size_t k = 0; k <= kIntervals; ++k) {
    const double xi = static_cast<double>(k) / kIntervals;
    if (k == kIntervals) {
      table_[k] = b_;
      continue;
    }
    double lo = log_lo, hi = log_hi;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (at(std::exp(mid)).xi < xi ? lo : hi) = mid;
    }
    table_[k] = b_ * at(std::exp(0.5 * (lo + hi))).density;
  }
}

SedovProfile::State SedovProfile::at(double delta) const {
  const double v = v0_ + delta;
  // x2 = b (c V - 1) = b c delta, since c V0 = 1: exact near the centre, where delta is tiny.
  const double x1 = a_ * v, x2 = b_ * c_ * delta, x3 = d_ * (1.0 - e_ * v), x4 = b_ * (1.0 - c_ * v / gamma_);
  State s;
  s.xi = std::pow(x1, -alpha0_) * std::pow(x2, -alpha2_) * std::pow(x3, -alpha1_);
  s.density = std::pow(x2, alpha3_) * std::pow(x3, alpha4_) * std::pow(x4, alpha5_);
  s.velocity = x1 * s.xi;
  s.pressure = std::pow(x1, 3.0 * alpha0_) * std::pow(x3, alpha4_ - 2.0 * alpha1_) * std::pow(x4, 1.0 + alpha5_);
  return s;
}

double SedovProfile::density_ratio(double xi) const {
  if (!(xi < 1.0)) return 1.0;  // also NaN: the undisturbed gas
  if (!(xi > 0.0)) return table_.front();
  const double f = xi * static_cast<double>(table_.size() - 1);
  const auto k = std::min(table_.size() - 2, static_cast<std::size_t>(f));
  const double w = f - static_cast<double>(k);
  return table_[k] + w * (table_[k + 1] - table_[k]);
}

double sedov_xi0(double gamma) {
  const SedovProfile p(gamma);
  // In units R = 1, t = 1, rho = 1 (dR/dt = 2/5): E = alpha, and xi0 = alpha^(-1/5). The
  // integrand in r, sampled at log-spaced delta (dense near the centre, where r -> 0 slowly),
  // trapezoids, plus the small central sphere below the first sample (p ~ constant there).
  const double g = gamma, us = 0.4, rho2 = (g + 1.0) / (g - 1.0), v2 = 2.0 / (g + 1.0) * us,
               p2 = 2.0 / (g + 1.0) * us * us;
  constexpr double kPi = 3.14159265358979323846;
  auto integrand = [&](const SedovProfile::State& s) {
    const double v = v2 * s.velocity;
    return (0.5 * rho2 * s.density * v * v + p2 * s.pressure / (g - 1.0)) * 4.0 * kPi * s.xi * s.xi;
  };
  constexpr int kSamples = 200000;
  const double log_hi = std::log(p.delta_max()), log_lo = log_hi - 35.0;
  SedovProfile::State prev = p.at(std::exp(log_lo));
  double energy = p2 * prev.pressure / (g - 1.0) * 4.0 / 3.0 * kPi * prev.xi * prev.xi * prev.xi;
  for (int k = 1; k <= kSamples; ++k) {
    const SedovProfile::State s = p.at(std::exp(log_lo + (log_hi - log_lo) * k / kSamples));
    energy += 0.5 * (integrand(prev) + integrand(s)) * (s.xi - prev.xi);
    prev = s;
  }
  return std::pow(energy, -0.2);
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
