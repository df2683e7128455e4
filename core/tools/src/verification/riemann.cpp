// The exact Riemann solver for the ideal gas: Toro (2009, 3rd edition), chapter 4. Equation
// numbers below are that edition's.
#include "ejecta/tools/verification/riemann.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::core::verification {

namespace {

// f_K(p) and its derivative for one side (eqs. 4.6, 4.7 and 4.37): a shock when p > p_K, a
// rarefaction otherwise.
struct SideFunction {
  double f, df;
};

SideFunction side_function(double p, const GasState& s, double a, double g) {
  if (p > s.p) {
    const double A = 2.0 / ((g + 1.0) * s.rho);        // A_K
    const double B = (g - 1.0) / (g + 1.0) * s.p;      // B_K
    const double q = std::sqrt(A / (p + B));
    return {(p - s.p) * q, q * (1.0 - 0.5 * (p - s.p) / (B + p))};
  }
  const double ratio = p / s.p;
  return {2.0 * a / (g - 1.0) * (std::pow(ratio, 0.5 * (g - 1.0) / g) - 1.0),
          1.0 / (s.rho * a) * std::pow(ratio, -0.5 * (g + 1.0) / g)};
}

// The adaptive initial guess of section 4.3.2 (Toro's GUESSP with Q_user = 2): the
// primitive-variable estimate (eq. 4.47) where it is safe, else the two-rarefaction (eq. 4.46)
// or two-shock (eq. 4.48) approximation.
double initial_guess(const GasState& l, const GasState& r, double al, double ar, double g) {
  const double du = r.u - l.u;
  const double p_pv = std::max(0.0, 0.5 * (l.p + r.p) - 0.125 * du * (l.rho + r.rho) * (al + ar));
  const double p_min = std::min(l.p, r.p), p_max = std::max(l.p, r.p);
  if (p_max / p_min <= 2.0 && p_min <= p_pv && p_pv <= p_max) return p_pv;
  if (p_pv < p_min) {
    const double z = 0.5 * (g - 1.0) / g;
    const double num = al + ar - 0.5 * (g - 1.0) * du;
    return std::pow(num / (al / std::pow(l.p, z) + ar / std::pow(r.p, z)), 1.0 / z);
  }
  const double gl = std::sqrt(2.0 / ((g + 1.0) * l.rho) / ((g - 1.0) / (g + 1.0) * l.p + p_pv));
  const double gr = std::sqrt(2.0 / ((g + 1.0) * r.rho) / ((g - 1.0) / (g + 1.0) * r.p + p_pv));
  return std::max((gl * l.p + gr * r.p - du) / (gl + gr), 1e-12 * p_min);
}

// rho behind a shock (eq. 4.50 / 4.57) or a rarefaction (eq. 4.53 / 4.60) into state s.
double star_density(double p_star, const GasState& s, double g) {
  const double ratio = p_star / s.p;
  if (p_star > s.p) {
    const double k = (g - 1.0) / (g + 1.0);
    return s.rho * (ratio + k) / (k * ratio + 1.0);
  }
  return s.rho * std::pow(ratio, 1.0 / g);
}

std::string state_text(const GasState& s) {
  return "(rho " + format_real(s.rho) + ", u " + format_real(s.u) + ", p " + format_real(s.p) + ")";
}

}  // namespace

ExactRiemann::ExactRiemann(GasState left, GasState right, double gamma) : l_(left), r_(right), gamma_(gamma) {
  const double g = gamma_;
  if (!(g > 1.0) || !std::isfinite(g))
    throw sdk::InputError("exact Riemann solver: gamma must be > 1, got " + format_real(g));
  for (const auto* s : {&l_, &r_})
    if (!(s->rho > 0.0) || !(s->p > 0.0) || !std::isfinite(s->rho) || !std::isfinite(s->p) || !std::isfinite(s->u))
      throw sdk::InputError("exact Riemann solver: density and pressure must be finite and > 0, got " +
                            std::string(s == &l_ ? "left " : "right ") + state_text(*s));
  a_l_ = std::sqrt(g * l_.p / l_.rho);
  a_r_ = std::sqrt(g * r_.p / r_.rho);
  // The pressure positivity condition (eq. 4.40): otherwise the solution contains a vacuum.
  if (2.0 / (g - 1.0) * (a_l_ + a_r_) <= r_.u - l_.u)
    throw sdk::InputError("exact Riemann solver: left " + state_text(l_) + " and right " + state_text(r_) +
                          " generate a vacuum (Toro eq. 4.40), which this solver does not handle");

  // Newton-Raphson on f(p) = f_L + f_R + du (eq. 4.44), stopping on the relative change of
  // eq. 4.45. f is monotone and concave (section 4.3.1), so from Toro's guess it converges in a
  // few steps; a step to p <= 0 is pulled back to a tenth of the previous p.
  const double du = r_.u - l_.u;
  double p = initial_guess(l_, r_, a_l_, a_r_, g);
  constexpr double kTolerance = 1e-14;
  constexpr int kMaxIterations = 100;
  bool converged = false;
  for (iterations_ = 1; iterations_ <= kMaxIterations; ++iterations_) {
    const SideFunction fl = side_function(p, l_, a_l_, g), fr = side_function(p, r_, a_r_, g);
    const double f = fl.f + fr.f + du;
    double next = p - f / (fl.df + fr.df);
    if (!(next > 0.0)) next = 0.1 * p;
    const double change = 2.0 * std::abs(next - p) / (next + p);
    p = next;
    if (change <= kTolerance || f == 0.0) {
      converged = true;
      break;
    }
  }
  if (!converged || !std::isfinite(p))
    throw sdk::RuntimeError("exact Riemann solver: Newton iteration for p* did not converge in " +
                            std::to_string(kMaxIterations) + " steps for left " + state_text(l_) + ", right " +
                            state_text(r_));
  p_star_ = p;
  // eq. 4.9
  u_star_ = 0.5 * (l_.u + r_.u) + 0.5 * (side_function(p, r_, a_r_, g).f - side_function(p, l_, a_l_, g).f);
  rho_star_l_ = star_density(p_star_, l_, g);
  rho_star_r_ = star_density(p_star_, r_, g);

  // Wave speeds: shocks from eqs. 4.52 and 4.59, rarefaction heads and tails from eqs. 4.55,
  // 4.62 with a*_K = a_K (p*/p_K)^((gamma-1)/(2 gamma)) (eqs. 4.54, 4.61).
  const double k1 = 0.5 * (g + 1.0) / g, k2 = 0.5 * (g - 1.0) / g;
  if (p_star_ > l_.p) {
    const double s = l_.u - a_l_ * std::sqrt(k1 * p_star_ / l_.p + k2);
    left_wave_ = {true, s, s};
  } else {
    left_wave_ = {false, l_.u - a_l_, u_star_ - a_l_ * std::pow(p_star_ / l_.p, k2)};
  }
  if (p_star_ > r_.p) {
    const double s = r_.u + a_r_ * std::sqrt(k1 * p_star_ / r_.p + k2);
    right_wave_ = {true, s, s};
  } else {
    right_wave_ = {false, r_.u + a_r_, u_star_ + a_r_ * std::pow(p_star_ / r_.p, k2)};
  }
}

// Section 4.5 (Toro's SAMPLE routine): which region xi falls in, left or right of the contact.
GasState ExactRiemann::sample(double xi) const {
  const double g = gamma_;
  const double c2 = 2.0 / (g + 1.0), cg = (g - 1.0) / (g + 1.0);
  if (xi <= u_star_) {
    if (xi <= left_wave_.head) return l_;
    if (left_wave_.shock || xi >= left_wave_.tail) return {rho_star_l_, u_star_, p_star_};
    // Inside the left fan (eq. 4.56).
    const double base = c2 + cg / a_l_ * (l_.u - xi);
    return {l_.rho * std::pow(base, 2.0 / (g - 1.0)), c2 * (a_l_ + 0.5 * (g - 1.0) * l_.u + xi),
            l_.p * std::pow(base, 2.0 * g / (g - 1.0))};
  }
  if (xi >= right_wave_.head) return r_;
  if (right_wave_.shock || xi <= right_wave_.tail) return {rho_star_r_, u_star_, p_star_};
  // Inside the right fan (eq. 4.63).
  const double base = c2 - cg / a_r_ * (r_.u - xi);
  return {r_.rho * std::pow(base, 2.0 / (g - 1.0)), c2 * (-a_r_ + 0.5 * (g - 1.0) * r_.u + xi),
          r_.p * std::pow(base, 2.0 * g / (g - 1.0))};
}

}  // namespace ejecta::core::verification
