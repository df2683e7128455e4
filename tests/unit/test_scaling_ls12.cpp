// scaling.ls12 (the seed's Appendix B, B1-B17), exercised directly. Every intermediate is
// checked against an independent restatement of B1-B17 below (long double, written from the
// seed's text, B12 and B14 in the seed's own form), and a few numbers against python3 (the
// same formulas, float64; printed with repr): the seed's "about 40 km/s" example, the 13 km/s
// remnant, the grazing case's alpha and V_e.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../../plugins/scaling/ls12_model.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"

namespace {

namespace sdk = ejecta::sdk;
using ejecta::plugins::scaling::Ls12Model;
using ejecta::plugins::scaling::Ls12Options;
using ejecta::plugins::scaling::SuperCatastrophicOnset;

constexpr double kPi = 3.14159265358979323846;

Ls12Model model(const std::string& yaml = "{}") {
  return Ls12Model(ejecta::core::resolve_parameters(Ls12Model::schema(), yaml, "test", "scaling.ls12"));
}

double sphere_mass(double radius, double rho = 1000.0) { return 4.0 / 3.0 * kPi * rho * radius * radius * radius; }

// The seed's example: a 200 km impactor on a 1000 km target, both 1000 kg/m^3.
sdk::Collision seed_example(double speed, double angle = 0.0) {
  return {sphere_mass(1000e3), 1000e3, sphere_mass(200e3), 200e3, speed, angle};
}

// B1-B17 restated from the seed, in long double.
struct Reference {
  long double l, alpha, m_prime, v_esc_prime, r_c1, q_rd_gamma1, mu, mu_prime, q_rd, q_rd_prime, q_e, v_e, q_sc,
      v_sc, q_r, m_tr;
  bool grazing;
  int regime;
};

Reference reference(const sdk::Collision& c, double c_star = 1.9, double mu_bar = 0.35, bool ls12_onset = false,
                    double eta = -1.5) {
  using L = long double;
  const L G = 6.67430e-11L, rho1 = 1000.0L, pi = 3.14159265358979323846264L;
  const L M = c.target_mass, R = c.target_radius, m = c.impactor_mass, r = c.impactor_radius, v = c.speed;
  const L theta = c.angle;
  Reference f{};
  f.l = (R + r) * (1 - std::sin(theta));                                                     // B1
  f.alpha = f.l < 2 * r ? (3 * r * f.l * f.l - f.l * f.l * f.l) / (4 * r * r * r) : 1;       // B2
  f.m_prime = f.alpha * m;                                                                   // B3
  f.v_esc_prime = std::sqrt(2 * G * (M + f.m_prime) / (R + r));                              // B4
  f.r_c1 = std::pow(3 * (M + m) / (4 * pi * rho1), 1.0L / 3);                                // B6
  f.q_rd_gamma1 = L(c_star) * 4 * pi / 5 * rho1 * G * f.r_c1 * f.r_c1;                       // B7
  f.mu = M * m / (M + m);                                                                    // B8
  f.mu_prime = M * f.m_prime / (M + f.m_prime);                                              // B9
  const L gamma = m / M;
  f.q_rd = f.q_rd_gamma1 * std::pow(0.25L * (gamma + 1) * (gamma + 1) / gamma, 2 / (3 * L(mu_bar)) - 1);  // B10
  f.q_rd_prime = f.q_rd * std::pow(f.mu / f.mu_prime, 2 - 1.5L * L(mu_bar));               // B11
  f.q_e = 2 * f.q_rd_prime * (1 - M / (M + m));                                              // B12
  f.v_e = std::sqrt(2 * f.q_e * (M + m) / f.mu);                                             // B13
  const L m_sc = ls12_onset ? 0.1L * (M + m) : 0.1L * M;
  f.q_sc = 2 * f.q_rd_prime * (1 - m_sc / (M + m));                                          // B14
  f.v_sc = std::sqrt(2 * f.q_sc * (M + m) / f.mu);                                           // B15
  f.q_r = f.mu * v * v / (2 * (M + m));
  f.grazing = std::sin(theta) > R / (R + r);
  if (v < f.v_esc_prime) {
    f.regime = 0, f.m_tr = M + m;
  } else if (f.grazing && v < f.v_e) {
    f.regime = 1, f.m_tr = M;
  } else if (v > f.v_sc) {
    f.regime = 3, f.m_tr = (M + m) * 0.1L / std::pow(1.8L, L(eta)) * std::pow(f.q_r / f.q_rd_prime, L(eta));  // B16
  } else {
    f.regime = 2, f.m_tr = (M + m) * (1 - 0.5L * f.q_r / f.q_rd_prime);                      // B17
  }
  return f;
}

double detail(const std::vector<sdk::NamedValue>& d, const std::string& name) {
  for (const auto& v : d)
    if (v.name == name) return v.value;
  ADD_FAILURE() << "no detail " << name;
  return std::numeric_limits<double>::quiet_NaN();
}

// Every detail and the outputs against the reference. 1e-12 relative: the double code differs
// from the long double reference by rounding only (a few dozen operations at 1.1e-16 each, the
// pow exponents below 1.2 do not amplify it), and B12 as m/(M+m) vs 1 - M/(M+m) differs by
// ~1e-16 / (m/(M+m)) = 1e-15 here.
void expect_matches_reference(const Ls12Model& model, const sdk::Collision& c, bool ls12_onset = false) {
  const Ls12Options& o = model.options();
  const Reference f = reference(c, o.c_star, o.mu_bar, ls12_onset, o.eta);
  const auto d = model.details(c);
  auto near = [&](const char* name, long double want) {
    const double got = detail(d, name);
    EXPECT_NEAR(got, static_cast<double>(want), 1e-12 * std::fabs(static_cast<double>(want)) + 1e-300) << name;
  };
  near("l", f.l), near("alpha", f.alpha), near("m_prime", f.m_prime), near("v_esc_prime", f.v_esc_prime);
  near("r_c1", f.r_c1), near("q_rd_gamma1", f.q_rd_gamma1), near("mu", f.mu), near("mu_prime", f.mu_prime);
  near("q_rd", f.q_rd), near("q_rd_prime", f.q_rd_prime), near("q_e", f.q_e), near("v_e", f.v_e);
  near("q_sc", f.q_sc), near("v_sc", f.v_sc), near("q_r", f.q_r);
  EXPECT_EQ(detail(d, "grazing"), f.grazing ? 1.0 : 0.0);
  const auto one = model.evaluate_one(c);
  EXPECT_EQ(one.regime, f.regime);
  EXPECT_NEAR(one.m_tr, static_cast<double>(f.m_tr), 1e-12 * static_cast<double>(f.m_tr));
  EXPECT_NEAR(one.q, static_cast<double>(f.q_r), 1e-12 * static_cast<double>(f.q_r) + 1e-300);
  EXPECT_NEAR(one.q_star, static_cast<double>(f.q_rd_prime), 1e-12 * static_cast<double>(f.q_rd_prime));
}

TEST(ScalingLs12, RegimesInOrder) {
  EXPECT_EQ(model().regimes(),
            (std::vector<std::string>{"perfect-merging", "hit-and-run", "disruption", "super-catastrophic"}));
}

TEST(ScalingLs12, PresetsAndOverrides) {
  const Ls12Options seed = model().options();
  EXPECT_EQ(seed.c_star, 1.9);
  EXPECT_EQ(seed.mu_bar, 0.35);
  EXPECT_EQ(seed.rho1, 1000.0);
  EXPECT_EQ(seed.eta, -1.5);
  EXPECT_EQ(seed.onset, SuperCatastrophicOnset::seed);
  const Ls12Options ls12 = model("{preset: ls12}").options();
  EXPECT_EQ(ls12.mu_bar, 0.36);
  EXPECT_EQ(ls12.c_star, 1.9);
  EXPECT_EQ(ls12.onset, SuperCatastrophicOnset::ls12);
  const Ls12Options mixed = model("{preset: ls12, super_catastrophic_onset: seed, mu_bar: 0.4, c_star: 2}").options();
  EXPECT_EQ(mixed.mu_bar, 0.4);
  EXPECT_EQ(mixed.c_star, 2.0);
  EXPECT_EQ(mixed.onset, SuperCatastrophicOnset::seed);
  EXPECT_DOUBLE_EQ(model("{rho1: 1 g/cm^3}").options().rho1, 1000.0);
}

// Slow and head-on: v = 500 m/s < v'_esc = 685.33 m/s (python).
TEST(ScalingLs12, SlowHeadOnIsPerfectMerging) {
  const Ls12Model m = model();
  const sdk::Collision c = seed_example(500.0);
  const auto one = m.evaluate_one(c);
  EXPECT_EQ(one.regime, Ls12Model::perfect_merging);
  EXPECT_DOUBLE_EQ(one.m_tr, c.target_mass + c.impactor_mass);
  EXPECT_NEAR(detail(m.details(c), "v_esc_prime"), 685.3332571763445, 1e-9);
  EXPECT_EQ(detail(m.details(c), "alpha"), 1.0);  // l = R + r >= 2r: the whole impactor interacts
  expect_matches_reference(m, c);
}

// 60 deg, 2 km/s: grazing (sin 60 = 0.866 > R/(R+r) = 0.833), above v'_esc = 683.6 m/s and below
// V_e = 11.62 km/s (python: alpha = 0.35477246198913925, V_e = 11621.269235668311 m/s).
TEST(ScalingLs12, GrazingSlowIsHitAndRun) {
  const Ls12Model m = model();
  const sdk::Collision c = seed_example(2000.0, 60.0 * kPi / 180.0);
  const auto d = m.details(c);
  EXPECT_NEAR(detail(d, "alpha"), 0.35477246198913925, 1e-14);
  EXPECT_NEAR(detail(d, "v_e"), 11621.269235668311, 1e-8);
  EXPECT_EQ(detail(d, "grazing"), 1.0);
  const auto one = m.evaluate_one(c);
  EXPECT_EQ(one.regime, Ls12Model::hit_and_run);
  EXPECT_EQ(one.m_tr, c.target_mass);
  expect_matches_reference(m, c);
}

// 13 km/s head-on: disruption (python: M_tr = 4.030392427362135e21 kg, 95.5 % of M + m).
TEST(ScalingLs12, HeadOnDisruption) {
  const Ls12Model m = model();
  const sdk::Collision c = seed_example(13e3);
  const auto one = m.evaluate_one(c);
  EXPECT_EQ(one.regime, Ls12Model::disruption);
  EXPECT_NEAR(one.m_tr, 4.030392427362135e21, 1e-12 * 4.03e21);
  expect_matches_reference(m, c);
}

// 80 km/s > V_sc = 57.87 km/s: super-catastrophic (python: M_tr = 1.596455282612635e20 kg).
TEST(ScalingLs12, VeryFastIsSuperCatastrophic) {
  const Ls12Model m = model();
  const sdk::Collision c = seed_example(80e3);
  const auto one = m.evaluate_one(c);
  EXPECT_EQ(one.regime, Ls12Model::super_catastrophic);
  EXPECT_NEAR(one.m_tr, 1.596455282612635e20, 1e-12 * 1.6e20);
  expect_matches_reference(m, c);
}

// The reference over a spread of sizes, speeds and angles, both onsets and both presets.
TEST(ScalingLs12, MatchesReferenceOverAGrid) {
  for (const char* yaml : {"{}", "{preset: ls12}", "{super_catastrophic_onset: ls12, eta: -2, c_star: 3}"}) {
    const Ls12Model m = model(yaml);
    const bool ls12_onset = m.options().onset == SuperCatastrophicOnset::ls12;
    for (double R : {200e3, 1000e3})
      for (double r : {10e3, 100e3, 300e3})
        for (double deg : {0.0, 20.0, 45.0, 70.0, 89.0})
          for (double v : {100.0, 1e3, 5e3, 20e3, 100e3, 1e6}) {
            SCOPED_TRACE(std::string(yaml) + " R=" + std::to_string(R) + " r=" + std::to_string(r) +
                         " deg=" + std::to_string(deg) + " v=" + std::to_string(v));
            expect_matches_reference(m, {sphere_mass(R), R, sphere_mass(r, 2000.0), r, v, deg * kPi / 180.0},
                                     ls12_onset);
          }
  }
}

// At 90 deg m' = 0 and Q*_RD' is infinite: hit-and-run (or merging), no NaN.
TEST(ScalingLs12, NinetyDegreesIsHitAndRun) {
  const Ls12Model m = model();
  const sdk::Collision c = seed_example(5e3, kPi / 2);
  const auto one = m.evaluate_one(c);
  EXPECT_EQ(one.regime, Ls12Model::hit_and_run);
  EXPECT_EQ(one.m_tr, c.target_mass);
  EXPECT_FALSE(std::isnan(one.q_star));
}

// Hit-and-run gives M, B17 at V_e gives (M + m)(1 - Q_e / (2 Q*_RD')) = M: continuous.
TEST(ScalingLs12, ContinuousAtErosionOnsetForGrazing) {
  const Ls12Model m = model();
  const sdk::Collision c = seed_example(0.0, 60.0 * kPi / 180.0);
  const double v_e = detail(m.details(c), "v_e");
  sdk::Collision below = c, above = c;
  below.speed = v_e * (1 - 1e-9);
  above.speed = v_e * (1 + 1e-9);
  const auto lo = m.evaluate_one(below), hi = m.evaluate_one(above);
  EXPECT_EQ(lo.regime, Ls12Model::hit_and_run);
  EXPECT_EQ(hi.regime, Ls12Model::disruption);
  // B17 moves by 2e-9 m across the step (Q_R ∝ v^2); 1e-8 M bounds it and rounding.
  EXPECT_NEAR(hi.m_tr, lo.m_tr, 1e-8 * c.target_mass);
}

// V_sc with the LS12 onset: B17 = B16 = 0.1 (M + m) there.
TEST(ScalingLs12, ContinuousAtSuperCatastrophicOnsetWithLs12Onset) {
  const Ls12Model m = model("{super_catastrophic_onset: ls12}");
  const sdk::Collision c = seed_example(0.0);
  const double v_sc = detail(m.details(c), "v_sc");
  sdk::Collision below = c, above = c;
  below.speed = v_sc * (1 - 1e-9);
  above.speed = v_sc * (1 + 1e-9);
  const auto lo = m.evaluate_one(below), hi = m.evaluate_one(above);
  EXPECT_EQ(lo.regime, Ls12Model::disruption);
  EXPECT_EQ(hi.regime, Ls12Model::super_catastrophic);
  const double total = c.target_mass + c.impactor_mass;
  EXPECT_NEAR(lo.m_tr, 0.1 * total, 1e-8 * total);  // each side moves by ~4e-9 (M + m) over the step
  EXPECT_NEAR(hi.m_tr, 0.1 * total, 1e-8 * total);
}

// With the seed's onset (B14, M_tr = 0.1 M) B17 gives 0.1 M at V_sc and B16 gives
// 0.1 (M + m) ((2 - 0.2 M/(M+m)) / 1.8)^eta: M_tr jumps by the difference.
TEST(ScalingLs12, JumpAtSuperCatastrophicOnsetWithSeedOnset) {
  for (double r : {200e3, 50e3, 600e3}) {
    const Ls12Model m = model();
    sdk::Collision c = seed_example(0.0);
    c.impactor_radius = r;
    c.impactor_mass = sphere_mass(r);
    const double v_sc = detail(m.details(c), "v_sc");
    sdk::Collision below = c, above = c;
    below.speed = v_sc * (1 - 1e-9);
    above.speed = v_sc * (1 + 1e-9);
    const auto lo = m.evaluate_one(below), hi = m.evaluate_one(above);
    ASSERT_EQ(lo.regime, Ls12Model::disruption);
    ASSERT_EQ(hi.regime, Ls12Model::super_catastrophic);
    const double M = c.target_mass, total = c.target_mass + c.impactor_mass;
    const double jump = 0.1 * total * std::pow((2.0 - 0.2 * M / total) / 1.8, -1.5) - 0.1 * M;
    // B16 starts above the linear law's 0.1 M (for every M/(M+m) < 1): M_tr rises at V_sc.
    EXPECT_GT(jump, 0.0);
    EXPECT_NEAR(hi.m_tr - lo.m_tr, jump, 1e-8 * total) << "r = " << r;
  }
}

// At v'_esc the remnant falls from M + m (merging) to B17, by (M + m) Q_R / (2 Q*_RD') at
// v'_esc: the regimes are told apart, not interpolated (documented in the header).
TEST(ScalingLs12, DocumentedJumpAtEscapeSpeed) {
  const Ls12Model m = model();
  const sdk::Collision c = seed_example(0.0);
  const auto d = m.details(c);
  const double v_esc = detail(d, "v_esc_prime"), q_star = detail(d, "q_rd_prime"), mu = detail(d, "mu");
  sdk::Collision below = c, above = c;
  below.speed = v_esc * (1 - 1e-12);
  above.speed = v_esc * (1 + 1e-12);
  const auto lo = m.evaluate_one(below), hi = m.evaluate_one(above);
  EXPECT_EQ(lo.regime, Ls12Model::perfect_merging);
  EXPECT_EQ(hi.regime, Ls12Model::disruption);
  const double total = c.target_mass + c.impactor_mass;
  const double q_r = mu * v_esc * v_esc / (2 * total);
  EXPECT_NEAR(lo.m_tr - hi.m_tr, total * q_r / (2 * q_star), 1e-9 * total);
  EXPECT_GT(lo.m_tr - hi.m_tr, 0.0);
}

// The seed's statement (Appendix B): LS12 needs ~40 km/s for M_tr/(M+m) = 0.5 where the seed's
// SPH needed 13 km/s. V50 = sqrt(2 Q*_RD' (M + m) / mu) (B17 with Q_R = Q*_RD'), from python:
// 43117.768196140845 m/s with mu_bar = 0.35, 39348.38205924515 m/s with 0.36. 1e-9: the python
// value is exact to ~1e-16, so M_tr/(M+m) = 1 - v^2/(2 V50^2) agrees to ~1e-15.
TEST(ScalingLs12, SeedStatementAboutFortyKilometresPerSecond) {
  struct Case {
    const char* yaml;
    double v50;
  };
  for (const Case& k : {Case{"{}", 43117.768196140845}, Case{"{preset: ls12}", 39348.38205924515}}) {
    const Ls12Model m = model(k.yaml);
    const sdk::Collision c = seed_example(k.v50);
    const double total = c.target_mass + c.impactor_mass;
    const auto half = m.evaluate_one(c);
    EXPECT_EQ(half.regime, Ls12Model::disruption) << k.yaml;
    EXPECT_NEAR(half.m_tr / total, 0.5, 1e-9) << k.yaml;
    const auto at13 = m.evaluate_one(seed_example(13e3));
    EXPECT_EQ(at13.regime, Ls12Model::disruption) << k.yaml;
    EXPECT_GT(at13.m_tr / total, 0.9) << k.yaml;  // python: 0.9545 (seed), 0.9454 (ls12)
  }
}

// A large batch (the OpenMP path) gives what evaluate_one gives, element by element.
TEST(ScalingLs12, BatchEqualsOneByOne) {
  const Ls12Model m = model();
  const std::size_t n = 10000;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> M(n), R(n), mi(n), r(n), v(n), th(n), m_tr(n), q(n), qs(n);
  std::vector<std::uint8_t> reg(n);
  for (std::size_t i = 0; i < n; ++i) {
    R[i] = 100e3 + 900e3 * u(rng);
    r[i] = R[i] * (0.01 + 0.5 * u(rng));
    M[i] = sphere_mass(R[i]);
    mi[i] = sphere_mass(r[i]);
    v[i] = 100.0 * std::pow(1000.0, u(rng));
    th[i] = kPi / 2 * u(rng);
  }
  m.evaluate({M, R, mi, r, v, th}, {m_tr, q, qs, reg});
  int seen[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const auto one = m.evaluate_one({M[i], R[i], mi[i], r[i], v[i], th[i]});
    ASSERT_EQ(one.m_tr, m_tr[i]) << i;
    ASSERT_EQ(one.q, q[i]) << i;
    ASSERT_EQ(one.q_star, qs[i]) << i;
    ASSERT_EQ(one.regime, reg[i]) << i;
    ++seen[reg[i]];
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(seen[k], 0) << "regime " << k << " never drawn";
}

std::string batch_error(std::size_t bad, double M, double angle, double speed) {
  const Ls12Model m = model();
  std::vector<double> Ms(3, 1e21), R(3, 5e5), mi(3, 1e19), r(3, 1e5), v(3, 1e4), th(3, 0.0), out(3);
  std::vector<std::uint8_t> reg(3);
  Ms[bad] = M, th[bad] = angle, v[bad] = speed;
  try {
    m.evaluate({Ms, R, mi, r, v, th}, {out, out, out, reg});
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScalingLs12, BadCollisionsNameTheIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string negative = batch_error(1, -1.0, 0.0, 1e4);
  EXPECT_NE(negative.find("collision 1"), std::string::npos) << negative;
  EXPECT_NE(negative.find("target mass"), std::string::npos) << negative;
  const std::string steep = batch_error(2, 1e21, 100.0 * kPi / 180.0, 1e4);
  EXPECT_NE(steep.find("collision 2"), std::string::npos) << steep;
  EXPECT_NE(steep.find("angle"), std::string::npos) << steep;
  const std::string not_a_number = batch_error(0, 1e21, 0.0, nan);
  EXPECT_NE(not_a_number.find("collision 0"), std::string::npos) << not_a_number;
  EXPECT_NE(not_a_number.find("speed"), std::string::npos) << not_a_number;
  EXPECT_THROW(model().details(seed_example(nan)), sdk::InputError);
}

TEST(ScalingLs12, BadParametersAreInputErrors) {
  EXPECT_THROW(model("{mu_bar: 0}"), sdk::InputError);
  EXPECT_THROW(model("{eta: 1.5}"), sdk::InputError);
  EXPECT_THROW(model("{preset: collresolve}"), sdk::InputError);
  // Refused where the parameters are read, naming the key and its range (the model's own
  // constructor does not check the declared ranges again).
  try {
    model("{eta: 0.5}");
    FAIL() << "eta > 0 accepted";
  } catch (const sdk::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scaling.ls12.eta = 0.5 is out of range: expected eta < 0, finite"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
