// eos.tillotson (Melosh 1989 form; Benz & Asphaug 1999 Table II presets), exercised directly.
// Reference values are computed by hand from the formulas (the arithmetic is in the comments and
// in plugins/eos-tillotson/conformance-ice.yaml); each corner where peer codes differ or err gets
// a test: the expanded form is never chosen by density alone, regime switches are continuous,
// c_s^2 > 0 over the whole grid, every extreme input gives finite output, NaN is an error that
// names the index.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../../plugins/eos-tillotson/tillotson_eos.hpp"
#include "ejecta/sdk/eos.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "test_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
using ejecta::plugins::eos_tillotson::ColdExpanded;
using ejecta::plugins::eos_tillotson::Regime;
using ejecta::plugins::eos_tillotson::TillotsonEos;
using ejecta::plugins::eos_tillotson::TillotsonMaterial;
using ejecta::plugins::eos_tillotson::TillotsonOptions;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The resolved parameters as the scenario loader would hand them over: every declared name,
// defaults filled in, then the overrides.
sdk::Parameters resolved(const std::vector<std::pair<std::string, sdk::ParamValue>>& overrides = {}) {
  sdk::Parameters p;
  const sdk::ParameterSchema schema = TillotsonEos::declarations().schema();
  for (const auto& spec : schema.specs()) p.set(spec.name, spec.default_value);
  for (const auto& [name, value] : overrides) p.set(name, value);
  return p;
}

TillotsonEos ice(std::vector<std::pair<std::string, sdk::ParamValue>> extra = {}) {
  extra.insert(extra.begin(), {"preset", std::string("ice")});
  return TillotsonEos(resolved(extra));
}

double pressure(const sdk::Eos& eos, double rho, double u) {
  double p = 0, c = 0;
  eos.evaluate_one(rho, u, p, c);
  return p;
}
double sound_speed(const sdk::Eos& eos, double rho, double u) {
  double p = 0, c = 0;
  eos.evaluate_one(rho, u, p, c);
  return c;
}

std::string input_error(const sdk::Parameters& p) {
  try {
    TillotsonEos eos(p);
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// BA99 ice, written out.
constexpr double rho0 = 917, A = 9.47e9, B = 9.47e9, u0 = 1e7, u_iv = 7.73e5, u_cv = 3.04e6, a = 0.3, b = 0.1,
                 alpha = 10, beta = 5;

double ice_pc(double rho, double u) {  // P_c, Melosh (1989)
  const double eta = rho / rho0, mu = eta - 1, omega = u / (u0 * eta * eta) + 1;
  return (a + b / omega) * rho * u + A * mu + B * mu * mu;
}
double ice_pe(double rho, double u) {  // P_e, Melosh (1989)
  const double eta = rho / rho0, mu = eta - 1, omega = u / (u0 * eta * eta) + 1, z = 1 / eta - 1;
  return a * rho * u + (b * rho * u / omega + A * mu * std::exp(-beta * z)) * std::exp(-alpha * z * z);
}

// ---- reference values by hand ---------------------------------------------------------------

TEST(Tillotson, IceCompressedReferenceValueByHand) {
  // eta = 926.17/917 = 1.01, mu = 0.01, u = 0: P = A mu + B mu^2 = 9.47e7 + 9.47e5 = 9.5647e7 Pa.
  const TillotsonEos eos = ice();
  EXPECT_NEAR(pressure(eos, 926.17, 0.0), 9.5647e7, 9.5647e7 * 1e-12);
  EXPECT_EQ(eos.regime(926.17, 0.0), "compressed");
  // c_s^2 = (A + 2 B mu)/rho0 + (P/rho)(a + b) = 9.6594e9/917 + 9.5647e7/926.17 * 0.4.
  const double c2 = 9.6594e9 / 917.0 + 9.5647e7 / 926.17 * 0.4;
  EXPECT_NEAR(sound_speed(eos, 926.17, 0.0), std::sqrt(c2), std::sqrt(c2) * 1e-12);
}

TEST(Tillotson, IceCompressedHotValueByHand) {
  // eta = 2, u = u0: omega = 1.25, a + b/omega = 0.38: P = 0.38 * 1834 * 1e7 + A + B = 2.59092e10 Pa.
  EXPECT_NEAR(pressure(ice(), 1834.0, 1e7), 2.59092e10, 2.59092e10 * 1e-12);
}

TEST(Tillotson, IceExpandedValueByHand) {
  // eta = 0.5, z = 1, omega = 5: P = 0.3 * 4.585e9 + [9.17e7 - 4.735e9 e^-5] e^-10.
  const double expected = 1.3755e9 + (9.17e7 - 4.735e9 * std::exp(-5.0)) * std::exp(-10.0);
  EXPECT_NEAR(pressure(ice(), 458.5, 1e7), expected, expected * 1e-12);
  EXPECT_NEAR(expected, 1375502714.7260716, 1e-3);
  EXPECT_EQ(ice().regime(458.5, 1e7), "expanded");
}

TEST(Tillotson, IceHybridIsTheInterpolationInU) {
  const double rho = 871.15, u = 2e6;
  const double expected = ((u - u_iv) * ice_pe(rho, u) + (u_cv - u) * ice_pc(rho, u)) / (u_cv - u_iv);
  EXPECT_NEAR(pressure(ice(), rho, u), expected, std::abs(expected) * 1e-12);
  EXPECT_NEAR(expected, 265245067.04273021, 1e-3);
  EXPECT_EQ(ice().regime(rho, u), "hybrid");
}

TEST(Tillotson, ExpandedFormIsNeverChosenByDensityAlone) {
  // Below rho0 with u_iv < u < u_cv the state is hybrid, and with u <= u_iv it uses the
  // compressed form; a code choosing P_e for every rho < rho0 would give P_e here.
  const TillotsonEos eos = ice({{"pressure_floor", -kInf}});
  EXPECT_EQ(eos.regime(825.3, 2e6), "hybrid");
  EXPECT_NE(pressure(eos, 825.3, 2e6), ice_pe(825.3, 2e6));
  EXPECT_EQ(eos.regime(825.3, 1e5), "cold-expanded");
  EXPECT_NEAR(pressure(eos, 825.3, 1e5), ice_pc(825.3, 1e5), 1e-13 * std::abs(ice_pc(825.3, 1e5)));
  EXPECT_NE(pressure(eos, 825.3, 1e5), ice_pe(825.3, 1e5));
}

TEST(Tillotson, RegimeNamesAndTheirBoundaries) {
  const TillotsonEos eos = ice();
  EXPECT_EQ(eos.regime(rho0, 0.0), "compressed");    // rho >= rho0
  EXPECT_EQ(eos.regime(rho0, 1e9), "compressed");
  EXPECT_EQ(eos.regime(900.0, 0.0), "cold-expanded");
  EXPECT_EQ(eos.regime(900.0, u_iv), "cold-expanded");  // u <= u_iv
  EXPECT_EQ(eos.regime(900.0, std::nextafter(u_iv, kInf)), "hybrid");
  EXPECT_EQ(eos.regime(900.0, std::nextafter(u_cv, 0.0)), "hybrid");
  EXPECT_EQ(eos.regime(900.0, u_cv), "expanded");  // u >= u_cv
  EXPECT_EQ(eos.regime(1e-30, 1e9), "expanded");
  EXPECT_EQ(eos.state(900.0, u_iv).regime, Regime::cold_expanded);
}

// ---- presets and parameters -----------------------------------------------------------------

void expect_material(const TillotsonMaterial& m, const TillotsonMaterial& want) {
  EXPECT_EQ(m.rho0, want.rho0);
  EXPECT_EQ(m.A, want.A);
  EXPECT_EQ(m.B, want.B);
  EXPECT_EQ(m.u0, want.u0);
  EXPECT_EQ(m.u_iv, want.u_iv);
  EXPECT_EQ(m.u_cv, want.u_cv);
  EXPECT_EQ(m.a, want.a);
  EXPECT_EQ(m.b, want.b);
  EXPECT_EQ(m.alpha, want.alpha);
  EXPECT_EQ(m.beta, want.beta);
}

TEST(Tillotson, PresetsHoldBenzAsphaugTableTwoAndTheNamedVariants) {
  const TillotsonMaterial basalt{2700, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 1.82e7, 0.5, 1.5, 5, 5};
  const TillotsonMaterial ice_m{917, 9.47e9, 9.47e9, 1.0e7, 7.73e5, 3.04e6, 0.3, 0.1, 10, 5};
  expect_material(*TillotsonEos::preset("basalt"), basalt);
  expect_material(*TillotsonEos::preset("ice"), ice_m);
  TillotsonMaterial v = ice_m;
  v.B = 1.33e10;
  expect_material(*TillotsonEos::preset("pure-ice-spheral"), v);
  v = basalt;
  v.rho0 = 2900;
  expect_material(*TillotsonEos::preset("basalt-spheral"), v);
  v = ice_m;
  v.rho0 = 1293;
  v.A = 1.07e10;
  v.B = 6.5e10;
  expect_material(*TillotsonEos::preset("ice-melosh"), v);
  EXPECT_FALSE(TillotsonEos::preset("none"));
  EXPECT_FALSE(TillotsonEos::preset("granite"));
  for (const auto& name : TillotsonEos::preset_names()) {
    const TillotsonEos eos(resolved({{"preset", name}}));
    expect_material(eos.options().material, *TillotsonEos::preset(name));
    EXPECT_EQ(eos.reference_density(), TillotsonEos::preset(name)->rho0);
    // P(rho0, 0) = 0 exactly and c_s(rho0, 0) = c0 = sqrt(A/rho0) for every preset.
    EXPECT_EQ(pressure(eos, eos.reference_density(), 0.0), 0.0) << name;
    EXPECT_DOUBLE_EQ(sound_speed(eos, eos.reference_density(), 0.0), eos.reference_sound_speed()) << name;
  }
}

TEST(Tillotson, MaterialParametersOverrideThePreset) {
  const TillotsonEos overridden(resolved({{"preset", std::string("ice")}, {"B", 1.33e10}}));
  const TillotsonEos variant(resolved({{"preset", std::string("pure-ice-spheral")}}));
  expect_material(overridden.options().material, variant.options().material);
  // eta = 1.01: P = 9.47e9 * 0.01 + 1.33e10 * 1e-4 = 9.603e7 Pa.
  EXPECT_NEAR(pressure(overridden, 926.17, 0.0), 9.603e7, 9.603e7 * 1e-12);
}

TEST(Tillotson, ACustomParameterSetNeedsAllTenConstants) {
  const sdk::Parameters full = resolved({{"rho0", rho0}, {"A", A}, {"B", B}, {"u0", u0}, {"u_iv", u_iv},
                                         {"u_cv", u_cv}, {"a", a}, {"b", b}, {"alpha", alpha}, {"beta", beta}});
  const TillotsonEos custom(full);
  expect_material(custom.options().material, *TillotsonEos::preset("ice"));
  EXPECT_EQ(pressure(custom, 871.15, 2e6), pressure(ice(), 871.15, 2e6));

  EXPECT_EQ(input_error(resolved()),
            "eos.tillotson: no preset chosen and these material parameters are missing: rho0, A, B, u0, u_iv, "
            "u_cv, a, b, alpha, beta (give them all, or choose a preset: ice, basalt, pure-ice-spheral, "
            "basalt-spheral, ice-melosh)");
  const std::string partial = input_error(resolved({{"rho0", rho0}, {"A", A}, {"B", B}, {"u0", u0}}));
  EXPECT_NE(partial.find("missing: u_iv, u_cv, a, b, alpha, beta ("), std::string::npos) << partial;
}

TEST(Tillotson, CrossChecksOfTheConstantsAreRefusedWithTheValues) {
  EXPECT_EQ(input_error(resolved({{"preset", std::string("ice")}, {"u_cv", 5e5}})),
            "eos.tillotson: u_cv must be above u_iv = 773000 J/kg, got 500000 J/kg");
  EXPECT_EQ(input_error(resolved({{"preset", std::string("ice")}, {"ramp_eta_low", 0.95}})),
            "eos.tillotson: ramp_eta_low must be below ramp_eta_high = 0.925, got 0.95");
  // A single value out of its declared range is refused where the parameters are read.
  const sdk::ParameterSchema s = TillotsonEos::declarations().schema();
  EXPECT_NE(ejecta::test::loader_refusal(s, "{preset: ice, pressure_floor: 1e5}")
                .find("p.pressure_floor = 1e5 is out of range: expected pressure_floor <= 0"),
            std::string::npos);
  EXPECT_NE(ejecta::test::loader_refusal(s, "{preset: ice, sound_speed_floor: 0}")
                .find("p.sound_speed_floor = 0 is out of range: expected 0 < sound_speed_floor <= 1"),
            std::string::npos);
  EXPECT_NE(ejecta::test::loader_refusal(s, "{preset: ice, rho0: .inf}").find("expected rho0 > 0, finite"), std::string::npos);
}

TEST(Tillotson, RampAndCutKeysOnlyWithTheirOption) {
  const sdk::ParameterSchema s = TillotsonEos::declarations().schema();
  EXPECT_NE(ejecta::test::loader_refusal(s, "{preset: ice, cold_eta_cut: 0.8}", "m.yaml", "materials.ice")
                .find("m.yaml:1:29: error: materials.ice.cold_eta_cut: only `cold_expanded: zero-below-eta` takes "
                      "'cold_eta_cut' (here cold_expanded is none); set cold_expanded: zero-below-eta or remove "
                      "cold_eta_cut"),
            std::string::npos);
  EXPECT_EQ(ejecta::test::loader_refusal(s, "{preset: ice, cold_expanded: zero-below-eta, cold_eta_cut: 0.8}"), "");
  EXPECT_NE(ejecta::test::loader_refusal(s, "{preset: ice, cold_expanded: zero-below-eta, ramp_eta_low: 0.5}")
                .find("only `cold_expanded: ramp` takes 'ramp_eta_low'"),
            std::string::npos);
  // resolved.yaml writes every default: a key at its default value is not counted as set.
  EXPECT_EQ(ejecta::test::loader_refusal(s, "{preset: ice, cold_eta_cut: 0.9, ramp_eta_high: 0.925, ramp_eta_low: 0.875}"),
            "");
}

TEST(Tillotson, PresetNamesComeFromTheOneTable) {
  const auto presets = TillotsonEos::presets();
  ASSERT_EQ(presets.size(), TillotsonEos::preset_names().size());
  const sdk::ParameterSchema schema = TillotsonEos::declarations().schema();  // outlives the reference below
  const sdk::ParamSpec& preset = *schema.find("preset");
  ASSERT_EQ(preset.choices.size(), presets.size() + 1);
  EXPECT_EQ(preset.choices.front(), "none");
  for (std::size_t i = 0; i < presets.size(); ++i) {
    EXPECT_EQ(preset.choices[i + 1], presets[i].name);
    EXPECT_EQ(TillotsonEos::preset_names()[i], presets[i].name);
    EXPECT_NE(preset.doc.find(std::string(presets[i].name)), std::string::npos) << preset.doc;
    EXPECT_NE(preset.doc.find(std::string(presets[i].source)), std::string::npos) << preset.doc;
  }
}

TEST(Tillotson, SchemaDefaultsAreTheDocumentedOnes) {
  const sdk::ParameterSchema s = TillotsonEos::declarations().schema();
  EXPECT_EQ(std::get<std::string>(s.find("preset")->default_value), "none");
  EXPECT_EQ(std::get<std::string>(s.find("cold_expanded")->default_value), "none");
  EXPECT_EQ(std::get<double>(s.find("pressure_floor")->default_value), 0.0);
  EXPECT_EQ(std::get<double>(s.find("sound_speed_floor")->default_value), 0.01);
  EXPECT_EQ(std::get<double>(s.find("min_density")->default_value), 0.0);
  EXPECT_EQ(std::get<double>(s.find("cold_eta_cut")->default_value), 0.9);
  EXPECT_EQ(std::get<double>(s.find("ramp_eta_high")->default_value), 0.925);
  EXPECT_EQ(std::get<double>(s.find("ramp_eta_low")->default_value), 0.875);
  for (const char* name : {"rho0", "A", "B", "u0", "u_iv", "u_cv", "a", "b", "alpha", "beta"})
    EXPECT_TRUE(s.find(name)->optional()) << name;
  EXPECT_EQ(s.find("A")->dimension, sdk::dim::pressure);
  EXPECT_EQ(s.find("u_cv")->dimension, sdk::dim::specific_energy);
  EXPECT_EQ(s.find("rho0")->dimension, sdk::dim::density);
}

// ---- options --------------------------------------------------------------------------------

TEST(Tillotson, DefaultPressureFloorIsZeroNoTension) {
  // eta = 0.9, u = 0: P_c = -9.47e8 + 9.47e7 = -8.523e8 Pa.
  EXPECT_EQ(pressure(ice(), 825.3, 0.0), 0.0);
  EXPECT_NEAR(pressure(ice({{"pressure_floor", -kInf}}), 825.3, 0.0), -8.523e8, 1e-3);
  EXPECT_EQ(pressure(ice({{"pressure_floor", -1e8}}), 825.3, 0.0), -1e8);
  EXPECT_NE(ice().approximations().find("pressure floor 0 Pa (no tension)"), std::string::npos)
      << ice().approximations();
}

TEST(Tillotson, ZeroBelowEtaZeroesTheColdTermBelowTheCut) {
  const TillotsonEos eos = ice({{"cold_expanded", std::string("zero-below-eta")}, {"pressure_floor", -kInf}});
  EXPECT_EQ(pressure(eos, 0.89 * rho0, 0.0), 0.0);
  EXPECT_EQ(pressure(eos, 0.89 * rho0, 1e5), 0.0);
  EXPECT_NEAR(pressure(eos, 0.91 * rho0, 1e5), ice_pc(0.91 * rho0, 1e5), 1e-13 * std::abs(ice_pc(0.91 * rho0, 1e5)));
  // The cut moves with cold_eta_cut.
  const TillotsonEos cut(ice({{"cold_expanded", std::string("zero-below-eta")}, {"cold_eta_cut", 0.95},
                              {"pressure_floor", -kInf}}));
  EXPECT_EQ(pressure(cut, 0.93 * rho0, 1e5), 0.0);
  // In the hybrid regime only the P_c half is zeroed: P = (u - u_iv)/(u_cv - u_iv) P_e.
  const double rho = 0.5 * rho0, u = 2e6;
  EXPECT_NEAR(pressure(eos, rho, u), (u - u_iv) / (u_cv - u_iv) * ice_pe(rho, u), 1e-6 * std::abs(ice_pe(rho, u)));
  // Compressed and expanded states are untouched; c_s of a zeroed state is the floor.
  EXPECT_EQ(pressure(eos, 926.17, 0.0), pressure(ice(), 926.17, 0.0));
  EXPECT_EQ(pressure(eos, 458.5, 1e7), pressure(ice(), 458.5, 1e7));
  EXPECT_DOUBLE_EQ(sound_speed(eos, 0.5 * rho0, 0.0), 0.01 * eos.reference_sound_speed());
}

TEST(Tillotson, RampTakesTheColdTermLinearlyToZero) {
  const TillotsonEos eos = ice({{"cold_expanded", std::string("ramp")}, {"pressure_floor", -kInf}});
  EXPECT_NEAR(pressure(eos, 0.93 * rho0, 0.0), ice_pc(0.93 * rho0, 0.0), 1e-13 * std::abs(ice_pc(0.93 * rho0, 0.0)));  // above 0.925: unchanged
  EXPECT_NEAR(pressure(eos, 0.9 * rho0, 0.0), 0.5 * ice_pc(0.9 * rho0, 0.0), 1e-6 * std::abs(ice_pc(0.9 * rho0, 0.0)));
  EXPECT_EQ(pressure(eos, 0.87 * rho0, 0.0), 0.0);  // below 0.875: zero
  EXPECT_EQ(pressure(eos, 0.1 * rho0, 0.0), 0.0);
  // Continuous at both ends of the ramp.
  for (double eta : {0.925, 0.875}) {
    const double lo = pressure(eos, eta * rho0 * (1 - 1e-9), 0.0), hi = pressure(eos, eta * rho0 * (1 + 1e-9), 0.0);
    EXPECT_NEAR(lo, hi, 1e-6 * std::abs(ice_pc(eta * rho0, 0.0))) << eta;
  }
  const TillotsonEos moved(ice({{"cold_expanded", std::string("ramp")}, {"ramp_eta_high", 0.99},
                                {"ramp_eta_low", 0.95}, {"pressure_floor", -kInf}}));
  EXPECT_EQ(pressure(moved, 0.94 * rho0, 0.0), 0.0);
  EXPECT_NEAR(pressure(moved, 0.97 * rho0, 0.0), 0.5 * ice_pc(0.97 * rho0, 0.0), 1e-6 * std::abs(ice_pc(0.97 * rho0, 0.0)));
}

TEST(Tillotson, SoundSpeedFloorIsAFractionOfC0) {
  // eta = 0.1, u = 0: the analytic c_s^2 is negative (-1.198e7 m^2/s^2), so c_s is the floor.
  const TillotsonEos eos = ice();
  EXPECT_LT(eos.state(91.7, 0.0).raw_sound_speed_squared, 0.0);
  EXPECT_DOUBLE_EQ(sound_speed(eos, 91.7, 0.0), 0.01 * std::sqrt(A / rho0));
  EXPECT_DOUBLE_EQ(sound_speed(ice({{"sound_speed_floor", 0.05}}), 91.7, 0.0), 0.05 * std::sqrt(A / rho0));
  // Above the floor the floor changes nothing.
  EXPECT_EQ(sound_speed(ice({{"sound_speed_floor", 0.05}}), 926.17, 0.0), sound_speed(eos, 926.17, 0.0));
}

TEST(Tillotson, MinDensityEvaluatesLowerStatesThere) {
  const TillotsonEos eos = ice({{"min_density", 100.0}});
  EXPECT_EQ(pressure(eos, 50.0, 1e7), pressure(eos, 100.0, 1e7));
  EXPECT_EQ(sound_speed(eos, 1e-3, 1e7), sound_speed(eos, 100.0, 1e7));
  EXPECT_EQ(pressure(eos, 200.0, 1e7), pressure(ice(), 200.0, 1e7));
  EXPECT_DOUBLE_EQ(eos.density_guard(), 100.0);
  EXPECT_DOUBLE_EQ(ice().density_guard(), 1e-20 * rho0);
}

// ---- sound speed ----------------------------------------------------------------------------

// c_s^2 = dP/drho|_u + (P/rho^2) dP/du|_rho by central differences of the unfloored pressure.
double numerical_c2(const TillotsonEos& eos, double rho, double u) {
  const double hr = rho * 1e-6, hu = std::max(u, 1e3) * 1e-6;
  auto P = [&](double r, double e) { return eos.state(r, e).pressure; };
  const double dpdr = (P(rho + hr, u) - P(rho - hr, u)) / (2 * hr);
  // u < 0 is clamped to 0, so at u = 0 the difference is one-sided.
  const double dpdu = u >= hu ? (P(rho, u + hu) - P(rho, u - hu)) / (2 * hu) : (P(rho, u + hu) - P(rho, u)) / hu;
  return dpdr + P(rho, u) / (rho * rho) * dpdu;
}

TEST(Tillotson, SoundSpeedSquaredIsTheAnalyticThermodynamicDerivative) {
  // Compressed, cold-expanded and expanded states (away from the switches), for both presets and
  // the ramp: the analytic c_s^2 matches finite differences of P (c_s^2, not sqrt(dP/drho)).
  struct Case {
    std::vector<std::pair<std::string, sdk::ParamValue>> params;
    double rho, u;
  };
  const std::vector<Case> cases{
      {{{"preset", std::string("ice")}}, 926.17, 0.0},
      {{{"preset", std::string("ice")}}, 1834.0, 1e7},
      {{{"preset", std::string("ice")}}, 5000.0, 3e9},
      {{{"preset", std::string("ice")}, {"pressure_floor", -kInf}}, 825.3, 5e5},
      {{{"preset", std::string("ice")}}, 458.5, 1e7},
      {{{"preset", std::string("ice")}}, 700.0, 5e6},
      {{{"preset", std::string("ice")}}, 50.0, 1e8},
      {{{"preset", std::string("basalt")}}, 3000.0, 1e6},
      {{{"preset", std::string("basalt")}}, 1350.0, 1e8},
      {{{"preset", std::string("basalt")}}, 2000.0, 2e7},
      {{{"preset", std::string("ice")}, {"cold_expanded", std::string("ramp")}, {"pressure_floor", -kInf}}, 0.9 * rho0, 1e5},
  };
  for (const auto& c : cases) {
    const TillotsonEos eos(resolved(c.params));
    const double analytic = eos.state(c.rho, c.u).raw_sound_speed_squared;
    EXPECT_NEAR(analytic, numerical_c2(eos, c.rho, c.u), 1e-5 * std::abs(analytic))
        << "rho = " << c.rho << ", u = " << c.u << " (" << eos.regime(c.rho, c.u) << ")";
  }
  // In the hybrid regime c_s^2 is the same interpolation in u of the two forms' c_s^2.
  const TillotsonEos e = ice({{"pressure_floor", -kInf}});
  const double rho = 871.15, u = 2e6;
  // The two forms' c_s^2 at the same state, from instances whose switches put it in one regime.
  const TillotsonEos only_c = ice({{"pressure_floor", -kInf}, {"u_iv", 2.5e6}, {"u_cv", 3.04e6}});
  const TillotsonEos only_e = ice({{"pressure_floor", -kInf}, {"u_iv", 1e5}, {"u_cv", 1.5e6}});
  ASSERT_EQ(only_c.regime(rho, u), "cold-expanded");
  ASSERT_EQ(only_e.regime(rho, u), "expanded");
  const double we = (u - u_iv) / (u_cv - u_iv);
  const double expected = we * only_e.state(rho, u).raw_sound_speed_squared +
                          (1 - we) * only_c.state(rho, u).raw_sound_speed_squared;
  EXPECT_NEAR(e.state(rho, u).raw_sound_speed_squared, expected, 1e-12 * expected);
}

// ---- continuity at the regime switches (no pressure jump where the form changes) ------------

// The values at x(1 - 1e-9) and x(1 + 1e-9) may differ by 1e-6 of their size plus 4 times their
// change over the next 2e-9 x on either side: a steep but continuous P or c_s passes (c_s^2
// changes fast across u_cv far below rho0), a jump does not. The conformance tester's rule.
void expect_continuous(const TillotsonEos& eos, double rho, double u, bool vary_rho, const std::string& what) {
  auto at = [&](double f) { return vary_rho ? eos.state(rho * f, u) : eos.state(rho, u * f); };
  const auto m3 = at(1 - 3e-9), m1 = at(1 - 1e-9), p1 = at(1 + 1e-9), p3 = at(1 + 3e-9);
  ASSERT_NE(m1.regime, p1.regime) << what;
  auto allowed = [](double a3, double a1, double b1, double b3) {
    return 1e-6 * std::max(std::abs(a1), std::abs(b1)) + 4 * std::max(std::abs(b3 - b1), std::abs(a1 - a3));
  };
  EXPECT_LE(std::abs(p1.pressure - m1.pressure), allowed(m3.pressure, m1.pressure, p1.pressure, p3.pressure))
      << what << ": P " << m1.pressure << " | " << p1.pressure;
  EXPECT_LE(std::abs(p1.sound_speed - m1.sound_speed),
            allowed(m3.sound_speed, m1.sound_speed, p1.sound_speed, p3.sound_speed))
      << what << ": c_s " << m1.sound_speed << " | " << p1.sound_speed;
}

TEST(Tillotson, PressureAndSoundSpeedAreContinuousAcrossEverySwitch) {
  for (const char* preset : {"ice", "basalt", "pure-ice-spheral", "basalt-spheral", "ice-melosh"}) {
    for (const char* cold : {"none", "ramp", "zero-below-eta"}) {
      for (double floor : {0.0, -kInf}) {
        const TillotsonEos eos(resolved({{"preset", std::string(preset)}, {"cold_expanded", std::string(cold)},
                                         {"pressure_floor", floor}}));
        const TillotsonMaterial& m = eos.options().material;
        const std::string tag = std::string(preset) + "/" + cold + "/floor " + std::to_string(floor);
        // Across rho = rho0 for cold, hybrid and expanded energies.
        for (double u : {0.0, 1e3, 0.5 * m.u_iv, 0.5 * (m.u_iv + m.u_cv), 2 * m.u_cv, 1000 * m.u_cv})
          expect_continuous(eos, m.rho0, u, true, tag + " at rho0, u = " + std::to_string(u));
        // Across u_iv and u_cv for expanded densities (inside and outside the cut/ramp).
        for (double eta : {0.999, 0.95, 0.9, 0.7, 0.3, 1e-3, 1e-6})
          for (double u : {m.u_iv, m.u_cv})
            expect_continuous(eos, eta * m.rho0, u, false, tag + " at eta = " + std::to_string(eta) + ", u = " + std::to_string(u));
      }
    }
  }
}

// ---- c_s^2 > 0 and finite output everywhere -------------------------------------------------

TEST(Tillotson, SoundSpeedSquaredPositiveOverTheWholeGrid) {
  // rho in [1e-6 rho0, 20 rho0] x u in [0, 1000 u_cv], batch-evaluated, every preset and option.
  for (const auto& preset : TillotsonEos::preset_names()) {
    for (const char* cold : {"none", "ramp", "zero-below-eta"}) {
      const TillotsonEos eos(resolved({{"preset", preset}, {"cold_expanded", std::string(cold)}}));
      const TillotsonMaterial& m = eos.options().material;
      std::vector<double> rho, u;
      for (int i = 0; i < 200; ++i)
        for (int j = 0; j < 200; ++j) {
          rho.push_back(m.rho0 * 1e-6 * std::pow(2e7, i / 199.0));
          u.push_back(j < 100 ? 4 * m.u_cv * j / 99.0 : 1000 * m.u_cv * std::pow(1e-6, (199 - j) / 99.0));
        }
      std::vector<double> p(rho.size()), c(rho.size());
      eos.evaluate(rho, u, p, c);
      double min_c2 = kInf;
      for (std::size_t k = 0; k < p.size(); ++k) {
        ASSERT_TRUE(std::isfinite(p[k]) && std::isfinite(c[k])) << preset << "/" << cold << " rho " << rho[k] << " u " << u[k];
        min_c2 = std::min(min_c2, c[k] * c[k]);
      }
      EXPECT_GT(min_c2, 0.0) << preset << "/" << cold;
      EXPECT_GE(min_c2, 0.99 * 1e-4 * m.A / m.rho0) << preset << "/" << cold;
    }
  }
}

TEST(Tillotson, ExtremeInputsGiveFiniteOutput) {
  const std::vector<double> rhos{0.0, -5.0, 1e-300, 5e-324, 1e-6 * rho0, 0.5 * rho0, rho0, 1000 * rho0, 1e6 * rho0};
  const std::vector<double> us{-1e9, -1.0, 0.0, 5e-324, u_iv, u_cv, 1000 * u_cv, 1e15};
  for (const auto& preset : TillotsonEos::preset_names())
    for (const char* cold : {"none", "ramp", "zero-below-eta"})
      for (double floor : {0.0, -kInf}) {
        const TillotsonEos eos(resolved({{"preset", preset}, {"cold_expanded", std::string(cold)}, {"pressure_floor", floor}}));
        for (double r : rhos)
          for (double e : us) {
            const auto s = eos.state(r, e);
            EXPECT_TRUE(std::isfinite(s.pressure) && std::isfinite(s.sound_speed) && s.sound_speed > 0)
                << preset << "/" << cold << " rho = " << r << ", u = " << e << ": P = " << s.pressure
                << ", c_s = " << s.sound_speed;
          }
      }
  // rho -> 0 hot: only a rho u is left (the exponentials underflow to 0 cleanly).
  EXPECT_DOUBLE_EQ(pressure(ice(), 1e-6 * rho0, 1000 * u_cv), 0.3 * 1e-6 * rho0 * 1000 * u_cv);
  EXPECT_DOUBLE_EQ(pressure(ice(), 0.0, 1e7), pressure(ice(), 1e-20 * rho0, 1e7));
  // u < 0 is u = 0.
  EXPECT_EQ(pressure(ice(), 926.17, -1e5), pressure(ice(), 926.17, 0.0));
  EXPECT_EQ(sound_speed(ice(), 926.17, -1e5), sound_speed(ice(), 926.17, 0.0));
}

TEST(Tillotson, NonFiniteInputIsAnErrorNamingTheIndexAndValue) {
  const TillotsonEos eos = ice();
  std::vector<double> rho{917, 926.17, 800, kNaN, 900}, u{0, 0, 1e6, 0, 0}, p(5), c(5);
  try {
    eos.evaluate(rho, u, p, c);
    FAIL() << "no error for a NaN density";
  } catch (const sdk::RuntimeError& e) {
    EXPECT_EQ(std::string(e.what()),
              "eos.tillotson: non-finite input at index 3: density = nan kg/m^3, internal energy = 0 J/kg");
  }
  rho[3] = 900;
  u[1] = kInf;
  try {
    eos.evaluate(rho, u, p, c);
    FAIL() << "no error for an infinite energy";
  } catch (const sdk::RuntimeError& e) {
    EXPECT_EQ(std::string(e.what()),
              "eos.tillotson: non-finite input at index 1: density = 926.16999999999996 kg/m^3, internal "
              "energy = inf J/kg");
  }
  EXPECT_THROW((void)eos.regime(kNaN, 0.0), sdk::RuntimeError);
  EXPECT_THROW((void)eos.state(917.0, kNaN), sdk::RuntimeError);
  std::vector<double> short_p(4);
  EXPECT_THROW(eos.evaluate(rho, u, short_p, c), sdk::RuntimeError);
}

TEST(Tillotson, BatchEvaluationEqualsOneStateAtATime) {
  const TillotsonEos eos = ice({{"cold_expanded", std::string("ramp")}});
  std::vector<double> rho, u;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) {
      rho.push_back(rho0 * 1e-3 * std::pow(5e3, i / 49.0));
      u.push_back(10 * u_cv * j / 49.0);
    }
  std::vector<double> p(rho.size()), c(rho.size());
  eos.evaluate(rho, u, p, c);
  for (std::size_t k = 0; k < rho.size(); ++k) {
    const auto s = eos.state(rho[k], u[k]);
    ASSERT_EQ(p[k], s.pressure);
    ASSERT_EQ(c[k], s.sound_speed);
  }
}

// ---- density_for_pressure (sdk/eos.hpp): hydrostatic initial conditions (seed A3) ------------

TEST(Tillotson, DensityForPressureRecoversTheCompressedDensity) {
  for (const char* preset : {"ice", "basalt"}) {
    const TillotsonEos eos(resolved({{"preset", std::string(preset)}}));
    const double r0 = eos.reference_density();
    for (double eta : {1.0 + 1e-6, 1.001, 1.01, 1.1, 1.5, 3.0})
      for (double u : {0.0, 1e4, 1e6}) {
        const double rho = eta * r0;
        const double target = pressure(eos, rho, u);
        const double found = sdk::density_for_pressure(eos, target, u, r0, 2 * r0, 1e-14);
        EXPECT_NEAR(found, rho, 1e-10 * rho) << preset << " eta = " << eta << ", u = " << u;
      }
  }
}

}  // namespace
