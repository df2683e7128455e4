// sdk::Declarations (a key bound to a member of an options struct) and the rules between keys
// (sdk::ParamRule): the schema they produce, what read() fills in, and what the scenario loader
// refuses, with the place of the offending key.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ejecta/tools/reference_docs.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/error.hpp"
#include "test_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
namespace dim = sdk::dim;
using ejecta::test::loader_refusal;

enum class Mode { fast, exact };

struct Inner {
  double length = 2.0;
};

// One member of every kind a declaration binds.
struct Options {
  double theta = 0.5;
  std::optional<double> length;  // unset: no default
  double sentinel = 0.0;         // declared with no_default(): 0 means unset
  int leaf = 16;
  std::int64_t big = 1;
  std::size_t count = 3;
  bool flag = true;
  std::string name = "x";
  Mode mode = Mode::exact;
  std::string word = "b";
  bool iterate = false;
  Eigen::Vector3d where{1.0, 2.0, 3.0};
  std::vector<std::string> names{"a"};
  std::vector<double> radii{1.0, 2.0};
  std::optional<std::vector<double>> breaks;
  Inner inner;
};

sdk::Declarations<Inner> inner_declarations() {
  sdk::Declarations<Inner> d;
  d.real("inner_length", &Inner::length, dim::length, "a nested member").positive();
  return d;
}

const sdk::Declarations<Options>& declarations() {
  static const sdk::Declarations<Options> d = [] {
    sdk::Declarations<Options> d;
    d.real("theta", &Options::theta, dim::none, "opening angle").positive().max(1.5);
    d.real("length", &Options::length, dim::length, "a length").positive().finite();
    d.real("sentinel", &Options::sentinel, dim::none, "0: unset").no_default().positive();
    d.integer("leaf", &Options::leaf, "an int").min(1);
    d.integer("big", &Options::big, "an int64");
    d.integer("count", &Options::count, "a size_t");
    d.boolean("flag", &Options::flag, "a flag");
    d.string("name", &Options::name, "a name");
    d.choice("mode", &Options::mode, {{"fast", Mode::fast}, {"exact", Mode::exact}}, "an enum");
    d.choice("word", &Options::word, {"a", "b", "c"}, "a word");
    d.choice("method", &Options::iterate, {{"seed", false}, {"iterated", true}}, "a bool by words");
    d.vec3("where", &Options::where, dim::length, "a point");
    d.string_list("names", &Options::names, "names");
    d.real_list("radii", &Options::radii, dim::length, "radii").positive();
    d.real_list("breaks", &Options::breaks, dim::length, "optional list");
    d.include(&Options::inner, inner_declarations());
    return d;
  }();
  return d;
}

// Every declared key with its default, then the overrides: what the loader hands a component.
sdk::Parameters resolved(const std::vector<std::pair<std::string, sdk::ParamValue>>& overrides = {}) {
  sdk::Parameters p;
  for (const auto& s : declarations().schema().specs()) p.set(s.name, s.default_value);
  for (const auto& [n, v] : overrides) p.set(n, v);
  return p;
}

// ---- the schema ---------------------------------------------------------------------------------

TEST(Declarations, DefaultsComeFromTheStruct) {
  const sdk::ParameterSchema& s = declarations().schema();
  EXPECT_EQ(std::get<double>(s.find("theta")->default_value), 0.5);
  EXPECT_TRUE(s.find("length")->optional()) << "an empty optional: no default";
  EXPECT_TRUE(s.find("sentinel")->optional()) << "no_default()";
  EXPECT_EQ(std::get<std::int64_t>(s.find("leaf")->default_value), 16);
  EXPECT_EQ(std::get<std::int64_t>(s.find("count")->default_value), 3);
  EXPECT_EQ(std::get<bool>(s.find("flag")->default_value), true);
  EXPECT_EQ(std::get<std::string>(s.find("name")->default_value), "x");
  EXPECT_EQ(std::get<std::string>(s.find("mode")->default_value), "exact") << "the word of the enum's default";
  EXPECT_EQ(std::get<std::string>(s.find("word")->default_value), "b");
  EXPECT_EQ(std::get<std::string>(s.find("method")->default_value), "seed");
  EXPECT_EQ(std::get<Eigen::Vector3d>(s.find("where")->default_value), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(std::get<std::vector<std::string>>(s.find("names")->default_value), std::vector<std::string>{"a"});
  EXPECT_EQ(std::get<std::vector<double>>(s.find("radii")->default_value), (std::vector<double>{1.0, 2.0}));
  EXPECT_TRUE(s.find("breaks")->optional());
  EXPECT_EQ(std::get<double>(s.find("inner_length")->default_value), 2.0);
  // Types, dimensions and ranges as declared; the words of a choice in their order.
  EXPECT_EQ(s.find("length")->type_text(), "real [m]");
  EXPECT_EQ(s.find("theta")->range_text(), "0 < theta <= 1.5");
  EXPECT_EQ(s.find("length")->range_text(), "length > 0, finite");
  EXPECT_EQ(s.find("mode")->choices, (std::vector<std::string>{"fast", "exact"}));
  EXPECT_EQ(s.find("method")->type_text(), "one of: seed, iterated");
  EXPECT_EQ(s.specs().size(), 16u);
  EXPECT_EQ(s.specs().back().name, "inner_length") << "an included list comes where it is included";
}

TEST(Declarations, AnIntegerMemberDeclaresItsTypesLimits) {
  const sdk::ParameterSchema& s = declarations().schema();
  EXPECT_EQ(s.find("leaf")->range_text(), "1 <= leaf <= 2147483647") << "an int: its max, the declared min";
  EXPECT_EQ(s.find("big")->range_text(), "") << "a 64-bit member: the loader's own limits";
  EXPECT_EQ(s.find("count")->range_text(), "count >= 0") << "unsigned: no negative values";
}

TEST(Declarations, AValuePastAnIntMemberIsRefusedByTheLoaderWithItsPlace) {
  const std::string r = loader_refusal(declarations().schema(), "{leaf: 3000000000}", "s.yaml", "physics.gravity");
  EXPECT_NE(r.find("s.yaml:1:8: error: physics.gravity.leaf = 3000000000 is out of range: expected 1 <= leaf <= 2147483647"),
            std::string::npos)
      << r;
  EXPECT_NE(loader_refusal(declarations().schema(), "{count: -1}").find("expected count >= 0"), std::string::npos);
  EXPECT_EQ(loader_refusal(declarations().schema(), "{leaf: 2147483647, big: 3000000000}"), "");
}

TEST(Declarations, DeclarationMistakesAreLogicErrors) {
  struct Small {
    int n = 1;
    Mode mode = Mode::fast;
    std::string word = "zzz";
  };
  {
    sdk::Declarations<Small> d;
    d.integer("n", &Small::n, "").range(0, 1e12);  // wider than an int holds
    EXPECT_THROW((void)d.schema(), std::logic_error);
  }
  {
    sdk::Declarations<Small> d;
    EXPECT_THROW(d.choice("mode", &Small::mode, {{"exact", Mode::exact}}, ""), std::logic_error) << "no word for the default";
    EXPECT_THROW(d.choice("word", &Small::word, {"a", "b"}, ""), std::logic_error) << "the default is not a word";
  }
  sdk::ParameterSchema s;
  s.choice("profile", {"uniform", "plummer"}, "").def(std::string("uniform"));
  s.real("radius", dim::length, "").def(1.0);
  s.real("scale", dim::length, "");
  EXPECT_THROW(s.only_with("scale", "shape", {"box"}), std::logic_error) << "undeclared key";
  EXPECT_THROW(s.only_with("scale", "profile", {"plumer"}), std::logic_error) << "not a word of profile";
  EXPECT_THROW(s.only_with("scale", "radius", {"1"}), std::logic_error) << "a real is not compared with words";
  EXPECT_THROW(s.required_with("radius", "profile", {"plummer"}), std::logic_error) << "a default is never missing";
  EXPECT_THROW(s.one_of({"scale"}), std::logic_error) << "one key is no choice";
  EXPECT_NO_THROW(s.required_with("scale", "profile", {"plummer"}));
}

// ---- read() -------------------------------------------------------------------------------------

TEST(Declarations, ReadFillsEveryMember) {
  const Options o = declarations().read(resolved({{"theta", 1.25},
                                                  {"length", 7.0},
                                                  {"sentinel", 3.0},
                                                  {"leaf", std::int64_t{64}},
                                                  {"big", std::int64_t{5000000000}},
                                                  {"count", std::int64_t{12}},
                                                  {"flag", false},
                                                  {"name", std::string("y")},
                                                  {"mode", std::string("fast")},
                                                  {"word", std::string("c")},
                                                  {"method", std::string("iterated")},
                                                  {"where", Eigen::Vector3d(4, 5, 6)},
                                                  {"names", std::vector<std::string>{"p", "q"}},
                                                  {"radii", std::vector<double>{9.0}},
                                                  {"breaks", std::vector<double>{1.0, 2.0}},
                                                  {"inner_length", 8.0}}));
  EXPECT_EQ(o.theta, 1.25);
  EXPECT_EQ(o.length, 7.0);
  EXPECT_EQ(o.sentinel, 3.0);
  EXPECT_EQ(o.leaf, 64);
  EXPECT_EQ(o.big, 5000000000);
  EXPECT_EQ(o.count, 12u);
  EXPECT_FALSE(o.flag);
  EXPECT_EQ(o.name, "y");
  EXPECT_EQ(o.mode, Mode::fast);
  EXPECT_EQ(o.word, "c");
  EXPECT_TRUE(o.iterate);
  EXPECT_EQ(o.where, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(o.names, (std::vector<std::string>{"p", "q"}));
  EXPECT_EQ(o.radii, std::vector<double>{9.0});
  EXPECT_EQ(o.breaks, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(o.inner.length, 8.0);
}

TEST(Declarations, DefaultsReadBackAsTheStructsDefaults) {
  const Options o = declarations().read(resolved());
  const Options d;
  EXPECT_EQ(o.theta, d.theta);
  EXPECT_FALSE(o.length);
  EXPECT_EQ(o.sentinel, 0.0) << "unset: the struct's value";
  EXPECT_EQ(o.leaf, d.leaf);
  EXPECT_EQ(o.mode, d.mode);
  EXPECT_EQ(o.iterate, d.iterate);
  EXPECT_EQ(o.where, d.where);
  EXPECT_FALSE(o.breaks);
  EXPECT_EQ(o.inner.length, 2.0);
}

TEST(Declarations, ReadOnABaseKeepsWhatIsNotGiven) {
  // A preset's values as the base: only the keys that hold a value replace them.
  Options preset;
  preset.sentinel = 42.0;
  preset.length = 3.0;
  sdk::Parameters p = resolved({{"theta", 1.0}});
  const Options o = declarations().read(p, preset);
  EXPECT_EQ(o.sentinel, 42.0);
  EXPECT_EQ(o.length, 3.0);
  EXPECT_EQ(o.theta, 1.0);
}

TEST(Declarations, ThroughTheLoaderUnitsAndWordsArrive) {
  const sdk::Parameters p =
      ejecta::core::resolve_parameters(declarations().schema(), "{length: 2 km, mode: fast, method: iterated}", "test", "p");
  const Options o = declarations().read(p);
  EXPECT_EQ(o.length, 2000.0);
  EXPECT_EQ(o.mode, Mode::fast);
  EXPECT_TRUE(o.iterate);
  EXPECT_NE(loader_refusal(declarations().schema(), "{mode: slow}").find("expected one of fast, exact, got 'slow'"),
            std::string::npos);
  EXPECT_NE(loader_refusal(declarations().schema(), "{length: .inf}").find("expected length > 0, finite"), std::string::npos);
}

// ---- rules between keys -------------------------------------------------------------------------

// A body-like section: one of two resolutions, a profile with its own keys.
sdk::ParameterSchema body_schema() {
  sdk::ParameterSchema s;
  s.integer("across", "");
  s.integer("count", "");
  s.integer("layers", "");
  s.choice("profile", {"uniform", "power-law", "plummer"}, "").def(std::string("uniform"));
  s.real("exponent", dim::none, "");
  s.real("scale", dim::length, "").positive();
  s.real("margin", dim::none, "").def(0.5);
  s.boolean("relax", "").def(false);
  s.real("damping", dim::none, "");
  s.one_of({"across", "count"});
  s.at_most_one_of({"count", "layers"}).because("layers subdivide a count");
  s.only_with("exponent", "profile", {"power-law"});
  s.only_with("margin", "profile", {"plummer", "power-law"});
  s.required_with("scale", "profile", {"plummer"});
  s.needs("damping", "scale");
  return s;
}

TEST(Rules, OneOfWithTheSecondKeyLocated) {
  const auto s = body_schema();
  EXPECT_EQ(loader_refusal(s, "{across: 4}"), "");
  const std::string both = loader_refusal(s, "{across: 4, count: 9}", "b.yaml", "bodies.moon");
  EXPECT_NE(both.find("b.yaml:1:20: error: bodies.moon.count: give only one of 'across' and 'count' (both are set)"),
            std::string::npos)
      << both;
  const std::string neither = loader_refusal(s, "{profile: uniform}", "b.yaml", "bodies.moon");
  EXPECT_NE(neither.find("b.yaml:1:1: error: bodies.moon: give exactly one of 'across' and 'count' (neither is set)"),
            std::string::npos)
      << neither;
}

TEST(Rules, AtMostOneOfAllowsNone) {
  const auto s = body_schema();
  EXPECT_EQ(loader_refusal(s, "{across: 4, layers: 2}"), "");
  EXPECT_NE(loader_refusal(s, "{count: 4, layers: 2}").find("p.layers: give only one of 'count' and 'layers' (both are set)"),
            std::string::npos);
}

TEST(Rules, OnlyWithNamesBothKeysAndTheWayOut) {
  const auto s = body_schema();
  const std::string r = loader_refusal(s, "{across: 4, exponent: 2}", "b.yaml", "bodies.moon");
  EXPECT_NE(r.find("b.yaml:1:23: error: bodies.moon.exponent: only `profile: power-law` takes 'exponent' (here profile is "
                   "uniform); set profile: power-law or remove exponent"),
            std::string::npos)
      << r;
  EXPECT_EQ(loader_refusal(s, "{across: 4, profile: power-law, exponent: 2}"), "");
  EXPECT_NE(loader_refusal(s, "{across: 4, margin: 0.7}").find("only `profile: plummer` or `profile: power-law` takes 'margin'"),
            std::string::npos);
  // A key with a default is set only by a value other than the default (resolved.yaml writes it).
  EXPECT_EQ(loader_refusal(s, "{across: 4, margin: 0.5}"), "");
}

TEST(Rules, RequiredWithAndNeeds) {
  const auto s = body_schema();
  const std::string r = loader_refusal(s, "{across: 4, profile: plummer}", "b.yaml", "bodies.moon");
  EXPECT_NE(r.find("b.yaml:1:1: error: missing required key 'scale' in bodies.moon (`profile: plummer` needs it)"),
            std::string::npos)
      << r;
  EXPECT_EQ(loader_refusal(s, "{across: 4, profile: plummer, scale: 1 km}"), "");
  const std::string n = loader_refusal(s, "{across: 4, profile: plummer, scale: 1 km, damping: 1}");
  EXPECT_EQ(n, "");
  const std::string needs = loader_refusal(s, "{across: 4, damping: 1}", "b.yaml", "bodies.moon");
  EXPECT_NE(needs.find("b.yaml:1:22: error: bodies.moon.damping: needs 'scale' as well; give scale or remove damping"),
            std::string::npos)
      << needs;
}

TEST(Rules, ARuleOnAKeyWithABadValueIsLeftToThatKeysError) {
  // profile is misspelled: which keys belong to it is unknown, so only the word is reported.
  const std::string r = loader_refusal(body_schema(), "{across: 4, profile: plumer, exponent: 2}");
  EXPECT_NE(r.find("did you mean 'plummer'?"), std::string::npos) << r;
  EXPECT_EQ(r.find("takes 'exponent'"), std::string::npos) << r;
  EXPECT_NE(r.find("1 error;"), std::string::npos) << r;
}

TEST(Rules, TextAndDescribe) {
  const auto s = body_schema();
  ASSERT_EQ(s.rules().size(), 6u);
  EXPECT_EQ(s.rules()[0].text(), "exactly one of `across` and `count`");
  EXPECT_EQ(s.rules()[1].text(), "at most one of `count` and `layers` (layers subdivide a count)");
  EXPECT_EQ(s.rules()[2].text(), "`exponent` only with `profile: power-law`");
  EXPECT_EQ(s.rules()[3].text(), "`margin` only with `profile: plummer` or `profile: power-law`");
  EXPECT_EQ(s.rules()[4].text(), "`scale` required with `profile: plummer`");
  EXPECT_EQ(s.rules()[5].text(), "`damping` needs `scale`");
  EXPECT_STREQ(to_string(s.rules()[0].kind), "one_of");
  ejecta::core::RegistryEntry e;
  e.info = {"placer", "test", "1.0.0", "a test", body_schema()};
  const std::string text = ejecta::core::describe_component(e);
  EXPECT_NE(text.find("\nRules:\n  exactly one of `across` and `count`\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  `damping` needs `scale`\n"), std::string::npos) << text;
}

TEST(Rules, IncludedDeclarationsBringTheirRules) {
  struct Sub {
    std::string profile = "uniform";
    std::optional<double> scale;
  };
  struct Outer {
    Sub sub;
    double other = 1.0;
  };
  sdk::Declarations<Sub> sub;
  sub.choice("profile", &Sub::profile, {"uniform", "plummer"}, "");
  sub.real("scale", &Sub::scale, dim::length, "");
  sub.required_with("scale", "profile", {"plummer"});
  sdk::Declarations<Outer> d;
  d.real("other", &Outer::other, dim::none, "");
  d.include(&Outer::sub, sub);
  ASSERT_EQ(d.schema().rules().size(), 1u);
  EXPECT_NE(loader_refusal(d.schema(), "{profile: plummer}").find("missing required key 'scale'"), std::string::npos);
  const Outer o = d.read(ejecta::core::resolve_parameters(d.schema(), "{profile: plummer, scale: 3}", "t", "p"));
  EXPECT_EQ(o.sub.profile, "plummer");
  EXPECT_EQ(o.sub.scale, 3.0);
}

}  // namespace
