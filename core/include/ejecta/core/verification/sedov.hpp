#pragma once
// The Sedov-Taylor point explosion: the analytic shock radius and a measurement of it from
// particles (`ejecta verify sedov`).
//
// A point energy E released at t = 0 in a uniform gas of density rho drives a spherical shock at
//   R(t) = xi0 (E t^2 / rho)^(1/5)
// (L. I. Sedov, "Similarity and Dimensional Methods in Mechanics", 1959, ch. IV). The constant
// xi0 = alpha^(-1/5) comes from the energy integral alpha(gamma, geometry) of the self-similar
// solution; for gamma = 5/3 in three dimensions alpha ~ 0.494, so xi0 = 1.15167 (J. R. Kamm and
// F. X. Timmes, "On Efficient Generation of Numerically Robust Sedov Solutions", LA-UR-07-2849,
// 2007). Other gammas need their own xi0 (gamma = 1.4: xi0 ~ 1.033).
#include <span>
#include <vector>

namespace ejecta::core::verification {

inline constexpr double kSedovXi0Gamma5Over3 = 1.15167;  // 3D spherical, gamma = 5/3

// xi0 (E t^2 / rho)^(1/5) [m], for energy E [J], density rho [kg m^-3], time t [s].
// Throws sdk::InputError unless energy > 0, density > 0, time >= 0 and xi0 > 0.
double sedov_shock_radius(double energy, double density, double time, double xi0 = kSedovXi0Gamma5Over3);

// Mean density in radial bins [k w, (k+1) w), k = 0, 1, ...: empty bins have count 0 and mean 0.
struct RadialProfile {
  double bin_width = 0.0;
  std::vector<double> mean_density;
  std::vector<std::size_t> count;
  double centre(std::size_t k) const { return (static_cast<double>(k) + 0.5) * bin_width; }
};
RadialProfile radial_density_profile(std::span<const double> radius, std::span<const double> density,
                                     double bin_width);

struct ShockRadius {
  double radius = 0.0;        // refined position of the density peak [m]
  double peak_density = 0.0;  // mean density of the peak bin
  std::size_t bin = 0;        // the peak bin
  bool refined = false;       // false when a neighbour of the peak bin is missing or empty
};

// The shock radius as the radius of the bin of highest mean density, refined by the vertex of
// the parabola through that bin and its two neighbours (kept within the peak bin). `radius`
// holds each particle's distance from the explosion centre (nearest image in a periodic box).
// Throws sdk::InputError for bin_width <= 0, spans of unequal length or no particles.
ShockRadius measure_shock_radius(std::span<const double> radius, std::span<const double> density,
                                 double bin_width);

}  // namespace ejecta::core::verification
