// Parameter declarations (ParameterSchema, ParamSpec texts) and resolved values (Parameters).
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/parameters.hpp"

namespace {

using ejecta::sdk::ParameterSchema;
using ejecta::sdk::Parameters;
using ejecta::sdk::ParamSpec;
using ejecta::sdk::ParamType;
using ejecta::sdk::ParamValue;
using ejecta::sdk::RuntimeError;
namespace dim = ejecta::sdk::dim;

// The message of the RuntimeError that f throws, or "" if it does not throw.
template <class F>
std::string runtime_error_of(F&& f) {
  try {
    f();
  } catch (const RuntimeError& e) {
    return e.what();
  }
  return "";
}

// --- to_string, type_text, range_text -----------------------------------------------------------

TEST(ParamType, ToString) {
  EXPECT_STREQ(to_string(ParamType::real), "real");
  EXPECT_STREQ(to_string(ParamType::integer), "integer");
  EXPECT_STREQ(to_string(ParamType::boolean), "boolean");
  EXPECT_STREQ(to_string(ParamType::string), "string");
  EXPECT_STREQ(to_string(ParamType::choice), "choice");
  EXPECT_STREQ(to_string(ParamType::vec3), "vec3");
  EXPECT_STREQ(to_string(ParamType::string_list), "string_list");
}

TEST(ParamSpec, TypeText) {
  ParameterSchema s;
  EXPECT_EQ(s.real("radius", dim::length, "").type_text(), "real [m]");
  EXPECT_EQ(s.real("rho0", dim::density, "").type_text(), "real [kg m^-3]");
  EXPECT_EQ(s.real("speed", dim::speed, "").type_text(), "real [m s^-1]");
  EXPECT_EQ(s.real("angle", dim::angle, "").type_text(), "real [rad]");
  EXPECT_EQ(s.real("theta", dim::none, "").type_text(), "real");
  EXPECT_EQ(s.integer("n", "").type_text(), "integer");
  EXPECT_EQ(s.boolean("flag", "").type_text(), "boolean");
  EXPECT_EQ(s.string("path", "").type_text(), "string");
  EXPECT_EQ(s.choice("kernel", {"a", "b", "c"}, "").type_text(), "one of: a, b, c");
  EXPECT_EQ(s.vec3("position", dim::length, "").type_text(), "vec3 [m]");
  EXPECT_EQ(s.vec3("direction", dim::none, "").type_text(), "vec3");
  EXPECT_EQ(s.string_list("names", "").type_text(), "list of strings");
}

TEST(ParamSpec, RangeText) {
  ParameterSchema s;
  EXPECT_EQ(s.real("theta", dim::none, "").range(0.0, 1.5).range_text(), "0 <= theta <= 1.5");
  // A real is finite unless declared otherwise: an open side says so.
  EXPECT_EQ(s.real("softening", dim::length, "").positive().range_text(), "softening > 0, finite");
  EXPECT_EQ(s.real("free", dim::none, "").range_text(), "finite");
  EXPECT_EQ(s.real("unbounded", dim::none, "").infinite_allowed().range_text(), "");
  EXPECT_EQ(s.real("cap", dim::time, "").positive().infinite_allowed().range_text(), "cap > 0");
  EXPECT_EQ(s.real("a", dim::none, "").min(2.5).range_text(), "a >= 2.5, finite");
  EXPECT_EQ(s.real("b", dim::none, "").max(1e30).range_text(), "b <= 1e+30, finite");
  EXPECT_EQ(s.real("c", dim::none, "").max(1.0, true).range_text(), "c < 1, finite");
  EXPECT_EQ(s.real("d", dim::none, "").min(0.0, true).max(1.0).range_text(), "0 < d <= 1");
  EXPECT_EQ(s.real("e", dim::none, "").min(-1.0).max(0.25, true).range_text(), "-1 <= e < 0.25");
  EXPECT_EQ(s.integer("n", "").min(1).max(100).range_text(), "1 <= n <= 100");
  EXPECT_EQ(s.real("f", dim::none, "").min(0.1).range_text(), "f >= 0.1, finite");
}

// --- ParameterSchema ----------------------------------------------------------------------------

TEST(ParameterSchema, DeclaresInOrderWithRefinements) {
  ParameterSchema s;
  s.real("theta", dim::none, "opening angle").def(0.5).range(0.0, 1.5);
  s.real("radius", dim::length, "body radius").required();
  s.choice("kernel", {"cubic", "wendland_c2"}, "smoothing kernel").def(std::string("cubic"));
  s.vec3("velocity", dim::speed, "initial velocity");

  ASSERT_EQ(s.specs().size(), 4u);
  EXPECT_EQ(s.specs()[0].name, "theta");
  EXPECT_EQ(s.specs()[1].name, "radius");
  EXPECT_EQ(s.specs()[2].name, "kernel");
  EXPECT_EQ(s.specs()[3].name, "velocity");

  const ParamSpec* theta = s.find("theta");
  ASSERT_NE(theta, nullptr);
  EXPECT_EQ(theta->type, ParamType::real);
  EXPECT_EQ(theta->doc, "opening angle");
  EXPECT_EQ(std::get<double>(theta->default_value), 0.5);
  EXPECT_EQ(*theta->min_value, 0.0);
  EXPECT_EQ(*theta->max_value, 1.5);
  EXPECT_FALSE(theta->is_required);
  EXPECT_FALSE(theta->optional());

  const ParamSpec* radius = s.find("radius");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->dimension, dim::length);
  EXPECT_TRUE(radius->is_required);
  EXPECT_FALSE(radius->optional());

  const ParamSpec* kernel = s.find("kernel");
  ASSERT_NE(kernel, nullptr);
  EXPECT_EQ(kernel->type, ParamType::choice);
  EXPECT_EQ(kernel->choices, (std::vector<std::string>{"cubic", "wendland_c2"}));

  const ParamSpec* velocity = s.find("velocity");
  ASSERT_NE(velocity, nullptr);
  EXPECT_EQ(velocity->type, ParamType::vec3);
  EXPECT_EQ(velocity->dimension, dim::speed);
  EXPECT_TRUE(velocity->optional());

  EXPECT_EQ(s.find("thetaa"), nullptr);
  EXPECT_EQ(s.find(""), nullptr);
}

TEST(ParameterSchema, EveryAdderSetsItsType) {
  ParameterSchema s;
  EXPECT_EQ(s.real("a", dim::none, "").type, ParamType::real);
  EXPECT_EQ(s.integer("b", "").type, ParamType::integer);
  EXPECT_EQ(s.boolean("c", "").type, ParamType::boolean);
  EXPECT_EQ(s.string("d", "").type, ParamType::string);
  EXPECT_EQ(s.choice("e", {"x"}, "").type, ParamType::choice);
  EXPECT_EQ(s.vec3("f", dim::length, "").type, ParamType::vec3);
  EXPECT_EQ(s.string_list("g", "doc of g").type, ParamType::string_list);
  EXPECT_EQ(s.find("g")->doc, "doc of g");
}

TEST(ParameterSchema, DuplicateNameIsALogicError) {
  ParameterSchema s;
  s.real("theta", dim::none, "");
  EXPECT_THROW(s.real("theta", dim::none, ""), std::logic_error);
  EXPECT_THROW(s.integer("theta", ""), std::logic_error);  // whatever the type
  try {
    s.boolean("theta", "");
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()), "ejecta: parameter 'theta' is declared twice");
  }
  EXPECT_EQ(s.specs().size(), 1u);
}

TEST(ParameterSchema, DeclarationMistakesAreLogicErrors) {
  ParameterSchema s;
  EXPECT_THROW(s.real("", dim::none, ""), std::logic_error);
  EXPECT_THROW(s.choice("kernel", {}, ""), std::logic_error);
  EXPECT_TRUE(s.specs().empty());
}

// --- Parameters ---------------------------------------------------------------------------------

Parameters sample() {
  return Parameters({
      {"theta", 0.5},
      {"count", std::int64_t{12}},
      {"enabled", true},
      {"path", std::string("out/run")},
      {"kernel", std::string("wendland_c2")},
      {"position", Eigen::Vector3d(1.0, -2.0, 3.5)},
      {"fields", std::vector<std::string>{"rho", "u"}},
      {"seed", ParamValue{}},
      {"mass", std::int64_t{5}},
  });
}

TEST(Parameters, TypedAccess) {
  const Parameters p = sample();
  EXPECT_EQ(p.real("theta"), 0.5);
  EXPECT_EQ(p.integer("count"), 12);
  EXPECT_TRUE(p.boolean("enabled"));
  EXPECT_EQ(p.string("path"), "out/run");
  EXPECT_EQ(p.string("kernel"), "wendland_c2");
  EXPECT_EQ(p.vec3("position"), Eigen::Vector3d(1.0, -2.0, 3.5));
  EXPECT_EQ(p.string_list("fields"), (std::vector<std::string>{"rho", "u"}));
  EXPECT_EQ(std::get<double>(p.value("theta")), 0.5);
  EXPECT_EQ(p.values().size(), 9u);
}

TEST(Parameters, RealAcceptsAnInteger) {
  const Parameters p = sample();
  EXPECT_EQ(p.real("mass"), 5.0);
  EXPECT_EQ(p.real("count"), 12.0);
}

TEST(Parameters, IntegerRefusesAReal) {
  const Parameters p({{"n", 3.0}, {"m", 2.7}});
  EXPECT_THROW((void)p.integer("n"), RuntimeError);
  EXPECT_EQ(runtime_error_of([&] { (void)p.integer("m"); }),
            "parameter 'm' holds a real, not an integer");
}

TEST(Parameters, WrongTypeNamesTheParameter) {
  const Parameters p = sample();
  EXPECT_EQ(runtime_error_of([&] { (void)p.real("path"); }),
            "parameter 'path' holds a string, not a real");
  EXPECT_EQ(runtime_error_of([&] { (void)p.boolean("count"); }),
            "parameter 'count' holds an integer, not a boolean");
  EXPECT_EQ(runtime_error_of([&] { (void)p.string("enabled"); }),
            "parameter 'enabled' holds a boolean, not a string");
  EXPECT_EQ(runtime_error_of([&] { (void)p.vec3("fields"); }),
            "parameter 'fields' holds a list of strings, not a vec3");
  EXPECT_EQ(runtime_error_of([&] { (void)p.string_list("position"); }),
            "parameter 'position' holds a vec3, not a list of strings");
  EXPECT_EQ(runtime_error_of([&] { (void)p.integer("theta"); }),
            "parameter 'theta' holds a real, not an integer");
}

TEST(Parameters, UnknownNameNamesTheParameter) {
  const Parameters p({{"theta", 0.5}, {"softening", 1e3}});
  EXPECT_EQ(runtime_error_of([&] { (void)p.real("thta"); }),
            "unknown parameter 'thta'; did you mean 'theta'? (known: theta, softening)");
  EXPECT_EQ(runtime_error_of([&] { (void)p.value("xyzzy"); }),
            "unknown parameter 'xyzzy' (known: theta, softening)");
  EXPECT_EQ(runtime_error_of([&] { (void)Parameters().integer("n"); }),
            "unknown parameter 'n' (no parameters are set)");
  EXPECT_THROW((void)p.boolean("nope"), RuntimeError);
  EXPECT_THROW((void)p.string("nope"), RuntimeError);
  EXPECT_THROW((void)p.vec3("nope"), RuntimeError);
  EXPECT_THROW((void)p.string_list("nope"), RuntimeError);
}

TEST(Parameters, UnsetOptional) {
  const Parameters p = sample();
  EXPECT_FALSE(p.has("seed"));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(p.value("seed")));
  EXPECT_EQ(runtime_error_of([&] { (void)p.integer("seed"); }),
            "parameter 'seed' is not set (optional without a default; check has() first)");
  EXPECT_THROW((void)p.real("seed"), RuntimeError);
}

TEST(Parameters, Has) {
  const Parameters p = sample();
  EXPECT_TRUE(p.has("theta"));
  EXPECT_TRUE(p.has("enabled"));
  EXPECT_TRUE(p.has("fields"));
  EXPECT_FALSE(p.has("seed"));
  EXPECT_FALSE(p.has("undeclared"));
  EXPECT_FALSE(Parameters().has("theta"));
}

TEST(Parameters, SetReplacesOrAppends) {
  Parameters p({{"theta", 0.5}});
  p.set("theta", 0.7);
  ASSERT_EQ(p.values().size(), 1u);
  EXPECT_EQ(p.real("theta"), 0.7);

  p.set("count", std::int64_t{3});
  ASSERT_EQ(p.values().size(), 2u);
  EXPECT_EQ(p.values()[1].first, "count");
  EXPECT_EQ(p.integer("count"), 3);

  p.set("theta", std::string("now a string"));  // replacing may change the type
  EXPECT_EQ(p.string("theta"), "now a string");
  EXPECT_EQ(p.values()[0].first, "theta");

  p.set("seed", ParamValue{});
  EXPECT_FALSE(p.has("seed"));
  p.set("seed", std::int64_t{42});
  EXPECT_TRUE(p.has("seed"));
  EXPECT_EQ(p.integer("seed"), 42);
  EXPECT_EQ(p.values().size(), 3u);
}

}  // namespace
