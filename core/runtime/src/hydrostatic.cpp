// Hydrostatic-equilibrium profiles of a self-gravitating sphere (hydrostatic.hpp has the
// equations): the seed's first-order A3 profile and the exact structure by shooting on the mass.
#include "ejecta/core/hydrostatic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"

namespace ejecta::core {

namespace {

using sdk::format_number;
constexpr double kPi = sdk::constants::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// rho(P, u) at fixed u, for P >= 0. One virtual EOS call per evaluation; each root is seeded by
// linear extrapolation from the previous root with the last secant slope dP/drho, so a profile
// walked in small pressure steps needs 2-3 evaluations per root. Secant steps are kept inside the
// bracket [lo, hi] (P(lo) < target < P(hi)); a step that leaves it, or slow progress, bisects.
class Inverter {
 public:
  Inverter(const sdk::Eos& eos, double u) : eos_(eos), u_(u) { find_surface_density(); }

  double pressure(double rho) {
    ++calls;
    double p = 0, c = 0;
    eos_.evaluate_one(rho, u_, p, c);
    return p;
  }
  // The zero-pressure density: the largest rho with P(rho, u) <= 0 (to 1e-15 relative).
  double surface_density() const { return rho_s_; }

  // rho with P(rho, u) = target; target <= 0 gives the zero-pressure density. NaN when no
  // density up to 1e6 times the zero-pressure density reaches the target, or no convergence.
  double density(double target) {
    if (!(target > 0)) return rho_s_;
    double lo = rho_s_, hi = kInf;
    double x = last_rho_ + (target - last_p_) / slope_;
    if (!(x > lo) || !std::isfinite(x)) x = lo * (1 + 1e-12) + target / slope_;
    double xp = kNaN, fp = kNaN, s = slope_;
    bool local_slope = false;  // s from two evaluations of this root (not the cached slope)
    int secant_steps = 0;
    for (int it = 0; it < 200; ++it) {
      const double fx = pressure(x) - target;
      if (!std::isfinite(fx)) return kNaN;
      if (fx == 0) return accept(x, target);
      if (fx < 0) lo = x;
      else hi = x;
      if (std::isfinite(hi) && hi - lo <= 1e-15 * hi) return accept(x, target);
      // A chord over nearly coincident points is rounding noise: keep the previous slope then.
      if (std::isfinite(xp) && std::abs(x - xp) > 1e-10 * x) {
        const double s2 = (fx - fp) / (x - xp);
        if (s2 > 0 && std::isfinite(s2)) s = s2, local_slope = true;
      }
      double xn = x - fx / s;
      bool secant = true;
      if (std::isfinite(hi)) {
        if (!(xn > lo && xn < hi) || ++secant_steps > 12) xn = 0.5 * (lo + hi), secant = false;
      } else {
        if (lo > rho_cap_) return kNaN;
        if (!(xn > lo) || !std::isfinite(xn)) xn = 2 * lo, secant = false;
        if (xn > 4 * lo) xn = 4 * lo, secant = false;  // expand at most x4 per step until bracketed
      }
      // Secant convergence is superlinear: once a step with a slope measured on this root is
      // below 1e-13 x, the error left after it is far below that. With the slope cached from the
      // previous roots (a chord over >= 1e-10 relative, so not rounding noise; good to ~1 % along
      // a profile), a step below 1e-14 x leaves an error below ~1e-15 x.
      if (secant && std::abs(xn - x) <= (local_slope ? 1e-13 : 1e-14) * x) {
        slope_ = s;
        return accept(xn, target);
      }
      xp = x, fp = fx, x = xn;
    }
    return kNaN;
  }

  std::int64_t calls = 0;

 private:
  double accept(double rho, double target) {
    last_rho_ = rho, last_p_ = target;
    return rho;
  }

  void find_surface_density() {
    const double r0 = eos_.reference_density();
    const double start = (r0 > 0 && std::isfinite(r0)) ? r0 : 1.0;
    double lo = start, hi = lo;
    const std::string at_u = " at u = " + format_number(u_) + " J/kg";
    if (!(pressure(lo) > 0)) {
      hi = 2 * lo;
      for (int k = 0; !(pressure(hi) > 0); ++k) {
        if (k > 60)
          throw sdk::RuntimeError("no hydrostatic equilibrium: the equation of state gives no positive pressure" + at_u +
                                  " for densities up to " + format_number(hi) + " kg/m^3");
        lo = hi, hi *= 2;
      }
    } else {
      // Walk down from rho0 in steps of 5 % (then halving below 1e-3 rho0), so that a narrow
      // window of P <= 0 is not stepped over; the first density with P <= 0 is the surface.
      lo = 0.95 * hi;
      while (pressure(lo) > 0) {
        if (lo < 1e-12 * start)
          throw sdk::RuntimeError("no hydrostatic equilibrium: the pressure stays positive" + at_u + " down to rho = " +
                                  format_number(lo) + " kg/m^3 (P = " + format_number(pressure(lo)) +
                                  " Pa): the material has no zero-pressure density at this internal energy, so the "
                                  "body has no surface (lower internal_energy)");
        hi = lo, lo *= (lo > 1e-3 * start ? 0.95 : 0.5);
      }
    }
    while (hi - lo > 1e-15 * hi) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      if (pressure(mid) > 0) hi = mid;
      else lo = mid;
    }
    rho_s_ = lo;
    rho_cap_ = 1e6 * rho_s_;
    // Initial slope dP/drho just above the surface density.
    const double d = 1e-6 * rho_s_;
    slope_ = (pressure(rho_s_ + d) - std::max(pressure(rho_s_), 0.0)) / d;
    if (!(slope_ > 0) || !std::isfinite(slope_)) slope_ = std::max(pressure(hi), 1.0) / std::max(hi - lo, 1e-300);
    last_rho_ = rho_s_, last_p_ = 0;
  }

  const sdk::Eos& eos_;
  double u_;
  double rho_s_ = 0, rho_cap_ = 0, slope_ = 1, last_rho_ = 0, last_p_ = 0;
};

std::vector<double> uniform_grid(double R, int n) {
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) r[i] = R * static_cast<double>(i) / static_cast<double>(n - 1);
  r.back() = R;
  return r;
}

// ---- first-order: the seed's eq. A3 --------------------------------------------------------

struct FirstOrder {
  std::vector<double> density, pressure, enclosed_mass;
  double mean_density = 0;  // M / (4/3 pi R^3) of this profile
  bool ok = false;
  double failed_pressure = 0;
};

// One evaluation of the A3 map: the profile for the given rho_bar and the mean density it has.
// p(r) = (2 pi / 3) G rho_bar^2 (a^2 - r^2)   (seed, Appendix A, eq. A3), rho(r) = rho(p(r), u);
// M by Simpson's rule on each interval with the density at its midpoint (p is known in closed
// form there), so the mass is fourth-order accurate in the grid spacing.
FirstOrder first_order_map(Inverter& inv, const std::vector<double>& r, double rho_bar, double G) {
  const int n = static_cast<int>(r.size());
  const double R = r.back(), h = R / (n - 1), c = 2.0 * kPi / 3.0 * G * rho_bar * rho_bar;
  FirstOrder f;
  f.density.assign(n, 0.0), f.pressure.assign(n, 0.0), f.enclosed_mass.assign(n, 0.0);
  std::vector<double> mid(n - 1, 0.0);
  for (int i = n - 1; i >= 0; --i) {  // surface inward: each root seeded from its neighbour
    if (i < n - 1) {
      const double rm = r[i] + 0.5 * h, pm = c * (R * R - rm * rm);
      mid[i] = inv.density(pm);
      if (!std::isfinite(mid[i])) return f.failed_pressure = pm, f;
    }
    f.pressure[i] = i == n - 1 ? 0.0 : c * (R * R - r[i] * r[i]);
    f.density[i] = inv.density(f.pressure[i]);
    if (!std::isfinite(f.density[i])) return f.failed_pressure = f.pressure[i], f;
  }
  for (int i = 0; i < n - 1; ++i) {
    const double rm = r[i] + 0.5 * h;
    f.enclosed_mass[i + 1] = f.enclosed_mass[i] + 4.0 * kPi * h / 6.0 *
                                                      (r[i] * r[i] * f.density[i] + 4 * rm * rm * mid[i] +
                                                       r[i + 1] * r[i + 1] * f.density[i + 1]);
  }
  f.mean_density = f.enclosed_mass.back() / (4.0 / 3.0 * kPi * R * R * R);
  f.ok = true;
  return f;
}

// rho_bar = g(rho_bar), g(x) = M[rho(p_A3(x))] / V: secant on F(x) = g(x) - x, from
// x0 = rho(p = 0, u) and x1 = g(x0), falling back to the plain fixed-point step x <- g(x) when a
// secant step is not usable.
FirstOrder solve_first_order(Inverter& inv, const std::vector<double>& r, double G, int& iterations,
                             std::string& why) {
  const double rho_s = inv.surface_density(), R = r.back();
  auto fail_root = [&](const FirstOrder& f, double x) {
    why = "at rho_bar = " + format_number(x) + " kg/m^3 the A3 pressure " + format_number(f.failed_pressure) +
          " Pa exceeds what the equation of state reaches (density above " + format_number(1e6 * rho_s) + " kg/m^3)";
  };
  double x0 = rho_s;
  FirstOrder f0 = first_order_map(inv, r, x0, G);
  ++iterations;
  if (!f0.ok) return fail_root(f0, x0), f0;
  double F0 = f0.mean_density - x0, x1 = f0.mean_density;
  for (int it = 0; it < 100; ++it) {
    FirstOrder f1 = first_order_map(inv, r, x1, G);
    ++iterations;
    if (!f1.ok) return fail_root(f1, x1), f1;
    const double F1 = f1.mean_density - x1;
    if (std::abs(F1) <= 1e-13 * x1) return f1;
    double xn = x1 - F1 * (x1 - x0) / (F1 - F0);
    const double step_fp = f1.mean_density;
    if (!std::isfinite(xn) || xn < rho_s || xn > 2 * std::max(step_fp, x1)) xn = step_fp;
    if (xn > 1e4 * rho_s) {
      why = "the mean density grows without bound (rho_bar = " + format_number(xn) + " kg/m^3 after " +
            std::to_string(iterations) + " iterations, zero-pressure density " + format_number(rho_s) +
            " kg/m^3, A3 central pressure " + format_number(2 * kPi / 3 * G * xn * xn * R * R) + " Pa)";
      return FirstOrder{};
    }
    x0 = x1, F0 = F1, x1 = xn;
  }
  why = "the fixed point rho_bar = M/(4/3 pi R^3) did not converge in " + std::to_string(iterations) +
        " iterations (rho_bar = " + format_number(x1) + " kg/m^3, last change " + format_number(std::abs(F0)) +
        " kg/m^3; zero-pressure density " + format_number(rho_s) +
        " kg/m^3): the body is too compressible for the first-order approximation A3";
  return FirstOrder{};
}

// ---- exact: RK4 inward from the surface, shooting on M ------------------------------------

struct Shot {
  bool overpressure = false;  // a pressure beyond what the EOS reaches (M much too large)
  double m0 = 0;              // mass left at the centre [kg] (the shooting residual)
  double rho_c = 0, overpressure_at = 0;
  std::vector<double> pressure, density, dm;  // at the grid points; dm[i]: mass in [r_i, r_i+1]
  double f() const { return overpressure ? kInf : m0; }
};

Shot shoot(Inverter& inv, const std::vector<double>& r, double M, double G) {
  const int n = static_cast<int>(r.size());
  const double h = r.back() / (n - 1);
  Shot s;
  s.pressure.assign(n, 0.0), s.density.assign(n, 0.0), s.dm.assign(n - 1, 0.0);
  bool bad = false;
  double bad_p = 0;
  // Right-hand side at r > 0: (dP/dr, dm/dr) = (-G m rho / r^2, 4 pi r^2 rho), rho = rho(P, u).
  // Negative P (only in shots with too little mass) gives the zero-pressure density.
  auto rhs = [&](double rr, double P, double m, double& dP, double& dm, double* rho_out) {
    const double rho = inv.density(P);
    if (!std::isfinite(rho) || !std::isfinite(P)) bad = true, bad_p = P;
    if (rho_out) *rho_out = rho;
    dP = -G * m * rho / (rr * rr);
    dm = 4.0 * kPi * rr * rr * rho;
  };
  // Near the centre an RK4 step of size h at r = j h has a local error ~ G rho^2 h^5 / r^3 (the
  // right-hand side has m / r^2, whose derivatives grow like r^-k), which adds up to
  // ~ (h/R)^2 P_c: second order overall, 7e-8 P_c at 1000 samples (measured on the closed form
  // of tests/unit/test_hydrostatic.cpp). Sub-stepping the intervals below r = kSub h so that no
  // step exceeds r / kSub cuts the sum by ~kSub^2 (measured: 1.3e-11 P_c at kSub = 64), for
  // ~kSub ln(N) extra steps (+15 % EOS calls at 1000 samples).
  constexpr int kSub = 64;
  double P = 0.0, m = M;
  for (int i = n - 1; i >= 2; --i) {
    const int nsub = (i - 1 >= kSub) ? 1 : (kSub + i - 2) / (i - 1);
    const double hs = h / nsub;
    double dm_total = 0;
    for (int j = 0; j < nsub; ++j) {
      const double ri = r[i] - j * hs;
      double k1P, k1m, k2P, k2m, k3P, k3m, k4P, k4m;
      rhs(ri, P, m, k1P, k1m, j == 0 ? &s.density[i] : nullptr);
      if (j == 0) s.pressure[i] = P;
      rhs(ri - 0.5 * hs, P - 0.5 * hs * k1P, m - 0.5 * hs * k1m, k2P, k2m, nullptr);
      rhs(ri - 0.5 * hs, P - 0.5 * hs * k2P, m - 0.5 * hs * k2m, k3P, k3m, nullptr);
      rhs(ri - hs, P - hs * k3P, m - hs * k3m, k4P, k4m, nullptr);
      if (bad) break;
      const double dm = hs / 6.0 * (k1m + 2 * k2m + 2 * k3m + k4m);
      P -= hs / 6.0 * (k1P + 2 * k2P + 2 * k3P + k4P);
      m -= dm;
      dm_total += dm;
    }
    if (bad) break;
    s.dm[i - 1] = dm_total;
  }
  if (!bad) {
    s.pressure[1] = P;
    s.density[1] = inv.density(P);
    if (!std::isfinite(s.density[1])) bad = true, bad_p = P;
  }
  if (bad) {
    s.overpressure = true;
    s.overpressure_at = bad_p;
    return s;
  }
  // The innermost interval [0, h]: the centre series, rho(r) = rho_c + (rho_1 - rho_c) (r/h)^2 (rho is even in r),
  // so m(r) = 4 pi [rho_c r^3/3 + D r^5/(5 h^2)] and
  //   P_c - P_1 = int_0^h G m rho / r^2 dr = 4 pi G h^2 [rho_c^2/6 + rho_c D (1/12 + 1/20) + D^2/30],
  // with D = rho_1 - rho_c, solved for P_c by fixed-point iteration on rho_c = rho(P_c).
  const double m1 = m;
  const double P1 = s.pressure[1], rho1 = s.density[1];
  double rho_c = rho1, Pc = P1;
  for (int k = 0; k < 8; ++k) {
    const double D = rho1 - rho_c;
    Pc = P1 + 4 * kPi * G * h * h * (rho_c * rho_c / 6 + rho_c * D * (1.0 / 12 + 1.0 / 20) + D * D / 30);
    const double next = inv.density(Pc);
    if (!std::isfinite(next)) {
      s.overpressure = true, s.overpressure_at = Pc;
      return s;
    }
    const bool done = std::abs(next - rho_c) <= 1e-15 * next;
    rho_c = next;
    if (done) break;
  }
  s.dm[0] = 4 * kPi * h * h * h * (rho_c / 3 + (rho1 - rho_c) / 5);
  s.m0 = m1 - s.dm[0];
  s.pressure[0] = Pc, s.density[0] = rho_c, s.rho_c = rho_c;
  return s;
}

HydrostaticProfile solve_exact(Inverter& inv, const std::vector<double>& r, double G, double M_guess,
                               int& iterations, double& residual) {
  const double R = r.back(), V = 4.0 / 3.0 * kPi * R * R * R, rho_s = inv.surface_density();
  auto run = [&](double M) {
    ++iterations;
    return shoot(inv, r, M, G);
  };
  const double tol = 1e-13;  // |m(0)| <= tol M (m(0) is M minus a sum of N increments: ~1e-15 M noise)
  Shot best;
  double Ma = M_guess;
  Shot sa = run(Ma);
  double fa = sa.f();
  auto converged = [&](const Shot& s, double M) { return !s.overpressure && std::abs(s.m0) <= tol * M; };
  double Mb = 0, fb = 0;
  Shot sb;
  bool have_result = converged(sa, Ma);
  Shot* result = &sa;
  double M_result = Ma;
  if (!have_result) {
    // Bracket the root. The residual m(0) = M - int 4 pi r^2 rho dr rises with slope ~1 in M
    // (slightly less: the extra mass compresses the body), so a first secant-like step of
    // 1.05 |m(0)| overshoots the root a little; then widen geometrically.
    double step = sa.overpressure ? 1e-3 * Ma : 1.05 * std::abs(fa);
    step = std::max(step, 1e-9 * Ma);
    const double dir = fa > 0 ? -1.0 : 1.0;
    for (int k = 0;; ++k) {
      Mb = Ma + dir * step;
      if (Mb <= 0) Mb = 0.5 * Ma;
      sb = run(Mb);
      fb = sb.f();
      if (converged(sb, Mb)) {
        have_result = true, result = &sb, M_result = Mb;
        break;
      }
      if ((fb > 0) != (fa > 0)) break;
      if (k > 60 || Mb > 1e6 * rho_s * V || Mb < 1e-12 * M_guess)
        throw sdk::RuntimeError(
            "no hydrostatic equilibrium: the mass left at the centre, m(0), keeps the sign of " +
            std::string(fa > 0 ? "an excess" : "a deficit") + " for every total mass tried from " +
            format_number(M_guess) + " to " + format_number(Mb) + " kg (uniform zero-pressure mass " +
            format_number(rho_s * V) + " kg)");
      Ma = Mb, sa = std::move(sb), fa = fb;
      step *= 4;
    }
  }
  if (!have_result) {
    // Illinois regula falsi on [Ma, Mb] (f(Ma) and f(Mb) of opposite signs), bisection when one
    // end is an overpressure shot (f = +inf) or the interpolated point is not inside.
    double lo = Ma, flo = fa, hi = Mb, fhi = fb;
    Shot slo = std::move(sa), shi = std::move(sb);
    int side = 0;
    for (int it = 0; it < 200; ++it) {
      double Mc = (std::isfinite(flo) && std::isfinite(fhi)) ? (lo * fhi - hi * flo) / (fhi - flo) : 0.5 * (lo + hi);
      if (!(Mc > std::min(lo, hi) && Mc < std::max(lo, hi))) Mc = 0.5 * (lo + hi);
      Shot sc = run(Mc);
      const double fc = sc.f();
      if (converged(sc, Mc)) {
        best = std::move(sc), result = &best, M_result = Mc, have_result = true;
        break;
      }
      if ((fc > 0) == (fhi > 0)) {
        hi = Mc, fhi = fc, shi = std::move(sc);
        if (side == 1 && std::isfinite(flo)) flo *= 0.5;
        side = 1;
      } else {
        lo = Mc, flo = fc, slo = std::move(sc);
        if (side == -1 && std::isfinite(fhi)) fhi *= 0.5;
        side = -1;
      }
      if (std::abs(hi - lo) <= 4e-16 * std::abs(hi)) {
        // The bracket has collapsed without the residual vanishing: m(0) jumps across it.
        const Shot& s = std::isfinite(fhi) ? shi : slo;
        if (!s.overpressure && std::abs(s.m0) <= 1e-10 * hi) {
          best = s, result = &best, M_result = hi, have_result = true;
          break;
        }
        throw sdk::RuntimeError(
            "no hydrostatic equilibrium: the mass left at the centre jumps from " + format_number(flo) + " kg to " +
            (std::isfinite(fhi) ? format_number(fhi) + " kg" : std::string("a pressure beyond the EOS's reach")) +
            " at total mass M = " + format_number(hi) + " kg (" + format_number(hi / V) +
            " kg/m^3 mean): no mass makes m(0) = 0");
      }
    }
    if (!have_result)
      throw sdk::RuntimeError("hydrostatic shooting did not converge in " + std::to_string(iterations) +
                              " integrations (mass bracket " + format_number(lo) + " to " + format_number(hi) + " kg)");
  }
  const Shot& s = *result;
  residual = std::abs(s.m0) / M_result;
  const int n = static_cast<int>(r.size());
  HydrostaticProfile p;
  p.r = r;
  p.pressure = s.pressure;
  p.density = s.density;
  p.enclosed_mass.assign(n, 0.0);
  for (int i = 0; i < n - 1; ++i) p.enclosed_mass[i + 1] = p.enclosed_mass[i] + s.dm[i];
  // A shot can balance m(0) = 0 through a region of negative pressure (an EOS that cannot hold
  // the body up: it sags to tension and back); that is not an equilibrium.
  const double Pc = s.pressure[0];
  for (int i = 0; i < n; ++i) {
    if (s.pressure[i] < -1e-12 * Pc || (i > 0 && s.pressure[i] > s.pressure[i - 1] * (1 + 1e-12) + 1e-12 * Pc))
      throw sdk::RuntimeError("no hydrostatic equilibrium: the only mass with m(0) = 0 (M = " + format_number(M_result) +
                              " kg) gives a pressure that is not decreasing outward (P = " +
                              format_number(s.pressure[i]) + " Pa at r = " + format_number(r[i]) +
                              " m, central P = " + format_number(Pc) + " Pa)");
    p.pressure[i] = std::max(p.pressure[i], 0.0);
  }
  return p;
}

// Fritsch-Carlson monotone cubic (the PCHIP slopes) at x, from the samples (xs, ys).
double pchip(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  const std::size_t n = xs.size();
  if (n == 0) return kNaN;
  if (n == 1 || x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  std::size_t k = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
  k = std::min(k, n - 2);
  auto hh = [&](std::size_t i) { return xs[i + 1] - xs[i]; };
  auto del = [&](std::size_t i) { return (ys[i + 1] - ys[i]) / hh(i); };
  auto slope = [&](std::size_t i) -> double {
    if (n == 2) return del(0);
    if (i == 0 || i == n - 1) {
      const std::size_t a = i == 0 ? 0 : n - 2, b = i == 0 ? 1 : n - 3;
      const double h0 = hh(a), h1 = hh(b), d0 = del(a), d1 = del(b);
      double d = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
      if ((d > 0) != (d0 > 0) || d0 == 0) d = 0;
      else if ((d0 > 0) != (d1 > 0) && std::abs(d) > 3 * std::abs(d0)) d = 3 * d0;
      return d;
    }
    const double d0 = del(i - 1), d1 = del(i);
    if (d0 == 0 || d1 == 0 || (d0 > 0) != (d1 > 0)) return 0.0;
    const double w1 = 2 * hh(i) + hh(i - 1), w2 = hh(i) + 2 * hh(i - 1);
    return (w1 + w2) / (w1 / d0 + w2 / d1);
  };
  const double h = hh(k), t = (x - xs[k]) / h, t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * ys[k] + (t3 - 2 * t2 + t) * h * slope(k) + (-2 * t3 + 3 * t2) * ys[k + 1] +
         (t3 - t2) * h * slope(k + 1);
}

}  // namespace

std::string_view hydrostatic_name(HydrostaticMethod m) {
  switch (m) {
    case HydrostaticMethod::none: return "none";
    case HydrostaticMethod::first_order: return "first-order";
    case HydrostaticMethod::exact: return "exact";
  }
  return "none";
}

HydrostaticMethod parse_hydrostatic(std::string_view name) {
  for (HydrostaticMethod m : {HydrostaticMethod::none, HydrostaticMethod::first_order, HydrostaticMethod::exact})
    if (hydrostatic_name(m) == name) return m;
  throw sdk::InputError(unknown_name("hydrostatic method", name, {"none", "first-order", "exact"}));
}

double HydrostaticProfile::density_at(double x) const { return pchip(r, density, x); }
double HydrostaticProfile::pressure_at(double x) const { return pchip(r, pressure, x); }
double HydrostaticProfile::enclosed_mass_at(double x) const { return pchip(r, enclosed_mass, x); }

HydrostaticProfile hydrostatic_profile(const HydrostaticRequest& q) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string where = "hydrostatic profile: ";
  if (!(q.radius > 0) || !std::isfinite(q.radius))
    throw sdk::InputError(where + "the radius must be positive and finite (got " + format_number(q.radius) + " m)");
  if (!q.eos) throw sdk::InputError(where + "no equation of state (the body needs a material)");
  if (q.method == HydrostaticMethod::none)
    throw sdk::InputError(where + "method 'none' builds no profile (use 'first-order' or 'exact')");
  if (q.samples < 16)
    throw sdk::InputError(where + "samples must be at least 16 (got " + std::to_string(q.samples) + ")");
  if (!(q.internal_energy >= 0) || !std::isfinite(q.internal_energy))
    throw sdk::InputError(where + "the internal energy must be finite and >= 0 (got " +
                          format_number(q.internal_energy) + " J/kg)");
  if (!(q.G > 0) || !std::isfinite(q.G))
    throw sdk::InputError(where + "G must be positive and finite (got " + format_number(q.G) + ")");

  Inverter inv(*q.eos, q.internal_energy);
  const std::vector<double> r = uniform_grid(q.radius, q.samples);
  const double R = q.radius, V = 4.0 / 3.0 * kPi * R * R * R;

  int fo_iterations = 0;
  std::string fo_why;
  FirstOrder fo = solve_first_order(inv, r, q.G, fo_iterations, fo_why);

  HydrostaticProfile p;
  if (q.method == HydrostaticMethod::first_order) {
    if (!fo.ok)
      throw sdk::RuntimeError("no first-order (A3) hydrostatic profile for R = " + format_number(R) + " m: " + fo_why +
                              "; try hydrostatic: exact");
    p.r = r;
    p.density = std::move(fo.density);
    p.pressure = std::move(fo.pressure);
    p.enclosed_mass = std::move(fo.enclosed_mass);
    p.iterations = fo_iterations;
  } else {
    // The first-order mass is the initial guess; without one (A3 has no fixed point for a very
    // compressible body), the zero-pressure uniform sphere.
    const double M_guess = fo.ok ? fo.enclosed_mass.back() : inv.surface_density() * V;
    int iterations = 0;
    double residual = 0;
    p = solve_exact(inv, r, q.G, M_guess, iterations, residual);
    p.iterations = iterations;
    p.centre_mass_residual = residual;
  }
  p.method = q.method;
  p.radius = R;
  p.mass = p.enclosed_mass.back();
  p.mean_density = p.mass / V;
  p.central_pressure = p.pressure.front();
  p.central_density = p.density.front();
  p.surface_density = p.density.back();
  p.eos_calls = inv.calls;
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

}  // namespace ejecta::core
