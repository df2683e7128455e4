// Units and quantities: SI values of every documented example, dimensions, scene units, and the
// exact text of each error (error messages are part of the interface, tested as text, as the
// scenarios of tests/errors/ are).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/units.hpp"

namespace {

using ejecta::sdk::Dimension;
using ejecta::sdk::InputError;
using ejecta::sdk::parse_quantity;
using ejecta::sdk::parse_unit;
using ejecta::sdk::Quantity;
using ejecta::sdk::UnitTable;
namespace dim = ejecta::sdk::dim;

constexpr Dimension kPower = dim::energy / dim::time;
constexpr Dimension kForce = dim::mass * dim::acceleration;

// Relative comparison, for values that are not exactly representable.
::testing::AssertionResult near_rel(double actual, double expected, double rel = 1e-12) {
  if (std::abs(actual - expected) <= rel * std::abs(expected))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "actual " << actual << " differs from expected " << expected << " by "
         << std::abs(actual - expected) / std::abs(expected) << " (relative), more than " << rel;
}

// The message of the InputError that parse_quantity throws, or "" if it does not throw.
std::string quantity_error(const std::string& text, const UnitTable* scene = nullptr) {
  try {
    (void)parse_quantity(text, scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string unit_error(const std::string& text, const UnitTable* scene = nullptr) {
  try {
    (void)parse_unit(text, scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// --- Dimension ----------------------------------------------------------------------------------

TEST(Dimension, SiUnitText) {
  EXPECT_EQ(dim::none.si_unit(), "1");
  EXPECT_EQ(dim::mass.si_unit(), "kg");
  EXPECT_EQ(dim::length.si_unit(), "m");
  EXPECT_EQ(dim::time.si_unit(), "s");
  EXPECT_EQ(dim::temperature.si_unit(), "K");
  EXPECT_EQ(dim::angle.si_unit(), "rad");
  EXPECT_EQ(dim::speed.si_unit(), "m s^-1");
  EXPECT_EQ(dim::acceleration.si_unit(), "m s^-2");
  EXPECT_EQ(dim::density.si_unit(), "kg m^-3");
  EXPECT_EQ(dim::energy.si_unit(), "J");
  EXPECT_EQ(dim::specific_energy.si_unit(), "m^2 s^-2");
  EXPECT_EQ(dim::pressure.si_unit(), "Pa");
  EXPECT_EQ(dim::angular_momentum.si_unit(), "kg m^2 s^-1");
  EXPECT_EQ((dim::energy / dim::mass / dim::temperature).si_unit(), "m^2 s^-2 K^-1");
  EXPECT_EQ((dim::angle / dim::time).si_unit(), "s^-1 rad");
  EXPECT_EQ(dim::temperature.pow(-1).si_unit(), "K^-1");
  EXPECT_EQ(dim::force.si_unit(), "N");
  EXPECT_EQ(dim::power.si_unit(), "W");
  // What si_unit writes (resolved.yaml, messages) reads back as the same dimension.
  for (const auto d : {dim::pressure, dim::energy, dim::force, dim::power, dim::specific_energy, dim::density,
                       dim::angular_momentum, dim::none})
    EXPECT_EQ(ejecta::sdk::parse_quantity("2.5 " + d.si_unit()).dimension, d) << d.si_unit();
}

TEST(Dimension, Names) {
  EXPECT_EQ(dim::none.name(), "dimensionless");
  EXPECT_EQ(dim::mass.name(), "mass");
  EXPECT_EQ(dim::length.name(), "length");
  EXPECT_EQ(dim::time.name(), "time");
  EXPECT_EQ(dim::temperature.name(), "temperature");
  EXPECT_EQ(dim::angle.name(), "angle");
  EXPECT_EQ(dim::speed.name(), "speed");
  EXPECT_EQ(dim::acceleration.name(), "acceleration");
  EXPECT_EQ(dim::density.name(), "density");
  EXPECT_EQ(dim::energy.name(), "energy");
  EXPECT_EQ(dim::specific_energy.name(), "specific energy");
  EXPECT_EQ(dim::specific_potential.name(), "specific energy");
  EXPECT_EQ(dim::pressure.name(), "pressure");
  EXPECT_EQ(dim::momentum.name(), "momentum");
  EXPECT_EQ(dim::angular_momentum.name(), "angular momentum");
  EXPECT_EQ(kPower.name(), "power");
  EXPECT_EQ(kForce.name(), "force");
  // Unnamed: the SI unit.
  EXPECT_EQ((dim::length.pow(3) / dim::mass / dim::time.pow(2)).name(), "kg^-1 m^3 s^-2");
  EXPECT_EQ(dim::time.pow(-1).name(), "s^-1");
}

TEST(Dimension, SiUnitRoundTrips) {
  const std::vector<Dimension> dims = {
      dim::none,     dim::mass,         dim::length,          dim::time,
      dim::angle,    dim::temperature,  dim::speed,           dim::acceleration,
      dim::density,  dim::energy,       dim::specific_energy, dim::pressure,
      dim::momentum, dim::angular_momentum, kPower,           kForce,
      dim::energy / dim::mass / dim::temperature,  Dimension{-3, 7, -1, 2, -2},
      Dimension{1, -1, 1, -1, 1}};
  for (const Dimension& d : dims) {
    SCOPED_TRACE(d.si_unit());
    const Quantity q = parse_unit(d.si_unit());
    EXPECT_EQ(q.value, 1.0);
    EXPECT_EQ(q.dimension, d);
  }
}

// --- Quantities: the documented examples ------------------------------------------------------

TEST(ParseQuantity, DocumentedExamples) {
  Quantity q = parse_quantity("1000 km");
  EXPECT_EQ(q.value, 1e6);
  EXPECT_EQ(q.dimension, dim::length);

  q = parse_quantity("13 km/s");
  EXPECT_EQ(q.value, 13e3);
  EXPECT_EQ(q.dimension, dim::speed);

  q = parse_quantity("0.917 g/cm^3");
  EXPECT_TRUE(near_rel(q.value, 917.0));
  EXPECT_EQ(q.dimension, dim::density);

  q = parse_quantity("3 deg");
  EXPECT_TRUE(near_rel(q.value, 3.0 * std::numbers::pi / 180.0, 1e-15));
  EXPECT_EQ(q.dimension, dim::angle);

  q = parse_quantity("9.47 GPa");
  EXPECT_TRUE(near_rel(q.value, 9.47e9));
  EXPECT_EQ(q.dimension, dim::pressure);

  q = parse_quantity("4.87e8 J/kg");
  EXPECT_TRUE(near_rel(q.value, 4.87e8));
  EXPECT_EQ(q.dimension, dim::specific_energy);

  q = parse_quantity("2 hr");
  EXPECT_EQ(q.value, 7200.0);
  EXPECT_EQ(q.dimension, dim::time);

  q = parse_quantity("1.5e3");
  EXPECT_EQ(q.value, 1500.0);
  EXPECT_EQ(q.dimension, dim::none);

  q = parse_quantity("-2.5 m s^-2");
  EXPECT_EQ(q.value, -2.5);
  EXPECT_EQ(q.dimension, dim::acceleration);

  q = parse_quantity("kg m^-3");
  EXPECT_EQ(q.value, 1.0);
  EXPECT_EQ(q.dimension, dim::density);
}

TEST(ParseQuantity, PlainNumbers) {
  EXPECT_EQ(parse_quantity("0").value, 0.0);
  EXPECT_EQ(parse_quantity("42").value, 42.0);
  EXPECT_EQ(parse_quantity("+42").value, 42.0);
  EXPECT_EQ(parse_quantity("-1e-3").value, -1e-3);
  EXPECT_EQ(parse_quantity(".5").value, 0.5);
  EXPECT_EQ(parse_quantity("5.").value, 5.0);
  EXPECT_EQ(parse_quantity("2E+2").value, 200.0);
  EXPECT_EQ(parse_quantity("  7  ").value, 7.0);
  EXPECT_EQ(parse_quantity("7").dimension, dim::none);
}

TEST(ParseQuantity, Infinity) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const char* text : {"inf", ".inf", "+inf", "Inf", ".Inf", "INF", "infinity"}) {
    SCOPED_TRACE(text);
    const Quantity q = parse_quantity(text);
    EXPECT_EQ(q.value, inf);
    EXPECT_EQ(q.dimension, dim::none);
  }
  for (const char* text : {"-inf", "-.inf", "-Infinity"}) {
    SCOPED_TRACE(text);
    EXPECT_EQ(parse_quantity(text).value, -inf);
  }
  const Quantity q = parse_quantity("inf km");
  EXPECT_EQ(q.value, inf);
  EXPECT_EQ(q.dimension, dim::length);
}

TEST(ParseQuantity, NanIsRefused) {
  EXPECT_EQ(quantity_error("nan"), "\"nan\": NaN is not a valid value");
  EXPECT_EQ(quantity_error(".nan"), "\".nan\": NaN is not a valid value");
  EXPECT_EQ(quantity_error("-NaN m"), "\"-NaN m\": NaN is not a valid value");
  EXPECT_THROW(parse_quantity(".NaN"), InputError);
}

TEST(ParseQuantity, NumberGluedToUnit) {
  EXPECT_EQ(parse_quantity("13km/s").value, 13e3);
  EXPECT_EQ(parse_quantity("1e3m").value, 1e3);
  // "5erg": the 'e' has no digits after it, so it starts the unit.
  const Quantity q = parse_quantity("5erg");
  EXPECT_TRUE(near_rel(q.value, 5e-7));
  EXPECT_EQ(q.dimension, dim::energy);
}

TEST(ParseQuantity, NumberOverUnit) {
  const Quantity q = parse_quantity("1e-5 /K");
  EXPECT_EQ(q.value, 1e-5);
  EXPECT_EQ(q.dimension, dim::temperature.pow(-1));
  const Quantity r = parse_quantity("3 1/s");
  EXPECT_EQ(r.value, 3.0);
  EXPECT_EQ(r.dimension, dim::time.pow(-1));
}

// --- Units --------------------------------------------------------------------------------------

struct UnitCase {
  const char* unit;
  double factor;
  Dimension dimension;
};

TEST(ParseUnit, TableOfUnits) {
  const double yr = 365.25 * 86400.0;
  const std::vector<UnitCase> cases = {
      {"m", 1.0, dim::length},
      {"km", 1e3, dim::length},
      {"cm", 1e-2, dim::length},
      {"mm", 1e-3, dim::length},
      {"um", 1e-6, dim::length},
      {"\xc2\xb5m", 1e-6, dim::length},  // micro sign
      {"\xce\xbcm", 1e-6, dim::length},  // Greek mu
      {"nm", 1e-9, dim::length},
      {"Mm", 1e6, dim::length},
      {"Gm", 1e9, dim::length},
      {"au", 149597870700.0, dim::length},
      {"g", 1e-3, dim::mass},
      {"kg", 1.0, dim::mass},
      {"mg", 1e-6, dim::mass},
      {"Mg", 1e3, dim::mass},
      {"s", 1.0, dim::time},
      {"ms", 1e-3, dim::time},
      {"us", 1e-6, dim::time},
      {"ns", 1e-9, dim::time},
      {"ks", 1e3, dim::time},
      {"min", 60.0, dim::time},
      {"hr", 3600.0, dim::time},
      {"h", 3600.0, dim::time},
      {"day", 86400.0, dim::time},
      {"yr", 31557600.0, dim::time},
      {"kyr", 1e3 * yr, dim::time},
      {"Myr", 1e6 * yr, dim::time},
      {"Gyr", 1e9 * yr, dim::time},
      {"K", 1.0, dim::temperature},
      {"rad", 1.0, dim::angle},
      {"deg", std::numbers::pi / 180.0, dim::angle},
      {"Pa", 1.0, dim::pressure},
      {"kPa", 1e3, dim::pressure},
      {"MPa", 1e6, dim::pressure},
      {"GPa", 1e9, dim::pressure},
      {"bar", 1e5, dim::pressure},
      {"kbar", 1e8, dim::pressure},
      {"Mbar", 1e11, dim::pressure},
      {"J", 1.0, dim::energy},
      {"kJ", 1e3, dim::energy},
      {"MJ", 1e6, dim::energy},
      {"erg", 1e-7, dim::energy},
      {"N", 1.0, kForce},
      {"kN", 1e3, kForce},
      {"dyn", 1e-5, kForce},
      {"W", 1.0, kPower},
      {"MW", 1e6, kPower},
      {"1", 1.0, dim::none},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.unit);
    const Quantity q = parse_unit(c.unit);
    EXPECT_TRUE(near_rel(q.value, c.factor, 1e-15));
    EXPECT_EQ(q.dimension, c.dimension) << q.dimension.si_unit();
  }
}

TEST(ParseUnit, ExactDecimalFactors) {
  // Factors are correctly rounded powers of ten, not products of rounded ones.
  EXPECT_EQ(parse_unit("kg").value, 1.0);
  EXPECT_EQ(parse_unit("mg").value, 1e-6);
  EXPECT_EQ(parse_unit("ng").value, 1e-12);
  EXPECT_EQ(parse_unit("cm").value, 1e-2);
  EXPECT_EQ(parse_unit("yr").value, 31557600.0);
}

TEST(ParseUnit, TonneIsNotDefined) {
  EXPECT_THROW(parse_unit("t"), InputError);
}

TEST(ParseUnit, Expressions) {
  Quantity q = parse_unit("km/s");
  EXPECT_EQ(q.value, 1e3);
  EXPECT_EQ(q.dimension, dim::speed);

  q = parse_unit("kg m^-3");
  EXPECT_EQ(q.value, 1.0);
  EXPECT_EQ(q.dimension, dim::density);

  q = parse_unit("kg*m^-3");
  EXPECT_EQ(q.dimension, dim::density);

  q = parse_unit("kg * m^-3");
  EXPECT_EQ(q.dimension, dim::density);

  // '/' divides by the next term only.
  q = parse_unit("J/kg/K");
  EXPECT_EQ(q.value, 1.0);
  EXPECT_EQ(q.dimension, dim::specific_energy / dim::temperature);
  EXPECT_EQ(parse_unit("J/kg/K").dimension, parse_unit("J kg^-1 K^-1").dimension);

  q = parse_unit("m/s^2");
  EXPECT_EQ(q.dimension, dim::acceleration);

  q = parse_unit("m / s / s");
  EXPECT_EQ(q.dimension, dim::acceleration);

  q = parse_unit("m/s kg");  // (m/s) * kg
  EXPECT_EQ(q.dimension, dim::momentum);

  q = parse_unit("g/cm^3");
  EXPECT_TRUE(near_rel(q.value, 1000.0));
  EXPECT_EQ(q.dimension, dim::density);

  q = parse_unit("m^+2 s^-2");
  EXPECT_EQ(q.dimension, dim::specific_energy);

  q = parse_unit("m^0");
  EXPECT_EQ(q.dimension, dim::none);

  q = parse_unit("1/s");
  EXPECT_EQ(q.value, 1.0);
  EXPECT_EQ(q.dimension, dim::time.pow(-1));

  q = parse_unit("deg/s");
  EXPECT_TRUE(near_rel(q.value, std::numbers::pi / 180.0, 1e-15));
  EXPECT_EQ(q.dimension, dim::angle / dim::time);

  q = parse_unit("erg/g");
  EXPECT_TRUE(near_rel(q.value, 1e-4));
  EXPECT_EQ(q.dimension, dim::specific_energy);

  q = parse_unit("km/hr");
  EXPECT_TRUE(near_rel(q.value, 1000.0 / 3600.0));
}

TEST(ParseUnit, MinIsMinutesAndMIsMetre) {
  EXPECT_EQ(parse_unit("min").value, 60.0);
  EXPECT_EQ(parse_unit("min").dimension, dim::time);
  EXPECT_EQ(parse_unit("m").value, 1.0);
  EXPECT_EQ(parse_unit("m").dimension, dim::length);
  EXPECT_EQ(parse_unit("ms").dimension, dim::time);
  EXPECT_EQ(parse_unit("m s").dimension, dim::length * dim::time);
}

TEST(ParseUnit, DimensionMismatchIsVisible) {
  // "3 km" is not an angle: the caller compares dimensions.
  EXPECT_NE(parse_quantity("3 km").dimension, dim::angle);
  EXPECT_NE(parse_quantity("3 deg").dimension, dim::none);
  EXPECT_NE(parse_quantity("13 km/s").dimension, dim::length);
  EXPECT_EQ(parse_quantity("3 deg").dimension.name(), "angle");
  EXPECT_EQ(parse_quantity("13 km/s").dimension.name(), "speed");
  EXPECT_EQ(parse_quantity("9.47 GPa").dimension.name(), "pressure");
}

// --- Scene units --------------------------------------------------------------------------------

TEST(SceneUnits, UsedInQuantitiesAndExpressions) {
  const UnitTable scene = {{"t_grav", {1800.0, dim::time}}, {"t_ff", {600.0, dim::time}},
                           {"R_target", {5e5, dim::length}}};
  Quantity q = parse_quantity("2 t_grav", &scene);
  EXPECT_EQ(q.value, 3600.0);
  EXPECT_EQ(q.dimension, dim::time);

  q = parse_quantity("0.5 t_ff", &scene);
  EXPECT_EQ(q.value, 300.0);

  q = parse_quantity("3 R_target/t_ff", &scene);
  EXPECT_EQ(q.value, 2500.0);
  EXPECT_EQ(q.dimension, dim::speed);

  q = parse_unit("t_grav^-1", &scene);
  EXPECT_EQ(q.value, 1.0 / 1800.0);
  EXPECT_EQ(q.dimension, dim::time.pow(-1));

  q = parse_quantity("t_grav", &scene);
  EXPECT_EQ(q.value, 1800.0);
}

TEST(SceneUnits, UnknownWithoutScene) {
  EXPECT_EQ(quantity_error("2 t_grav"), "unknown unit 't_grav' in \"2 t_grav\"");
}

TEST(SceneUnits, SuggestedForTypos) {
  const UnitTable scene = {{"t_grav", {1800.0, dim::time}}};
  EXPECT_EQ(quantity_error("2 t_gravv", &scene),
            "unknown unit 't_gravv' in \"2 t_gravv\"; did you mean 't_grav'?");
  EXPECT_EQ(quantity_error("2 t_garv", &scene),
            "unknown unit 't_garv' in \"2 t_garv\"; did you mean 't_grav'?");
}

TEST(SceneUnits, OverrideBuiltIns) {
  const UnitTable scene = {{"yr", {365.0 * 86400.0, dim::time}}};
  EXPECT_EQ(parse_quantity("1 yr", &scene).value, 365.0 * 86400.0);
  EXPECT_EQ(parse_quantity("1 yr").value, 365.25 * 86400.0);
}

// --- Errors: exact text -------------------------------------------------------------------------

TEST(UnitErrors, UnknownUnitWithSuggestion) {
  EXPECT_EQ(quantity_error("13 kn/s"), "unknown unit 'kn' in \"13 kn/s\"; did you mean 'km'?");
  EXPECT_EQ(quantity_error("3 dge"), "unknown unit 'dge' in \"3 dge\"; did you mean 'deg'?");
  EXPECT_EQ(quantity_error("9.47 Gpa"), "unknown unit 'Gpa' in \"9.47 Gpa\"; did you mean 'GPa'?");
  EXPECT_EQ(quantity_error("2 hrs"), "unknown unit 'hrs' in \"2 hrs\"; did you mean 'hr'?");
  EXPECT_EQ(unit_error("kn/s"), "unknown unit 'kn' in \"kn/s\"; did you mean 'km'?");
}

TEST(UnitErrors, WrongCaseIsSuggestedFirst) {
  EXPECT_EQ(unit_error("KM"), "unknown unit 'KM' in \"KM\"; did you mean 'km'?");
  EXPECT_EQ(unit_error("Kg"), "unknown unit 'Kg' in \"Kg\"; did you mean 'kg'?");
  EXPECT_EQ(unit_error("gpa"), "unknown unit 'gpa' in \"gpa\"; did you mean 'GPa'?");
  EXPECT_EQ(unit_error("m/S"), "unknown unit 'S' in \"m/S\"; did you mean 's'?");
  EXPECT_EQ(unit_error("MPA"), "unknown unit 'MPA' in \"MPA\"; did you mean 'MPa'?");
  EXPECT_EQ(unit_error("AU"), "unknown unit 'AU' in \"AU\"; did you mean 'au'?");
  const UnitTable scene = {{"t_grav", {1800.0, dim::time}}};
  EXPECT_EQ(unit_error("T_GRAV", &scene),
            "unknown unit 'T_GRAV' in \"T_GRAV\"; did you mean 't_grav'?");
}

TEST(UnitErrors, UnknownUnitWithoutSuggestion) {
  EXPECT_EQ(quantity_error("5 furlongs"), "unknown unit 'furlongs' in \"5 furlongs\"");
  EXPECT_EQ(unit_error("m/fortnight"), "unknown unit 'fortnight' in \"m/fortnight\"");
}

TEST(UnitErrors, MissingUnitAroundOperator) {
  EXPECT_EQ(quantity_error("13 km/"), "\"13 km/\": expected a unit after '/'");
  EXPECT_EQ(quantity_error("13 km/ "), "\"13 km/ \": expected a unit after '/'");
  EXPECT_EQ(quantity_error("13 km*"), "\"13 km*\": expected a unit after '*'");
  EXPECT_EQ(quantity_error("13 km//s"), "\"13 km//s\": expected a unit after '/'");
  EXPECT_EQ(quantity_error("13 km/*s"), "\"13 km/*s\": expected a unit after '/'");
  EXPECT_EQ(quantity_error("13 *km"), "\"13 *km\": expected a unit before '*'");
  EXPECT_EQ(unit_error("/s"), "\"/s\": expected a unit before '/'");
  EXPECT_EQ(unit_error(""), "\"\": expected a unit");
  EXPECT_EQ(unit_error("   "), "\"   \": expected a unit");
}

TEST(UnitErrors, NotANumber) {
  const std::string hint =
      ": expected a number, optionally followed by a unit (\"1000 km\", \"13 km/s\")";
  EXPECT_EQ(quantity_error("abc"), "\"abc\"" + hint);
  EXPECT_EQ(quantity_error(""), "\"\"" + hint);
  EXPECT_EQ(quantity_error("  "), "\"  \"" + hint);
  EXPECT_EQ(quantity_error("-"), "\"-\"" + hint);
  EXPECT_EQ(quantity_error("."), "\".\"" + hint);
  EXPECT_EQ(quantity_error("e5"), "\"e5\"" + hint);
  EXPECT_EQ(quantity_error("- 5 m"), "\"- 5 m\"" + hint);
  EXPECT_EQ(quantity_error("(13 km)"), "\"(13 km)\"" + hint);
}

TEST(UnitErrors, BadExponent) {
  EXPECT_EQ(unit_error("m^"), "\"m^\": expected an integer exponent after '^'");
  EXPECT_EQ(unit_error("m^-"), "\"m^-\": expected an integer exponent after '^'");
  EXPECT_EQ(unit_error("m^1.5"), "\"m^1.5\": expected an integer exponent after '^'");
  EXPECT_EQ(unit_error("m^x"), "\"m^x\": expected an integer exponent after '^'");
  EXPECT_EQ(unit_error("m^ 2"), "\"m^ 2\": expected an integer exponent after '^'");
  EXPECT_EQ(unit_error("m^200"), "\"m^200\": exponent out of range");
  EXPECT_EQ(unit_error("m^99999"), "\"m^99999\": exponent out of range");
}

TEST(UnitErrors, UnexpectedCharacter) {
  EXPECT_EQ(quantity_error("1.2.3"), "\"1.2.3\": unexpected character '.'");
  EXPECT_EQ(quantity_error("1,000 km"), "\"1,000 km\": unexpected character ','");
  EXPECT_EQ(quantity_error("13 km/s)"), "\"13 km/s)\": unexpected character ')'");
  EXPECT_EQ(unit_error("m-3"), "\"m-3\": unexpected character '-'");
}

TEST(UnitErrors, OutOfRange) {
  EXPECT_EQ(quantity_error("1e400"), "\"1e400\": number out of range");
  EXPECT_EQ(quantity_error("1e300 Gyr"), "\"1e300 Gyr\": value out of range");
  EXPECT_EQ(unit_error("Gyr^100"), "\"Gyr^100\": unit factor out of range");
}

TEST(UnitErrors, AreInputErrors) {
  EXPECT_THROW(parse_quantity("13 kn/s"), InputError);
  EXPECT_THROW(parse_quantity("abc"), InputError);
  EXPECT_THROW(parse_unit("m^"), InputError);
  EXPECT_THROW(parse_quantity("nan"), InputError);
}

}  // namespace
