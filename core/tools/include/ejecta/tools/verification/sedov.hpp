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
//
// The flow behind the shock is the self-similar solution itself, in the closed parametric form
// of Kamm & Timmes (2007, the "standard" case: spherical, j = 3, uniform ambient density,
// w = 0): a parameter V runs from V0 = 2 / (5 gamma) at the centre to V2 = 4 / (5 (gamma + 1))
// at the shock, and with x1 = a V, x2 = b (c V - 1), x3 = d (1 - e V), x4 = b (1 - c V / gamma)
// (a = 5 (gamma + 1) / 4, b = (gamma + 1) / (gamma - 1), c = 5 gamma / 2, d = 5 (gamma + 1) /
// (7 - gamma), e = (3 gamma - 1) / 2)
//   r / R       = x1^-alpha0 x2^-alpha2 x3^-alpha1
//   rho / rho2  = x2^alpha3 x3^alpha4 x4^alpha5                    rho2 = rho (gamma + 1) / (gamma - 1)
//   v / v2      = x1 r / R                                          v2 = 2 / (gamma + 1) dR/dt
//   p / p2      = x1^(3 alpha0) x3^(alpha4 - 2 alpha1) x4^(1 + alpha5)   p2 = 2 / (gamma + 1) rho (dR/dt)^2
// with alpha0 = 2/5, alpha2 = -(gamma - 1) / (2 gamma + 1), alpha1 = 5 gamma / (3 gamma - 1)
// (6 (2 - gamma) / (25 gamma) - alpha2), alpha3 = 3 / (2 gamma + 1), alpha4 = 5 alpha1 / (2 - gamma),
// alpha5 = -2 / (2 - gamma). The energy integral of this flow gives xi0 (sedov_xi0: 1.15167 for
// gamma = 5/3), which tests/unit/test_sedov_profile.cpp checks.
#include <span>
#include <vector>

namespace ejecta::core::verification {

inline constexpr double kSedovXi0Gamma5Over3 = 1.15167;  // 3D spherical, gamma = 5/3

// xi0 (E t^2 / rho)^(1/5) [m], for energy E [J], density rho [kg m^-3], time t [s].
// Throws sdk::InputError unless energy > 0, density > 0, time >= 0 and xi0 > 0.
double sedov_shock_radius(double energy, double density, double time, double xi0 = kSedovXi0Gamma5Over3);

// The self-similar profile of a gamma-law gas, 1 < gamma < 2 (the closed form above is singular
// at gamma = 2). Throws sdk::InputError for another gamma.
class SedovProfile {
 public:
  explicit SedovProfile(double gamma);
  double gamma() const { return gamma_; }
  // rho / rho_ambient at xi = r / R_shock: (gamma + 1) / (gamma - 1) just behind the shock,
  // falling to 0 at the centre; 1 for xi >= 1 (the undisturbed gas). Linear interpolation in a
  // table of 4096 intervals in xi, each point solved for to machine precision.
  double density_ratio(double xi) const;
  // The flow at the parameter V = V0 + delta (delta in (0, V2 - V0]), in units of the post-shock
  // state: xi = r / R, rho / rho2, v / v2, p / p2.
  struct State {
    double xi, density, velocity, pressure;
  };
  State at(double delta) const;
  double delta_max() const { return v2_ - v0_; }

 private:
  double gamma_, a_, b_, c_, d_, e_, alpha0_, alpha1_, alpha2_, alpha3_, alpha4_, alpha5_, v0_, v2_;
  std::vector<double> table_;  // rho / rho_ambient at xi = k / (size - 1)
};

// xi0 of R = xi0 (E t^2 / rho)^(1/5) from the energy integral of the profile:
// E = integral of (rho v^2 / 2 + p / (gamma - 1)) 4 pi r^2 dr. 1.15167 for gamma = 5/3.
double sedov_xi0(double gamma);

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
