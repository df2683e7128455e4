// Radial density profiles and the equal-mass radial remap (radial_profile.hpp has the formulas).
#include "ejecta/core/radial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::core {

std::string_view profile_name(ProfileKind k) {
  switch (k) {
    case ProfileKind::uniform: return "uniform";
    case ProfileKind::power_law: return "power-law";
    case ProfileKind::plummer: return "plummer";
  }
  return "uniform";
}

ProfileKind parse_profile_kind(std::string_view name) {
  for (ProfileKind k : {ProfileKind::uniform, ProfileKind::power_law, ProfileKind::plummer})
    if (profile_name(k) == name) return k;
  throw sdk::InputError("unknown density profile '" + std::string(name) + "' (known: uniform, power-law, plummer)");
}

DensityProfile::DensityProfile(ProfileKind kind, double radius, double mean_density, double exponent,
                               double scale_radius)
    : kind_(kind), radius_(radius), mean_density_(mean_density) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw sdk::InputError("density profile: the radius must be > 0, got " + format_real(radius) + " m");
  if (!(mean_density > 0) || !std::isfinite(mean_density))
    throw sdk::InputError("density profile: the mean density must be > 0, got " + format_real(mean_density) + " kg/m^3");
  if (kind == ProfileKind::power_law) {
    if (!(exponent >= 0.0 && exponent < 3.0))
      throw sdk::InputError("density profile: a power law rho ~ r^-n needs 0 <= n < 3 (finite mass), got n = " +
                            format_real(exponent));
    exponent_ = exponent;
  }
  if (kind == ProfileKind::plummer) {
    if (!(scale_radius > 0) || !std::isfinite(scale_radius))
      throw sdk::InputError("density profile: a Plummer sphere needs a scale radius > 0, got " +
                            format_real(scale_radius) + " m");
    scale_radius_ = scale_radius;
  }
}

double DensityProfile::mass() const {
  return mean_density_ * 4.0 / 3.0 * sdk::constants::pi * radius_ * radius_ * radius_;
}

double DensityProfile::density(double r) const {
  r = std::clamp(r, 0.0, radius_);
  switch (kind_) {
    case ProfileKind::uniform: return mean_density_;
    case ProfileKind::power_law:
      if (exponent_ == 0.0) return mean_density_;
      if (r == 0.0) return std::numeric_limits<double>::infinity();
      return mean_density_ * (3.0 - exponent_) / 3.0 * std::pow(radius_ / r, exponent_);
    case ProfileKind::plummer: {
      const double a2 = scale_radius_ * scale_radius_, big = radius_ * radius_ + a2, small = r * r + a2;
      // rho_bar a^2 (R^2 + a^2)^(3/2) / (r^2 + a^2)^(5/2), written to avoid overflow
      return mean_density_ * (a2 / small) * std::pow(big / small, 1.5);
    }
  }
  return mean_density_;
}

double DensityProfile::enclosed_mass_fraction(double r) const {
  const double x = std::clamp(r / radius_, 0.0, 1.0);
  switch (kind_) {
    case ProfileKind::uniform: return x * x * x;
    case ProfileKind::power_law: return std::pow(x, 3.0 - exponent_);
    case ProfileKind::plummer: {
      const double a2 = scale_radius_ * scale_radius_, rr = x * x * radius_ * radius_;
      const double s = rr / (rr + a2), S = radius_ * radius_ / (radius_ * radius_ + a2);
      return std::min(1.0, std::pow(s / S, 1.5));
    }
  }
  return x * x * x;
}

double DensityProfile::radius_at_mass_fraction(double q) const {
  q = std::clamp(q, 0.0, 1.0);
  switch (kind_) {
    case ProfileKind::uniform: return radius_ * std::cbrt(q);
    case ProfileKind::power_law: return radius_ * std::pow(q, 1.0 / (3.0 - exponent_));
    case ProfileKind::plummer: {
      // s = r^2/(r^2 + a^2) = S q^(2/3), S = R^2/(R^2 + a^2) < 1, so s < 1 and r = a sqrt(s/(1 - s)).
      const double a2 = scale_radius_ * scale_radius_;
      const double S = radius_ * radius_ / (radius_ * radius_ + a2);
      const double s = S * std::cbrt(q * q);
      // 1 - s = (1 - S q^(2/3)); at q = 1 it is a^2/(R^2 + a^2), exactly representable enough
      return std::min(radius_, scale_radius_ * std::sqrt(s / (1.0 - s)));
    }
  }
  return radius_ * std::cbrt(q);
}

double DensityProfile::remap(double r0) const {
  const double x = std::clamp(r0 / radius_, 0.0, 1.0);
  switch (kind_) {
    case ProfileKind::uniform: return x * radius_;
    case ProfileKind::power_law: return radius_ * std::pow(x, 3.0 / (3.0 - exponent_));
    case ProfileKind::plummer: {
      const double a2 = scale_radius_ * scale_radius_;
      const double s = radius_ * radius_ / (radius_ * radius_ + a2) * x * x;
      return std::min(radius_, scale_radius_ * std::sqrt(s / (1.0 - s)));
    }
  }
  return x * radius_;
}

double DensityProfile::node_density(double r, std::size_t nodes) const {
  const double rho = density(r);
  if (kind_ == ProfileKind::uniform || nodes == 0) return rho;
  const double q1 = 1.0 / static_cast<double>(nodes);
  const double x1 = radius_at_mass_fraction(q1) / radius_;
  const double cap = mean_density_ * q1 / (x1 * x1 * x1);  // (M/N) / (4/3 pi r_1^3)
  return std::min(rho, cap);
}

void remap_radially(const DensityProfile& profile, std::vector<Eigen::Vector3d>& positions) {
  if (profile.kind() == ProfileKind::uniform) return;
  for (auto& x : positions) {
    const double r0 = x.norm();
    if (r0 > 0.0) x *= profile.remap(r0) / r0;
  }
}

}  // namespace ejecta::core
