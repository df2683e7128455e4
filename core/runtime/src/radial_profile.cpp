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
    case ProfileKind::tabulated: return "tabulated";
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

DensityProfile DensityProfile::tabulated(std::vector<double> radius, std::vector<double> density,
                                         std::vector<double> enclosed_mass) {
  const std::size_t n = radius.size();
  if (n < 2 || density.size() != n || enclosed_mass.size() != n)
    throw sdk::InputError("density profile: a table needs at least two radii, with a density and an enclosed mass at each");
  if (radius[0] != 0.0)
    throw sdk::InputError("density profile: a table starts at r = 0, got " + format_real(radius[0]) + " m");
  for (std::size_t i = 1; i < n; ++i)
    if (!(radius[i] > radius[i - 1]) || !(enclosed_mass[i] >= enclosed_mass[i - 1]))
      throw sdk::InputError("density profile: radii must ascend and the enclosed mass must not decrease (at r = " +
                            format_real(radius[i]) + " m)");
  for (double rho : density)
    if (!(rho >= 0.0) || !std::isfinite(rho))
      throw sdk::InputError("density profile: a tabulated density must be finite and >= 0, got " + format_real(rho));
  const double R = radius.back(), M = enclosed_mass.back();
  DensityProfile p(ProfileKind::uniform, R, M / (4.0 / 3.0 * sdk::constants::pi * R * R * R));
  p.kind_ = ProfileKind::tabulated;
  auto t = std::make_shared<Table>();
  t->r = std::move(radius);
  t->rho = std::move(density);
  t->m = std::move(enclosed_mass);
  for (double& m : t->m) m /= M;
  t->m.back() = 1.0;
  p.table_ = std::move(t);
  return p;
}

double DensityProfile::interpolate(const std::vector<double>& column, double r) const {
  const auto& rs = table_->r;
  r = std::clamp(r, 0.0, radius_);
  const auto k = static_cast<std::size_t>(std::upper_bound(rs.begin(), rs.end(), r) - rs.begin());
  if (k >= rs.size()) return column.back();
  const double w = (r - rs[k - 1]) / (rs[k] - rs[k - 1]);
  return column[k - 1] + w * (column[k] - column[k - 1]);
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
    case ProfileKind::tabulated: return interpolate(table_->rho, r);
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
    case ProfileKind::tabulated: return interpolate(table_->m, r);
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
    case ProfileKind::tabulated: {
      // The first table point with M(<r)/M >= q, then linear between it and the one before.
      const auto& m = table_->m;
      const auto k = static_cast<std::size_t>(std::lower_bound(m.begin(), m.end(), q) - m.begin());
      if (k == 0) return 0.0;
      if (k >= m.size()) return radius_;
      const double w = (q - m[k - 1]) / (m[k] - m[k - 1]);
      return table_->r[k - 1] + w * (table_->r[k] - table_->r[k - 1]);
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
    case ProfileKind::tabulated: return radius_at_mass_fraction(x * x * x);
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
