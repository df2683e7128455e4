// scaling.power-law: Q*_D = B (R / 1 m)^b, M_tr = M (1 - Q / (2 Q*_D)) clamped at 0, with Q per
// target mass, LS12's Q_R or the interacting mass m' = alpha m (seed B1-B3). The Benz & Asphaug
// (1999) presets are checked against the cgs -> SI conversion written out again here, and
// against python3's float64 of the same arithmetic; the movshovitz presets against nutils'
// numbers and against the SPH threshold of a 200 km impactor on a 1000 km ice target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../../plugins/scaling/power_law_model.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"

namespace {

namespace sdk = ejecta::sdk;
using ejecta::plugins::scaling::PowerLawModel;
using ejecta::plugins::scaling::SpecificEnergy;

constexpr double kPi = 3.14159265358979323846;

PowerLawModel model(const std::string& yaml) {
  return PowerLawModel(ejecta::core::resolve_parameters(PowerLawModel::schema(), yaml, "test", "scaling.power-law"));
}

std::string error_of(const std::string& yaml) {
  try {
    model(yaml);
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "no error";
}

double sphere_mass(double radius, double rho = 1000.0) { return 4.0 / 3.0 * kPi * rho * radius * radius * radius; }

double detail(const std::vector<sdk::NamedValue>& d, const std::string& name) {
  for (const auto& v : d)
    if (v.name == name) return v.value;
  ADD_FAILURE() << "no detail " << name;
  return std::numeric_limits<double>::quiet_NaN();
}

// Q_D = B rho R^b in cgs: R [cm] = 100 R [m] and 1 erg/g = 1e-4 J/kg, so
// B_SI = 1e-4 x B_cgs x rho [g/cm^3] x 100^b. python3 (float64) for the two basalt rows:
//   basalt 3 km/s 1e-4 * 0.3 * 2.7   * 100**1.36 = 0.0425094042802316
//   basalt 5 km/s 1e-4 * 0.5 * 2.7   * 100**1.36 = 0.07084900713371935
TEST(ScalingPowerLaw, BenzAsphaugPresetsInSI) {
  struct Row {
    const char* preset;
    double B_cgs, b, rho_cgs, python;
  };
  for (const Row& row : {Row{"ba99-basalt-3kms", 0.3, 1.36, 2.7, 0.0425094042802316},
                         Row{"ba99-basalt-5kms", 0.5, 1.36, 2.7, 0.07084900713371935}}) {
    const PowerLawModel m = model(std::string("{preset: ") + row.preset + "}");
    const double by_hand = 1e-4 * row.B_cgs * row.rho_cgs * std::pow(100.0, row.b);
    // 1e-14: one pow and three products apart at most.
    EXPECT_NEAR(m.options().B, by_hand, 1e-14 * by_hand) << row.preset;
    EXPECT_NEAR(m.options().B, row.python, 1e-14 * row.python) << row.preset;
    EXPECT_EQ(m.options().b, row.b) << row.preset;
    // Q*_D of a 100 km target, by the cgs formula directly (R = 1e7 cm, erg/g -> J/kg).
    const double cgs = row.B_cgs * row.rho_cgs * std::pow(1e7, row.b) * 1e-4;
    EXPECT_NEAR(m.q_d_star(100e3), cgs, 1e-12 * cgs) << row.preset;
  }
}

// The seed author's power law as nmovshov/nutils gives it, in SI already (Q_star_D.m,
// MKN14_ice: B = 0.05 J/kg, b = 1.1876; MKN14_basalt: B = 1.48 J/kg, b = 0.9893). python3:
//   0.05 * 1e5**1.1876 = 43348.093787910824 (ice, 100 km)
//   0.05 * 1e6**1.1876 = 667682.516663593   (ice, 1000 km)
//   1.48 * 1e5**0.9893 = 130846.38104167327 (basalt, 100 km)
TEST(ScalingPowerLaw, MovshovitzPresetsInSI) {
  const PowerLawModel ice = model("{preset: movshovitz-ice}"), basalt = model("{preset: movshovitz-basalt}");
  EXPECT_EQ(ice.options().B, 0.05);
  EXPECT_EQ(ice.options().b, 1.1876);
  EXPECT_EQ(basalt.options().B, 1.48);
  EXPECT_EQ(basalt.options().b, 0.9893);
  EXPECT_EQ(ice.options().energy, SpecificEnergy::target);  // the default energy is unchanged
  EXPECT_DOUBLE_EQ(ice.q_d_star(1e5), 0.05 * std::pow(1e5, 1.1876));
  EXPECT_DOUBLE_EQ(basalt.q_d_star(1e5), 1.48 * std::pow(1e5, 0.9893));
  EXPECT_NEAR(ice.q_d_star(1e5), 43348.093787910824, 1e-12 * 43348.1);
  EXPECT_NEAR(ice.q_d_star(1e6), 667682.516663593, 1e-12 * 667682.5);
  EXPECT_NEAR(basalt.q_d_star(1e5), 130846.38104167327, 1e-12 * 130846.4);
  // The list, in order, as the schema offers it (none first, the default).
  std::vector<std::string> names;
  for (const auto& p : PowerLawModel::presets()) names.emplace_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"movshovitz-ice", "movshovitz-basalt", "ba99-basalt-3kms",
                                             "ba99-basalt-5kms"}));
  for (const auto& p : PowerLawModel::presets()) {
    ASSERT_TRUE(PowerLawModel::preset(p.name)) << p.name;
    EXPECT_EQ(PowerLawModel::preset(p.name)->B, p.B) << p.name;
    EXPECT_FALSE(p.source.empty()) << p.name;
  }
  EXPECT_FALSE(PowerLawModel::preset("none"));
}

// Benz & Asphaug's ice rows could not be checked against their table: they are gone, and asking
// for them is an unknown preset whose message names the ones there are: the scenario resolver's
// `choice` check (the model does not check the declared words again).
TEST(ScalingPowerLaw, UnverifiedIcePresetsAreUnknown) {
  const char* known[] = {"movshovitz-ice", "movshovitz-basalt", "ba99-basalt-3kms", "ba99-basalt-5kms"};
  for (const char* gone : {"ba99-ice-0.5kms", "ba99-ice-3kms"}) {
    const std::string resolved = error_of(std::string("{preset: ") + gone + "}");
    EXPECT_NE(resolved.find(std::string("'") + gone + "'"), std::string::npos) << resolved;
    for (const char* k : known) EXPECT_NE(resolved.find(k), std::string::npos) << k << ": " << resolved;
    EXPECT_EQ(resolved.find("ba99-ice"), resolved.find(gone)) << resolved;  // no other ice row listed
  }
  const std::string none = error_of("{}");
  for (const char* k : known) EXPECT_NE(none.find(k), std::string::npos) << k << ": " << none;
  EXPECT_EQ(none.find("ba99-ice"), std::string::npos) << none;
}

TEST(ScalingPowerLaw, ParametersAndOverrides) {
  const PowerLawModel plain = model("{B: 0.05, b: 1.1876}");
  EXPECT_EQ(plain.options().B, 0.05);
  EXPECT_EQ(plain.options().b, 1.1876);
  EXPECT_EQ(plain.options().energy, SpecificEnergy::target);
  EXPECT_EQ(model("{preset: movshovitz-ice, B: 0.1}").options().B, 0.1);
  EXPECT_EQ(model("{preset: movshovitz-ice, B: 0.1}").options().b, 1.1876);
  EXPECT_EQ(model("{preset: ba99-basalt-3kms, b: 1.2}").options().b, 1.2);
  EXPECT_EQ(model("{B: 1, b: 1, energy: reduced}").options().energy, SpecificEnergy::reduced);
  EXPECT_EQ(model("{B: 1, b: 1, energy: interacting}").options().energy, SpecificEnergy::interacting);
  EXPECT_EQ(model("{B: 1 kJ/kg, b: 1}").options().B, 1000.0);
  const std::string no_b = error_of("{B: 0.05}");
  EXPECT_NE(no_b.find("scaling.power-law"), std::string::npos) << no_b;
  EXPECT_NE(no_b.find("and b missing"), std::string::npos) << no_b;
  const std::string none = error_of("{}");
  EXPECT_NE(none.find("B and b missing"), std::string::npos) << none;
  EXPECT_NE(error_of("{B: -1, b: 1}"), "no error");
  EXPECT_NE(error_of("{preset: ba99-rock}"), "no error");
  EXPECT_NE(error_of("{B: 1, b: 1, energy: interacting-mass}"), "no error");
}

TEST(ScalingPowerLaw, RegimeNames) {
  EXPECT_EQ(model("{B: 1, b: 1}").regimes(),
            (std::vector<std::string>{"sub-catastrophic", "catastrophic", "dispersed"}));
}

// alpha of the seed's B1-B2, written out again: l = (R + r)(1 - sin theta),
// alpha = (3 r l^2 - l^3) / (4 r^3) for l < 2 r, else 1.
double alpha_of(const sdk::Collision& c) {
  const double R = c.target_radius, r = c.impactor_radius, l = (R + r) * (1 - std::sin(c.angle));
  return l < 2 * r ? (3 * r * l * l - l * l * l) / (4 * r * r * r) : 1.0;
}

// A 500 km target, 50 km impactor at `angle`, the speed set for Q = f Q*_D under the chosen
// energy. At 0.3 rad l = 550 km (1 - sin 0.3) = 387 km > 2 r: alpha = 1.
sdk::Collision at_ratio(const PowerLawModel& m, double f, double angle = 0.3) {
  sdk::Collision c{sphere_mass(500e3), 500e3, sphere_mass(50e3), 50e3, 0.0, angle};
  const double M = c.target_mass, mi = c.impactor_mass, q = f * m.q_d_star(c.target_radius);
  switch (m.options().energy) {
    case SpecificEnergy::target: c.speed = std::sqrt(2 * q * M / mi); break;
    case SpecificEnergy::reduced: c.speed = std::sqrt(2 * q * (M + mi) * (M + mi) / (M * mi)); break;
    case SpecificEnergy::interacting: c.speed = std::sqrt(2 * q * M / (alpha_of(c) * mi)); break;
  }
  return c;
}

TEST(ScalingPowerLaw, HalfTheTargetAtTheThreshold) {
  // interacting twice: at 0.3 rad (alpha = 1) and grazing at 1.2 rad (alpha = 0.3147, below).
  struct Case {
    const char* yaml;
    double angle;
  };
  for (const Case& k : {Case{"{preset: movshovitz-ice}", 0.3}, Case{"{preset: movshovitz-ice, energy: reduced}", 0.3},
                        Case{"{preset: movshovitz-ice, energy: interacting}", 0.3},
                        Case{"{preset: movshovitz-ice, energy: interacting}", 1.2}}) {
    const char* yaml = k.yaml;
    const PowerLawModel m = model(yaml);
    const sdk::Collision c = at_ratio(m, 1.0, k.angle);
    const auto one = m.evaluate_one(c);
    // 1e-12: Q from v^2 round-trips to ~1e-15.
    EXPECT_NEAR(one.m_tr, 0.5 * c.target_mass, 1e-12 * c.target_mass) << yaml;
    EXPECT_NEAR(one.q / one.q_star, 1.0, 1e-12) << yaml;
    EXPECT_DOUBLE_EQ(one.q_star, m.options().B * std::pow(500e3, m.options().b)) << yaml;
  }
}

TEST(ScalingPowerLaw, RegimesAndTheClampAtZero) {
  for (const char* yaml :
       {"{B: 0.05, b: 1.19}", "{B: 0.05, b: 1.19, energy: reduced}", "{B: 0.05, b: 1.19, energy: interacting}"}) {
    const PowerLawModel m = model(yaml);
    struct Case {
      double f;
      int regime;
      double m_tr_over_M;
    };
    for (const Case& k : {Case{0.0, PowerLawModel::sub_catastrophic, 1.0}, Case{0.5, PowerLawModel::sub_catastrophic, 0.75},
                          Case{0.99, PowerLawModel::sub_catastrophic, 0.505}, Case{1.01, PowerLawModel::catastrophic, 0.495},
                          Case{1.5, PowerLawModel::catastrophic, 0.25}, Case{1.99, PowerLawModel::catastrophic, 0.005},
                          Case{2.01, PowerLawModel::dispersed, 0.0}, Case{10.0, PowerLawModel::dispersed, 0.0}}) {
      const sdk::Collision c = at_ratio(m, k.f, 1.2);
      const auto one = m.evaluate_one(c);
      EXPECT_EQ(one.regime, k.regime) << yaml << " Q/Q*_D = " << k.f;
      EXPECT_NEAR(one.m_tr, k.m_tr_over_M * c.target_mass, 1e-12 * c.target_mass) << yaml << " Q/Q*_D = " << k.f;
      EXPECT_GE(one.m_tr, 0.0);
    }
  }
}

// Q_R = mu v^2 / (2 (M + m)) = Q_target (M / (M + m))^2: the reduced definition needs a faster
// impact for the same remnant.
TEST(ScalingPowerLaw, EnergyDefinitionsDifferByTheMassRatioSquared) {
  const PowerLawModel target = model("{B: 0.05, b: 1.19}"), reduced = model("{B: 0.05, b: 1.19, energy: reduced}");
  for (double r : {10e3, 100e3, 400e3}) {
    const sdk::Collision c{sphere_mass(400e3), 400e3, sphere_mass(r), r, 8e3, 0.0};
    const double M = c.target_mass, mi = c.impactor_mass;
    const auto t = target.evaluate_one(c), q = reduced.evaluate_one(c);
    EXPECT_NEAR(t.q, 0.5 * mi * c.speed * c.speed / M, 1e-14 * t.q);
    EXPECT_NEAR(q.q / t.q, (M / (M + mi)) * (M / (M + mi)), 1e-14);
    EXPECT_EQ(t.q_star, q.q_star);
    const auto dt = target.details(c), dr = reduced.details(c);
    EXPECT_EQ(detail(dt, "q"), t.q);
    EXPECT_EQ(detail(dr, "q"), q.q);
    EXPECT_EQ(detail(dt, "q_target"), detail(dr, "q_target"));
    EXPECT_EQ(detail(dt, "q_r"), detail(dr, "q_r"));
    EXPECT_NEAR(detail(dt, "mu"), M * mi / (M + mi), 1e-14 * M);
    EXPECT_EQ(detail(dt, "q_d_star"), t.q_star);
    EXPECT_GE(q.m_tr, t.m_tr);  // less energy counted, more remnant
  }
}

// energy: interacting, Q = m' v^2 / (2 M) with m' = alpha m (seed B1-B3). Head-on, or whenever
// l = (R + r)(1 - sin theta) >= 2 r, the whole impactor interacts: alpha = 1 and Q is target's.
TEST(ScalingPowerLaw, InteractingEqualsTargetWhenTheWholeImpactorHits) {
  const PowerLawModel target = model("{preset: movshovitz-ice}");
  const PowerLawModel inter = model("{preset: movshovitz-ice, energy: interacting}");
  // head-on (l = R + r >= 2 r); 30 deg: l = 550 km x 0.5 = 275 km >= 100 km.
  for (double angle : {0.0, kPi / 6}) {
    const sdk::Collision c{sphere_mass(500e3), 500e3, sphere_mass(50e3), 50e3, 3e3, angle};
    const auto t = target.evaluate_one(c), i = inter.evaluate_one(c);
    EXPECT_EQ(i.q, t.q) << angle;  // alpha = 1 exactly: the same products in the same order
    EXPECT_EQ(i.m_tr, t.m_tr) << angle;
    EXPECT_EQ(i.regime, t.regime) << angle;
    const auto d = inter.details(c);
    EXPECT_EQ(detail(d, "m_prime"), c.impactor_mass) << angle;
    EXPECT_EQ(detail(d, "q_interacting"), t.q) << angle;
    EXPECT_EQ(detail(d, "q"), i.q) << angle;
    // the other choices report m_prime and q_interacting too
    EXPECT_EQ(detail(target.details(c), "q_interacting"), detail(d, "q_interacting")) << angle;
  }
}

// A grazing impact, l < 2 r: R = 500 km, r = 50 km, theta = 1.2 rad. By hand:
//   sin 1.2 = 0.932039085967226, l = 550 km x (1 - 0.932039085967226) = 37.3785027180 km,
//   alpha = (3 r l^2 - l^3) / (4 r^3) = (3 x 50 x 37.37850^2 - 37.37850^3) / (4 x 50^3)  [km^3 / km^3]
//         = (209572.870 - 52223.467) / 500000 = 0.3146988;
// python3: l = 550e3*(1-math.sin(1.2)); (3*50e3*l**2 - l**3)/(4*50e3**3) = 0.3146988051784347
// and Q_interacting = alpha Q_target, M_tr = M (1 - alpha Q_target / (2 Q*_D)).
TEST(ScalingPowerLaw, InteractingGrazingImpactScalesQByAlpha) {
  const PowerLawModel target = model("{preset: movshovitz-ice}");
  const PowerLawModel inter = model("{preset: movshovitz-ice, energy: interacting}");
  const sdk::Collision c{sphere_mass(500e3), 500e3, sphere_mass(50e3), 50e3, 6e3, 1.2};
  const double l = 550e3 * (1 - 0.932039085967226);
  EXPECT_NEAR(l, 37378.5027180, 1e-3);
  const double alpha = (3 * 50e3 * l * l - l * l * l) / (4 * 50e3 * 50e3 * 50e3);
  EXPECT_NEAR(alpha, 0.3146988051784347, 1e-9);
  EXPECT_NEAR(alpha_of(c), alpha, 1e-12);
  const auto t = target.evaluate_one(c), i = inter.evaluate_one(c);
  EXPECT_NEAR(i.q, alpha * t.q, 1e-12 * t.q);
  EXPECT_EQ(i.q_star, t.q_star);
  EXPECT_NEAR(i.m_tr, c.target_mass * std::max(0.0, 1 - 0.5 * alpha * t.q / t.q_star), 1e-12 * c.target_mass);
  EXPECT_GT(i.m_tr, t.m_tr);  // less energy counted, more remnant
  const auto d = inter.details(c);
  EXPECT_NEAR(detail(d, "m_prime"), alpha * c.impactor_mass, 1e-12 * c.impactor_mass);
  EXPECT_EQ(detail(d, "q_interacting"), i.q);
  EXPECT_EQ(detail(d, "q_target"), t.q);
  // theta = 90 deg: l = 0, nothing interacts, Q = 0 and the target is untouched.
  const auto edge = inter.evaluate_one({c.target_mass, c.target_radius, c.impactor_mass, c.impactor_radius, c.speed,
                                        kPi / 2});
  EXPECT_EQ(edge.q, 0.0);
  EXPECT_EQ(edge.m_tr, c.target_mass);
}

// Consistency with our SPH result. Our SPH runs of a 200 km ice impactor on a 1000 km ice
// target (both 1000 kg/m^3, head-on) keep half the mass bound up to 13.42 km/s at 32 nodes
// across (docs/results.md; falling with resolution), the seed reports about 13 km/s (60 across).
// There m/M = (200/1000)^3 = 1/125, so Q = m v^2 / (2 M) = v^2 / 250: 7.20e5 J/kg at 13.42 km/s
// and 6.76e5 J/kg at 13 km/s. movshovitz-ice gives Q*_D(1000 km) = 0.05 x (1e6)^1.1876 =
// 6.68e5 J/kg, so its V50 (M_tr = M/2, i.e. Q = Q*_D: v = sqrt(2 Q*_D M / m) = sqrt(250 Q*_D))
// is 12.92 km/s: the preset is the power law that reproduces the seed's own SPH threshold.
// Asserted: within 10 % of 13 km/s (not of our 13.42, which is not converged), with alpha = 1
// head-on, so target and interacting agree.
TEST(ScalingPowerLaw, MovshovitzIceV50MatchesTheSphThreshold) {
  const double R = 1000e3, r = 200e3, M = sphere_mass(R), m = sphere_mass(r);
  EXPECT_NEAR(M / m, 125.0, 1e-9);
  for (const char* yaml : {"{preset: movshovitz-ice}", "{preset: movshovitz-ice, energy: interacting}"}) {
    const PowerLawModel pl = model(yaml);
    const double q_star = pl.q_d_star(R);
    EXPECT_NEAR(q_star, 6.68e5, 0.01e5) << yaml;
    const double v50 = std::sqrt(2 * q_star * M / m);
    EXPECT_NEAR(v50, 13e3, 0.10 * 13e3) << yaml;
    EXPECT_NEAR(v50, 12920.0, 1.0) << yaml;  // 12919.8 m/s by python3
    const auto at = pl.evaluate_one({M, R, m, r, v50, 0.0});
    EXPECT_NEAR(at.m_tr, 0.5 * M, 1e-12 * M) << yaml;
    // Our SPH and the seed's speeds straddle it: at 13.42 km/s less than half stays, at 12 more.
    EXPECT_LT(pl.evaluate_one({M, R, m, r, 13.42e3, 0.0}).m_tr, 0.5 * M) << yaml;
    EXPECT_GT(pl.evaluate_one({M, R, m, r, 12e3, 0.0}).m_tr, 0.5 * M) << yaml;
    // Q at 13 and 13.42 km/s as in the comment.
    EXPECT_NEAR(pl.evaluate_one({M, R, m, r, 13e3, 0.0}).q, 6.76e5, 1e-9 * 6.76e5) << yaml;
    EXPECT_NEAR(pl.evaluate_one({M, R, m, r, 13.42e3, 0.0}).q, 7.203856e5, 1e-6 * 7.2e5) << yaml;
  }
}

// Also for interacting, whose Q reads the batch's impactor radii and angles (th up to 1.5 rad,
// r up to half R: grazing and whole-impactor cases both).
TEST(ScalingPowerLaw, BatchEqualsOneByOne) {
  for (const char* yaml : {"{preset: ba99-basalt-5kms}", "{preset: movshovitz-basalt, energy: interacting}"}) {
    SCOPED_TRACE(yaml);
    const PowerLawModel m = model(yaml);
    const std::size_t n = 8192;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> M(n), R(n), mi(n), r(n), v(n), th(n), m_tr(n), q(n), qs(n);
    std::vector<std::uint8_t> reg(n);
    for (std::size_t i = 0; i < n; ++i) {
      R[i] = 100e3 + 900e3 * u(rng);
      r[i] = R[i] * (0.01 + 0.5 * u(rng));
      M[i] = sphere_mass(R[i], 2700.0);
      mi[i] = sphere_mass(r[i], 2700.0);
      v[i] = 100.0 * std::pow(1000.0, u(rng));
      th[i] = 1.5 * u(rng);
    }
    m.evaluate({M, R, mi, r, v, th}, {m_tr, q, qs, reg});
    for (std::size_t i = 0; i < n; ++i) {
      const auto one = m.evaluate_one({M[i], R[i], mi[i], r[i], v[i], th[i]});
      ASSERT_EQ(one.m_tr, m_tr[i]) << i;
      ASSERT_EQ(one.q, q[i]) << i;
      ASSERT_EQ(one.q_star, qs[i]) << i;
      ASSERT_EQ(one.regime, reg[i]) << i;
    }
  }
}

TEST(ScalingPowerLaw, BadCollisionsNameTheIndex) {
  const PowerLawModel m = model("{B: 1, b: 1}");
  std::vector<double> M(2, 1e21), R(2, 5e5), mi(2, 1e19), r(2, 1e5), v{1e3, -1.0}, th(2, 0.0), out(2);
  std::vector<std::uint8_t> reg(2);
  try {
    m.evaluate({M, R, mi, r, v, th}, {out, out, out, reg});
    FAIL() << "negative speed accepted";
  } catch (const sdk::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("collision 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scaling.power-law"), std::string::npos) << e.what();
  }
}

}  // namespace
