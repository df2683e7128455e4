#pragma once
// Radial density profiles of spherical bodies (bodies.NAME.profile), and the radial remap that
// gives equal-mass nodes placed in a uniform sphere the profile's density.
//
// A body of radius R and mean density rho_bar (so its mass M = rho_bar 4/3 pi R^3 is that of the
// uniform body) has one of:
//   uniform    rho(r) = rho_bar,                                  M(<r)/M = (r/R)^3
//   power-law  rho(r) = rho_bar (3 - n)/3 (R/r)^n, 0 <= n < 3,    M(<r)/M = (r/R)^(3 - n)
//              (n = 1 is the Evrard (1988) collapse test, rho = M / (2 pi R^2 r))
//   plummer    rho(r) = rho_bar a^2 (R^2 + a^2)^(3/2) / (r^2 + a^2)^(5/2), truncated at R,
//                                                                  M(<r)/M = [r^2 (R^2 + a^2) / (R^2 (r^2 + a^2))]^(3/2)
//              (Plummer 1911 with scale radius a; the untruncated sphere has mass
//              M (R^2 + a^2)^(3/2) / R^3, and rho(R) = rho_bar a^2 / (R^2 + a^2)).
//   tabulated  rho(r) and M(<r) given at radii 0 = r_0 < ... < r_n = R (a hydrostatic body:
//              hydrostatic.hpp), interpolated linearly; rho_bar = M(<R) / (4/3 pi R^3).
//
// Remap. The placer fills the uniform sphere; its nodes have equal masses M/N, so the fraction of
// them inside r0 is (r0/R)^3. Moving each node radially to the r with M(<r)/M = (r0/R)^3 keeps
// that fraction and gives the nodes the profile's mass distribution. (The seed says only that the
// A3 profile "can then be inverted ... to yield a density profile that can be used for initial
// SPH node placement"; how nodes follow it is not stated, and this equal-mass remap is ours.) In closed form:
//   power-law  r = R (r0/R)^(3/(3 - n))
//   plummer    with x = r0/R and S = R^2/(R^2 + a^2): s = S x^2 = r^2/(r^2 + a^2), so
//              r = a sqrt(s / (1 - s))
// The remap keeps directions, so the lattice's angular structure survives (nodes pack more
// densely towards the centre, less densely outside).
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ejecta::core {

enum class ProfileKind { uniform, power_law, plummer, tabulated };

// "uniform", "power-law", "plummer" (the scenario's spelling) and back; an unknown name throws
// sdk::InputError. A tabulated profile is not named in scenarios (bodies get one from
// `hydrostatic:`); its name is "tabulated".
std::string_view profile_name(ProfileKind k);
ProfileKind parse_profile_kind(std::string_view name);

class DensityProfile {
 public:
  // Throws sdk::InputError for radius <= 0, mean_density <= 0, an exponent outside [0, 3) (power
  // law) or a scale radius <= 0 (Plummer). Unused arguments are ignored.
  DensityProfile(ProfileKind kind, double radius, double mean_density, double exponent = 1.0,
                 double scale_radius = 0.0);
  // A tabulated profile: radii ascending from 0 to R, with the density and the enclosed mass
  // (non-decreasing, from 0) at each. Throws sdk::InputError for fewer than two points, radii
  // that do not start at 0 or do not ascend, or a negative density.
  static DensityProfile tabulated(std::vector<double> radius, std::vector<double> density,
                                  std::vector<double> enclosed_mass);

  ProfileKind kind() const { return kind_; }
  double radius() const { return radius_; }
  double mean_density() const { return mean_density_; }
  double mass() const;  // rho_bar 4/3 pi R^3

  // rho(r) [kg m^-3] for 0 <= r <= R (clamped to R beyond); +inf at r = 0 for a power law n > 0.
  double density(double r) const;
  // M(<r) / M, in [0, 1].
  double enclosed_mass_fraction(double r) const;
  // The inverse: the radius holding the fraction q in [0, 1] of the mass.
  double radius_at_mass_fraction(double q) const;
  // Where a node at r0 of the uniform sphere goes: radius_at_mass_fraction((r0/R)^3).
  double remap(double r0) const;

  // The density given to a node at r of a body of `nodes` equal-mass nodes: rho(r), but at most
  // the mean density of the sphere that holds one node's mass, (M/N) / (4/3 pi r_1^3) with
  // M(<r_1) = M/N. This keeps the central node of a cusp (rho -> inf as r -> 0) finite while
  // leaving every other node at rho(r): for a power law rho(r) exceeds the cap only for
  // r < r_1 ((3 - n)/3)^(1/n), inside the first node's own sphere.
  double node_density(double r, std::size_t nodes) const;

 private:
  struct Table {
    std::vector<double> r, rho, m;  // m: M(<r) / M
  };
  // Linear interpolation in the table: the value of `column` at r (clamped to [0, R]).
  double interpolate(const std::vector<double>& column, double r) const;

  ProfileKind kind_;
  double radius_, mean_density_, exponent_ = 0.0, scale_radius_ = 0.0;
  std::shared_ptr<const Table> table_;  // tabulated only; shared, so copies stay cheap
};

// Moves each position (relative to the body's centre, as a placer returns them) radially to
// profile.remap(|x|), keeping its direction. A node beyond the radius goes to the surface; a
// node at the centre stays there. Uniform profiles leave the positions untouched.
void remap_radially(const DensityProfile& profile, std::vector<Eigen::Vector3d>& positions);

}  // namespace ejecta::core
