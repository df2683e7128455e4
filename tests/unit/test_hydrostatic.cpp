// Hydrostatic-equilibrium profiles (core/hydrostatic.hpp): the seed's first-order A3 profile and
// the exact structure, checked against independent references:
//   - a nearly incompressible body: P_c -> (2 pi/3) G rho0^2 R^2 and M -> rho0 4/3 pi R^3, with the
//     first correction in eps = P0/K worked out by hand below (exact: P_c = P0 (1 + 1.2 eps),
//     M = M0 (1 + 0.4 eps); first-order A3: P_c = P0 (1 + 0.8 eps));
//   - an EOS whose structure equation is linear, P = (K/2)((rho/rho0)^2 - 1) (an n = 1 polytrope
//     shifted so that P(rho0) = 0): rho(r) = rho_c sin(kr)/(kr) in closed form;
//   - BA99 ice (Tillotson) at 1000 km: P_c, surface density, compression, both methods;
//   - the profile itself: dP/dr = -G m rho / r^2 by finite differences, m = int 4 pi r^2 rho.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "../../plugins/eos-tillotson/tillotson_eos.hpp"
#include "ejecta/core/hydrostatic.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/eos.hpp"
#include "ejecta/sdk/error.hpp"

namespace {

namespace sdk = ejecta::sdk;
using ejecta::core::hydrostatic_name;
using ejecta::core::hydrostatic_profile;
using ejecta::core::HydrostaticMethod;
using ejecta::core::HydrostaticProfile;
using ejecta::core::HydrostaticRequest;
using ejecta::core::parse_hydrostatic;
using ejecta::plugins::eos_tillotson::TillotsonEos;
using ejecta::plugins::eos_tillotson::TillotsonMaterial;
using ejecta::plugins::eos_tillotson::TillotsonOptions;

constexpr double G = sdk::constants::G, pi = sdk::constants::pi;

TillotsonEos tillotson(const char* preset, double stiffen = 1.0) {
  TillotsonOptions o;
  o.material = *TillotsonEos::preset(preset);
  o.material.A *= stiffen;
  o.material.B *= stiffen;
  o.preset = preset;
  return TillotsonEos(o);  // default pressure floor 0: no tension (the seed's study)
}

// P = K (rho/rho0 - 1): bulk modulus K at rho0; tension below rho0.
class LinearEos final : public sdk::Eos {
 public:
  LinearEos(double rho0, double K) : rho0_(rho0), K_(K) {}
  void evaluate(std::span<const double> rho, std::span<const double> u, std::span<double> p,
                std::span<double> c) const override {
    for (std::size_t i = 0; i < rho.size(); ++i) p[i] = K_ * (rho[i] / rho0_ - 1), c[i] = std::sqrt(K_ / rho0_);
  }
  double reference_density() const override { return rho0_; }

 private:
  double rho0_, K_;
};

// P = (K/2)((rho/rho0)^2 - 1): dP/drho = K rho / rho0^2, so (r^2/rho) dP/dr = (K/rho0^2) r^2 drho/dr
// and hydrostatic equilibrium d/dr[(r^2/rho) dP/dr] = -4 pi G r^2 rho becomes the linear
// (1/r^2) d/dr(r^2 drho/dr) = -k^2 rho, k^2 = 4 pi G rho0^2 / K: rho = rho_c sin(kr)/(kr).
class QuadraticEos final : public sdk::Eos {
 public:
  QuadraticEos(double rho0, double K) : rho0_(rho0), K_(K) {}
  void evaluate(std::span<const double> rho, std::span<const double> u, std::span<double> p,
                std::span<double> c) const override {
    for (std::size_t i = 0; i < rho.size(); ++i) {
      const double eta = rho[i] / rho0_;
      p[i] = 0.5 * K_ * (eta * eta - 1), c[i] = std::sqrt(K_ * std::abs(eta) / rho0_);
    }
  }
  double reference_density() const override { return rho0_; }

 private:
  double rho0_, K_;
};

HydrostaticRequest request(const sdk::Eos& eos, double R, HydrostaticMethod m, int samples = 1000) {
  HydrostaticRequest q;
  q.radius = R;
  q.eos = &eos;
  q.method = m;
  q.samples = samples;
  return q;
}

template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const sdk::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(wrong exception) ") + e.what();
  }
  return "(no error)";
}
template <class F>
std::string runtime_error(F&& f) {
  try {
    f();
  } catch (const sdk::RuntimeError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(wrong exception) ") + e.what();
  }
  return "(no error)";
}

// ---- names and bad requests ----------------------------------------------------------------

TEST(Hydrostatic, NamesRoundTripAndUnknownNameListsTheValidOnes) {
  for (auto m : {HydrostaticMethod::none, HydrostaticMethod::first_order, HydrostaticMethod::exact})
    EXPECT_EQ(parse_hydrostatic(hydrostatic_name(m)), m);
  EXPECT_EQ(hydrostatic_name(HydrostaticMethod::first_order), "first-order");
  const std::string msg = input_error([] { parse_hydrostatic("firstorder"); });
  EXPECT_NE(msg.find("'firstorder'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'first-order'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("none, first-order, exact"), std::string::npos) << msg;
}

TEST(Hydrostatic, BadRequestsAreInputErrors) {
  const TillotsonEos ice = tillotson("ice");
  auto err = [&](auto edit) {
    HydrostaticRequest q = request(ice, 1e6, HydrostaticMethod::exact);
    edit(q);
    return input_error([&] { hydrostatic_profile(q); });
  };
  EXPECT_NE(err([](auto& q) { q.radius = 0; }).find("radius must be positive"), std::string::npos);
  EXPECT_NE(err([](auto& q) { q.radius = -5; }).find("(got -5 m)"), std::string::npos);
  EXPECT_NE(err([](auto& q) { q.radius = std::numeric_limits<double>::infinity(); }).find("radius"), std::string::npos);
  EXPECT_NE(err([](auto& q) { q.eos = nullptr; }).find("no equation of state"), std::string::npos);
  EXPECT_NE(err([](auto& q) { q.method = HydrostaticMethod::none; }).find("method 'none' builds no profile"),
            std::string::npos);
  EXPECT_NE(err([](auto& q) { q.samples = 15; }).find("samples must be at least 16 (got 15)"), std::string::npos);
  EXPECT_NE(err([](auto& q) { q.internal_energy = -1; }).find("internal energy"), std::string::npos);
  EXPECT_NE(err([](auto& q) { q.G = 0; }).find("G must be positive"), std::string::npos);
  EXPECT_EQ(err([](auto& q) { q.samples = 16; }), "(no error)");
}

// ---- nearly incompressible: the uniform-sphere limit and its first correction --------------
// With K the bulk modulus and eps = P0/K, P0 = (2 pi/3) G rho0^2 R^2: to first order in eps the
// exact structure has rho = rho0 (1 + eps (1 - s^2)), s = r/R, so the mean density inside r is
// rho0 (1 + eps (1 - 3 s^2/5)) and
//   P_c = int_0^R G m rho / r^2 dr = (4 pi/3) G rho0^2 R^2 int_0^1 s (1 + eps (2 - 8 s^2/5)) ds
//       = P0 (1 + 1.2 eps),   M = M0 (1 + 0.4 eps),
// while A3 with the mean density rho0 (1 + 0.4 eps) gives P_c = P0 (1 + 0.8 eps). Tillotson ice
// with A and B scaled by 1e4 has K = A: eps = 1.24e-6, and the O(eps^2) terms are ~1e-12, so the
// coefficients 1.2, 0.4 and 0.8 must come out to well within 1e-3 (the solver's own errors are
// ~1e-12 relative in P_c and M, i.e. < 1e-6 of the eps term).

TEST(Hydrostatic, NearlyIncompressibleBodyIsTheUniformSphere) {
  const TillotsonEos eos = tillotson("ice", 1e4);
  const double rho0 = 917, R = 1e6, A = 9.47e13;
  const double P0 = 2 * pi / 3 * G * rho0 * rho0 * R * R, M0 = rho0 * 4.0 / 3.0 * pi * R * R * R, eps = P0 / A;
  for (auto m : {HydrostaticMethod::exact, HydrostaticMethod::first_order}) {
    const HydrostaticProfile p = hydrostatic_profile(request(eos, R, m));
    SCOPED_TRACE(std::string(hydrostatic_name(m)));
    EXPECT_NEAR(p.central_pressure / P0, 1.0, 1e-5);  // the limit itself (1.2 eps = 1.5e-6 away)
    EXPECT_NEAR(p.mass / M0, 1.0, 1e-6);
    EXPECT_NEAR((p.mass / M0 - 1) / eps, 0.4, 1e-3);
    EXPECT_NEAR((p.central_pressure / P0 - 1) / eps, m == HydrostaticMethod::exact ? 1.2 : 0.8, 1e-3);
    EXPECT_EQ(p.surface_density, rho0);
  }
}

// ---- closed form: rho = rho_c sin(kr)/(kr) --------------------------------------------------
// RK4 has global error O(h^4): with h/R = 1e-3 and the profile varying on the scale 1/k ~ R, the
// relative error is ~ (kh)^4 ~ 1e-12 away from the centre. Near the centre the m/r^2 term makes
// plain RK4 second order, ~ (h/R)^2 = 1e-6 (measured 7e-8 P_c); the solver sub-steps there and
// uses a series on [0, h], which brings it to ~1e-11 (measured, printed). The bound 1e-8 is the
// brief's 1e-6 tightened so that losing the centre treatment fails the test.

struct ClosedForm {
  double k, rho_c, rho0, K;
  double density(double r) const { return r == 0 ? rho_c : rho_c * std::sin(k * r) / (k * r); }
  double pressure(double r) const {
    const double eta = density(r) / rho0;
    return 0.5 * K * (eta * eta - 1);
  }
  double mass(double r) const {
    return 4 * pi * rho_c / (k * k * k) * (std::sin(k * r) - k * r * std::cos(k * r));
  }
};

TEST(Hydrostatic, ExactMatchesTheClosedFormOfTheQuadraticEos) {
  const double rho0 = 1000, R = 1e6;
  for (double kR : {0.5, 1.0, 2.0}) {
    // k^2 = 4 pi G rho0^2 / K: choose K for the wanted kR.
    const double k = kR / R, K = 4 * pi * G * rho0 * rho0 / (k * k);
    const QuadraticEos eos(rho0, K);
    const ClosedForm cf{k, rho0 * kR / std::sin(kR), rho0, K};
    const HydrostaticProfile p = hydrostatic_profile(request(eos, R, HydrostaticMethod::exact));
    SCOPED_TRACE("kR = " + std::to_string(kR));
    double worst_rho = 0, worst_p = 0, worst_m = 0;
    for (std::size_t i = 0; i < p.r.size(); ++i) {
      worst_rho = std::max(worst_rho, std::abs(p.density[i] / cf.density(p.r[i]) - 1));
      worst_p = std::max(worst_p, std::abs(p.pressure[i] - cf.pressure(p.r[i])) / cf.pressure(0));
      if (i > 0) worst_m = std::max(worst_m, std::abs(p.enclosed_mass[i] / cf.mass(p.r[i]) - 1));
    }
    std::cout << "[ closed form ] kR = " << kR << ": rho_c/rho0 = " << cf.rho_c / rho0
              << ", max rel error rho " << worst_rho << ", P (of P_c) " << worst_p << ", m " << worst_m
              << ", shots " << p.iterations << ", " << p.seconds * 1e3 << " ms\n";
    EXPECT_LT(worst_rho, 1e-8);
    EXPECT_LT(worst_p, 1e-8);
    EXPECT_LT(worst_m, 1e-8);
    EXPECT_NEAR(p.mass / cf.mass(R), 1.0, 1e-10);
    EXPECT_NEAR(p.central_density / cf.rho_c, 1.0, 1e-9);
    EXPECT_NEAR(p.central_pressure / cf.pressure(0), 1.0, 1e-9);
    EXPECT_EQ(p.surface_density, rho0);
  }
}

TEST(Hydrostatic, CoarseGridsStayAccurate) {
  // 16 samples (the minimum): the mass is a fourth-order quantity (Simpson-like sums), the
  // central pressure carries the O(h^2) centre error, (1/15)^2 / kSub^2 ~ 1e-6 at most.
  const double rho0 = 1000, R = 1e6, k = 1.0 / R, K = 4 * pi * G * rho0 * rho0 / (k * k);
  const QuadraticEos eos(rho0, K);
  const ClosedForm cf{k, rho0 / std::sin(1.0), rho0, K};
  const HydrostaticProfile p = hydrostatic_profile(request(eos, R, HydrostaticMethod::exact, 16));
  EXPECT_NEAR(p.mass / cf.mass(R), 1.0, 1e-6);
  EXPECT_NEAR(p.central_pressure / cf.pressure(0), 1.0, 1e-5);
  EXPECT_EQ(p.r.size(), 16u);
}

TEST(Hydrostatic, NoEquilibriumIsARuntimeErrorThatSaysWhy) {
  const double rho0 = 1000, R = 1e6;
  // Quadratic EOS with kR >= pi: rho_c = rho0 kR / sin(kR) has no positive solution.
  {
    const double k = 3.4 / R, K = 4 * pi * G * rho0 * rho0 / (k * k);
    const QuadraticEos eos(rho0, K);
    const std::string msg = runtime_error([&] { hydrostatic_profile(request(eos, R, HydrostaticMethod::exact)); });
    std::cout << "[ no equilibrium ] " << msg << "\n";
    EXPECT_NE(msg.find("no hydrostatic equilibrium"), std::string::npos) << msg;
  }
  // Linear EOS under A3: rho_bar = rho0 (1 + q (rho_bar/rho0)^2), q = (4 pi/15) G rho0^2 R^2 / K,
  // has no fixed point for q > 1/4.
  {
    const double q = 0.3, K = 4 * pi / 15 * G * rho0 * rho0 * R * R / q;
    const LinearEos eos(rho0, K);
    const std::string msg =
        runtime_error([&] { hydrostatic_profile(request(eos, R, HydrostaticMethod::first_order)); });
    std::cout << "[ no equilibrium ] " << msg << "\n";
    EXPECT_NE(msg.find("no first-order (A3) hydrostatic profile"), std::string::npos) << msg;
    EXPECT_NE(msg.find("kg/m^3"), std::string::npos) << msg;
  }
  // Ice above complete vaporisation: P > 0 down to vanishing density, so the body has no surface.
  {
    const TillotsonEos ice = tillotson("ice");
    HydrostaticRequest q = request(ice, R, HydrostaticMethod::exact);
    q.internal_energy = 1e8;
    const std::string msg = runtime_error([&] { hydrostatic_profile(q); });
    std::cout << "[ no equilibrium ] " << msg << "\n";
    EXPECT_NE(msg.find("no zero-pressure density"), std::string::npos) << msg;
    // Just below vaporisation onset the body still has a surface, below rho0.
    q.internal_energy = 2e6;
    EXPECT_LT(hydrostatic_profile(q).surface_density, 917.0);
  }
}

// ---- BA99 ice, 1000 km ----------------------------------------------------------------------

TEST(Hydrostatic, ColdIceMoonOf1000Km) {
  const TillotsonEos ice = tillotson("ice");
  const double rho0 = 917, R = 1e6, M0 = rho0 * 4.0 / 3.0 * pi * R * R * R;
  const HydrostaticProfile ex = hydrostatic_profile(request(ice, R, HydrostaticMethod::exact));
  const HydrostaticProfile fo = hydrostatic_profile(request(ice, R, HydrostaticMethod::first_order));
  std::cout.precision(8);
  std::cout << "[ ice 1000 km ] exact: P_c = " << ex.central_pressure << " Pa, rho_c = " << ex.central_density
            << ", M/M0 - 1 = " << ex.mass / M0 - 1 << ", shots " << ex.iterations << ", EOS calls " << ex.eos_calls
            << ", " << ex.seconds * 1e3 << " ms, m(0)/M = " << ex.centre_mass_residual << "\n"
            << "[ ice 1000 km ] first-order: P_c = " << fo.central_pressure << " Pa, rho_c = " << fo.central_density
            << ", M/M0 - 1 = " << fo.mass / M0 - 1 << ", iterations " << fo.iterations << ", EOS calls "
            << fo.eos_calls << ", " << fo.seconds * 1e3 << " ms\n";
  // Uniform ice would have P0 = (2 pi/3) G rho0^2 R^2 = 117.55 MPa; compression (rho_c/rho0 - 1
  // ~ 1.3 %) raises it by ~1.2 P0/K_eff ~ 1.5 % (see above): ~119 MPa.
  EXPECT_GT(ex.central_pressure, 117e6);
  EXPECT_LT(ex.central_pressure, 121e6);
  EXPECT_GT(fo.central_pressure, 117e6);
  EXPECT_LT(fo.central_pressure, 121e6);
  EXPECT_NEAR(fo.central_pressure / ex.central_pressure, 1.0, 0.02);
  // The perturbation theory of NearlyIncompressibleBodyIsTheUniformSphere with K = A = 9.47e9 Pa
  // (eps = P0/A = 0.0124; the next order changes these by O(eps) relative, ~1-2 %):
  // P_c = P0 (1 + 1.2 eps), P_c(A3) = P0 (1 + 0.8 eps), so P_c - P_c(A3) = 0.4 eps P0.
  const double P0 = 2 * pi / 3 * G * rho0 * rho0 * R * R, eps = P0 / 9.47e9;
  EXPECT_NEAR((ex.central_pressure / P0 - 1) / (1.2 * eps), 1.0, 0.05);
  EXPECT_NEAR((fo.central_pressure / P0 - 1) / (0.8 * eps), 1.0, 0.05);
  EXPECT_NEAR((ex.central_pressure - fo.central_pressure) / (0.4 * eps * P0), 1.0, 0.05);
  EXPECT_EQ(ex.surface_density, rho0);
  EXPECT_EQ(fo.surface_density, rho0);
  for (const auto* p : {&ex, &fo}) {
    EXPECT_GT(p->mass, M0);  // compression
    EXPECT_LT(p->mass, 1.02 * M0);
    EXPECT_EQ(p->r.front(), 0.0);
    EXPECT_EQ(p->r.back(), R);
    EXPECT_EQ(p->enclosed_mass.front(), 0.0);
    EXPECT_EQ(p->enclosed_mass.back(), p->mass);
    EXPECT_NEAR(p->mean_density, p->mass / (4.0 / 3.0 * pi * R * R * R), 1e-12 * rho0);
    EXPECT_EQ(p->pressure.back(), 0.0);
    for (std::size_t i = 1; i < p->r.size(); ++i) {
      ASSERT_LE(p->density[i], p->density[i - 1]) << i;
      ASSERT_LE(p->pressure[i], p->pressure[i - 1]) << i;
    }
    // The mass is above M0 by about the mean compression, (2/5) P_c / A for ice (A = B = 9.47e9).
    EXPECT_NEAR((p->mass / M0 - 1) / (0.4 * p->central_pressure / 9.47e9), 1.0, 0.05);
  }
}

TEST(Hydrostatic, ProfileSatisfiesHydrostaticEquilibrium) {
  const TillotsonEos ice = tillotson("ice"), basalt = tillotson("basalt");
  struct Case {
    const sdk::Eos* eos;
    double R, u;
  };
  for (const Case& c : {Case{&ice, 1e6, 0.0}, Case{&ice, 2e6, 1e5}, Case{&basalt, 2e6, 0.0}}) {
    const HydrostaticProfile p = [&] {
      HydrostaticRequest q = request(*c.eos, c.R, HydrostaticMethod::exact);
      q.internal_energy = c.u;
      return hydrostatic_profile(q);
    }();
    SCOPED_TRACE("R = " + std::to_string(c.R) + ", u = " + std::to_string(c.u));
    // Central differences have error (h^2/6) P''' ~ (h/R)^2 P_c / R = 1e-6 of the gradient scale;
    // 1e-4 leaves room for the kink of Tillotson's P(rho) at rho0 (u > 0 case).
    const std::size_t n = p.r.size();
    const double h = p.r[1] - p.r[0];
    double worst = 0;
    for (std::size_t i = n / 20; i < n - n / 20; i += 7) {
      const double dPdr = (p.pressure[i + 1] - p.pressure[i - 1]) / (2 * h);
      const double want = -G * p.enclosed_mass[i] * p.density[i] / (p.r[i] * p.r[i]);
      worst = std::max(worst, std::abs(dPdr / want - 1));
    }
    EXPECT_LT(worst, 1e-4);
    // Enclosed mass against the trapezoid rule on the density: error (h^2/12) max|f''| R ~ 1e-6 M.
    double m = 0, worst_m = 0;
    for (std::size_t i = 1; i < n; ++i) {
      m += 0.5 * h * 4 * pi * (p.r[i - 1] * p.r[i - 1] * p.density[i - 1] + p.r[i] * p.r[i] * p.density[i]);
      worst_m = std::max(worst_m, std::abs(m - p.enclosed_mass[i]) / p.mass);
    }
    EXPECT_LT(worst_m, 1e-5);
    // Surface: P = 0 at the zero-pressure density.
    double P = 0, cs = 0;
    c.eos->evaluate_one(p.surface_density, c.u, P, cs);
    EXPECT_LE(P, 1e-9 * p.central_pressure);
    c.eos->evaluate_one(p.surface_density * (1 + 1e-12), c.u, P, cs);
    EXPECT_GT(P, 0.0);
    if (c.u > 0) EXPECT_LT(p.surface_density, c.eos->reference_density());
    // Density is rho(P, u) at every grid point.
    for (std::size_t i = 0; i < n; i += 97) {
      c.eos->evaluate_one(p.density[i], c.u, P, cs);
      EXPECT_NEAR(P, p.pressure[i], 1e-10 * p.central_pressure) << i;
    }
  }
}

TEST(Hydrostatic, InterpolationIsMonotoneAndClamped) {
  const TillotsonEos ice = tillotson("ice");
  const HydrostaticProfile p = hydrostatic_profile(request(ice, 1e6, HydrostaticMethod::exact, 64));
  EXPECT_EQ(p.density_at(-1.0), p.central_density);
  EXPECT_EQ(p.density_at(2e6), p.surface_density);
  EXPECT_EQ(p.pressure_at(2e6), 0.0);
  EXPECT_EQ(p.density_at(p.r[10]), p.density[10]);
  double prev_rho = p.density_at(0), prev_p = p.pressure_at(0);
  for (int i = 1; i <= 5000; ++i) {
    const double r = 1e6 * i / 5000.0, rho = p.density_at(r), P = p.pressure_at(r);
    ASSERT_LE(rho, prev_rho) << r;
    ASSERT_LE(P, prev_p) << r;
    prev_rho = rho, prev_p = P;
  }
  // Between nodes, the cubic is far better than the spacing: compare a 64-point profile's
  // interpolant with the 1000-point solution.
  const HydrostaticProfile fine = hydrostatic_profile(request(ice, 1e6, HydrostaticMethod::exact));
  for (double r : {1.234e5, 4.567e5, 8.9e5})
    EXPECT_NEAR(p.pressure_at(r) / fine.pressure_at(r), 1.0, 1e-5) << r;
}

TEST(Hydrostatic, BothMethodsAreFast) {
  const TillotsonEos ice = tillotson("ice");
  for (auto m : {HydrostaticMethod::exact, HydrostaticMethod::first_order}) {
    for (double u : {0.0, 1e5}) {
      HydrostaticRequest q = request(ice, 1e6, m);
      q.internal_energy = u;
      const auto t0 = std::chrono::steady_clock::now();
      const HydrostaticProfile p = hydrostatic_profile(q);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << "[ timing ] " << hydrostatic_name(m) << " u = " << u << ": " << s * 1e3 << " ms, "
                << p.iterations << " iterations, " << p.eos_calls << " EOS calls ("
                << static_cast<double>(p.eos_calls) / (p.iterations * 1000.0) << " per sample per iteration)\n";
      // The budget is 50 ms; the test allows 4x for a loaded 2-core machine and debug builds.
      EXPECT_LT(s, 0.2);
    }
  }
}

}  // namespace
