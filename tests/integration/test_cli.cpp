// The `ejecta` command line: plugins, describe, docs, exit codes, and the rules (each from a bug
// seen in a peer code) that only a whole run can show (every flag reaches resolved.yaml,
// resolved.yaml round-trips exactly, --threads is honoured, non-ASCII log lines do not silence
// the log).
//
// Every command runs from the source folder with EJECTA_PLUGIN_PATH emptied, so that what the
// caller's environment holds cannot change the plugins found. Runs are tiny (6 nodes across, a
// few steps): the whole file takes a few seconds.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using ejecta::test::CommandResult;
using ejecta::test::read_text;
using ejecta::test::run_command;
using ejecta::test::scratch_dir;
using ejecta::test::shell_quote;
using ejecta::test::source_path;

using ejecta::test::show;

namespace {

// `cd <source> && EJECTA_PLUGIN_PATH=<plugin_path> ejecta ARGS...`
CommandResult ejecta(const std::vector<std::string>& args, const std::string& plugin_path = "") {
  std::string line = "cd " + shell_quote(EJECTA_SOURCE_DIR) + " && EJECTA_PLUGIN_PATH=" + shell_quote(plugin_path) +
                     " " + shell_quote(EJECTA_CLI);
  for (const auto& a : args) line += " " + shell_quote(a);
  return run_command(line);
}

// The cold collapse, shrunk to a few milliseconds: 6 nodes across (136 nodes), 3 steps.
std::vector<std::string> tiny_run(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"run", "scenarios/verification/cold_collapse.yaml", "--quiet", "--out", out.string(),
                                "--set", "bodies.sphere.nodes_across=6", "--set", "run.max_steps=3"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

// A small gravity-only scenario; `extra` is appended as more top-level YAML.
std::string small_scenario(const std::string& body_name, const std::string& timestep, const std::string& extra = "") {
  return "schema_version: 1\n"
         "bodies:\n"
         "  " + body_name + ": {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}\n"
         "physics:\n"
         "  gravity: {solver: direct, softening_factor: 0.5}\n"
         "timestep:\n" + timestep +
         "run: {end_time: 0.8 t_ff, max_steps: 3}\n" + extra;
}

// Everything after the first line (the "# Resolved by ejecta VERSION" comment).
std::string after_first_line(const std::string& text) {
  const auto nl = text.find('\n');
  return nl == std::string::npos ? std::string{} : text.substr(nl + 1);
}

// Node-by-node equality of two YAML trees (scalars compared as text, maps by key).
::testing::AssertionResult same_tree(const YAML::Node& a, const YAML::Node& b, const std::string& path = "") {
  if (a.Type() != b.Type()) return ::testing::AssertionFailure() << path << ": node types differ";
  switch (a.Type()) {
    case YAML::NodeType::Scalar:
      if (a.Scalar() != b.Scalar())
        return ::testing::AssertionFailure() << path << ": '" << a.Scalar() << "' vs '" << b.Scalar() << "'";
      return ::testing::AssertionSuccess();
    case YAML::NodeType::Sequence:
      if (a.size() != b.size()) return ::testing::AssertionFailure() << path << ": list lengths differ";
      for (std::size_t i = 0; i < a.size(); ++i)
        if (auto r = same_tree(a[i], b[i], path + "[" + std::to_string(i) + "]"); !r) return r;
      return ::testing::AssertionSuccess();
    case YAML::NodeType::Map: {
      if (a.size() != b.size()) return ::testing::AssertionFailure() << path << ": maps have different key counts";
      for (auto it = a.begin(); it != a.end(); ++it) {
        const std::string key = it->first.as<std::string>();
        if (!b[key]) return ::testing::AssertionFailure() << path << "." << key << ": missing on one side";
        if (auto r = same_tree(it->second, b[key], path + "." + key); !r) return r;
      }
      return ::testing::AssertionSuccess();
    }
    default:
      return ::testing::AssertionSuccess();
  }
}

json read_json(const fs::path& path) { return json::parse(read_text(path)); }

// ---- plugins -----------------------------------------------------------------------------------

struct Expected {
  const char* component;  // kind.name
  const char* library;    // file name
};
const Expected kFirstPlugins[] = {{"gravity.direct", "libejecta-gravity-direct.so"},
                                  {"placer.grid", "libejecta-placers.so"},
                                  {"timestep.acceleration", "libejecta-timestep.so"}};

TEST(CliPlugins, ListsEachComponentUnderItsLibrary) {
  const auto r = ejecta({"plugins"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  // Blocks: a line naming the library's path, then "  plugin NAME VERSION", then one line per component.
  std::istringstream in(r.out);
  std::string line, library;
  std::vector<std::pair<std::string, std::string>> seen;  // (library file name, component line)
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ') library = fs::path(line).filename().string();
    else if (line.starts_with("  ")) seen.emplace_back(library, line);
  }
  for (const auto& e : kFirstPlugins) {
    bool found = false;
    for (const auto& [lib, text] : seen)
      if (lib == e.library && text.find(std::string(e.component) + " ") != std::string::npos) found = true;
    EXPECT_TRUE(found) << e.component << " is not listed under " << e.library << "\n" << r.out;
  }
}

TEST(CliPlugins, JsonListsTheSame) {
  const auto r = ejecta({"plugins", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  json j;
  ASSERT_NO_THROW(j = json::parse(r.out)) << r.out;
  ASSERT_TRUE(j.contains("libraries")) << r.out;
  for (const auto& e : kFirstPlugins) {
    bool found = false;
    for (const auto& lib : j["libraries"]) {
      if (fs::path(lib.value("library", "")).filename() != e.library || !lib.contains("components")) continue;
      for (const auto& c : lib["components"])
        if (c.value("kind", "") + "." + c.value("name", "") == e.component) {
          found = true;
          EXPECT_FALSE(c.value("version", "").empty()) << e.component;
        }
    }
    EXPECT_TRUE(found) << e.component << " is not listed under " << e.library << "\n" << r.out;
  }
}

// ---- describe ----------------------------------------------------------------------------------

TEST(CliDescribe, GravityDirectPrintsItsParameters) {
  const auto r = ejecta({"describe", "gravity", "direct"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_NE(r.out.find("libejecta-gravity-direct.so"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("softening  (real [m], default unset, softening >= 0, finite)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("softening_factor  (real, default unset, softening_factor > 0, finite)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("G  (real [kg^-1 m^3 s^-2], default 6.6743e-11 kg^-1 m^3 s^-2, G > 0, finite)"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("Rules:"), std::string::npos) << "gravity.direct declares no rules\n" << r.out;
}

TEST(CliDescribe, GravityOctreePrintsItsParameters) {
  const auto r = ejecta({"describe", "gravity", "octree"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_NE(r.out.find("libejecta-gravity-octree.so"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("theta  (real, default 0.5, 0 < theta <= 1.5)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("criterion  (one of: geometric, relative, default geometric)"), std::string::npos) << r.out;
}

TEST(CliDescribe, JsonHasTypesUnitsAndDefaults) {
  const auto r = ejecta({"describe", "gravity", "direct", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  json j;
  ASSERT_NO_THROW(j = json::parse(r.out)) << r.out;
  std::map<std::string, json> params;
  for (const auto& p : j["parameters"]) params[p["name"].get<std::string>()] = p;
  ASSERT_TRUE(params.count("softening") && params.count("softening_factor") && params.count("G")) << r.out;
  EXPECT_EQ(params["softening"]["type"], "real [m]");
  EXPECT_EQ(params["softening"]["unit"], "m");
  EXPECT_EQ(params["softening_factor"]["default"], "unset");  // depends on the law and the scene
  EXPECT_EQ(params["softening_factor"]["range"], "softening_factor > 0, finite");
  EXPECT_FALSE(params["G"]["doc"].get<std::string>().empty());
  EXPECT_TRUE(j["rules"].is_array() && j["rules"].empty()) << r.out;
}

TEST(CliDescribe, RulesBetweenKeysArePrinted) {
  const auto r = ejecta({"describe", "eos", "tillotson"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_NE(r.out.find("\nRules:\n  `cold_eta_cut` only with `cold_expanded: zero-below-eta`\n"
                       "  `ramp_eta_high` only with `cold_expanded: ramp`\n"),
            std::string::npos)
      << r.out;
  const auto j_run = ejecta({"describe", "eos", "tillotson", "--json"});
  ASSERT_EQ(j_run.exit_code, 0) << show(j_run);
  const json j = json::parse(j_run.out);
  ASSERT_EQ(j["rules"].size(), 3u) << j_run.out;
  const json& first = j["rules"][0];
  EXPECT_EQ(first["kind"], "only_with");
  EXPECT_EQ(first["keys"], json({"cold_eta_cut", "cold_expanded"}));
  EXPECT_EQ(first["values"], json({"zero-below-eta"}));
  EXPECT_EQ(first["text"], "`cold_eta_cut` only with `cold_expanded: zero-below-eta`");
  // The octree's one rule, and the integer limit of an int member.
  const auto octree = ejecta({"describe", "gravity", "octree"});
  EXPECT_NE(octree.out.find("Rules:\n  `alpha` only with `criterion: relative`\n"), std::string::npos) << octree.out;
  const auto bound = ejecta({"describe", "analysis", "bound-mass"});
  EXPECT_NE(bound.out.find("max_iterations  (integer, default 50, 1 <= max_iterations <= 2147483647)"), std::string::npos)
      << bound.out;
}

TEST(CliDescribe, UnknownNameIsBadInputWithASuggestion) {
  const auto r = ejecta({"describe", "gravity", "drect"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("unknown gravity 'drect'; did you mean 'direct'?"), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("(known: direct"), std::string::npos) << show(r);
}

// ---- every CLI flag reaches resolved.yaml (no option parsed and then ignored) -----------------

TEST(CliFlags, SetChangesTheResolvedScenario) {
  const auto base = ejecta({"check", "scenarios/verification/cold_collapse.yaml", "--json"});
  ASSERT_EQ(base.exit_code, 0) << show(base);
  const auto set = ejecta({"check", "scenarios/verification/cold_collapse.yaml", "--json", "--set", "physics.gravity.softening_factor=0.25",
                           "--set", "run.end_time=100 s", "--set", "bodies.sphere.nodes_across=6"});
  ASSERT_EQ(set.exit_code, 0) << show(set);
  const YAML::Node before = YAML::Load(json::parse(base.out)["resolved"].get<std::string>());
  const YAML::Node after = YAML::Load(json::parse(set.out)["resolved"].get<std::string>());
  EXPECT_EQ(before["physics"]["gravity"]["softening_factor"].as<double>(), 0.5);
  EXPECT_EQ(after["physics"]["gravity"]["softening_factor"].as<double>(), 0.25);
  EXPECT_NE(before["run"]["end_time"].as<double>(), 100.0);
  EXPECT_EQ(after["run"]["end_time"].as<double>(), 100.0);
  EXPECT_EQ(before["bodies"]["sphere"]["nodes_across"].as<int>(), 20);
  EXPECT_EQ(after["bodies"]["sphere"]["nodes_across"].as<int>(), 6);
}

TEST(CliFlags, OutAndThreadsReachResolvedYamlAndTheManifest) {
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "run-out";
  const auto r = ejecta(tiny_run(out, {"--threads", "1"}));
  ASSERT_EQ(r.exit_code, 0) << show(r);
  ASSERT_TRUE(fs::exists(out / "resolved.yaml")) << "--out was not used as the output folder\n" << show(r);
  const YAML::Node resolved = YAML::LoadFile((out / "resolved.yaml").string());
  EXPECT_EQ(resolved["output"]["directory"].as<std::string>(), out.string());
  EXPECT_EQ(resolved["run"]["threads"].as<int>(), 1);
  EXPECT_EQ(resolved["run"]["max_steps"].as<int>(), 3);  // --set
  const json manifest = read_json(out / "manifest.json");
  EXPECT_EQ(manifest["threads"], 1);
  EXPECT_EQ(manifest["steps"], 3);
}

TEST(CliFlags, RestartReachesResolvedYamlAndIsUsed) {
  const fs::path dir = scratch_dir();
  const auto first = ejecta(tiny_run(dir / "first", {"--set", "run.checkpoint_every=1", "--set", "run.max_steps=2"}));
  ASSERT_EQ(first.exit_code, 0) << show(first);
  std::vector<fs::path> checkpoints;
  for (const auto& e : fs::directory_iterator(dir / "first"))
    if (e.path().filename().string().starts_with("checkpoint_")) checkpoints.push_back(e.path());
  ASSERT_FALSE(checkpoints.empty()) << "run.checkpoint_every=1 wrote no checkpoint";
  std::sort(checkpoints.begin(), checkpoints.end());
  const fs::path checkpoint = checkpoints.back();

  const auto second = ejecta(tiny_run(dir / "second", {"--restart", checkpoint.string()}));
  ASSERT_EQ(second.exit_code, 0) << show(second);
  const YAML::Node resolved = YAML::LoadFile((dir / "second" / "resolved.yaml").string());
  EXPECT_EQ(resolved["run"]["restart"].as<std::string>(), checkpoint.string());
  EXPECT_NE(read_text(dir / "second" / "run.log").find("restarted from " + checkpoint.string()), std::string::npos)
      << read_text(dir / "second" / "run.log");
  // Without --restart the key is there, unset.
  const YAML::Node plain = YAML::LoadFile((dir / "first" / "resolved.yaml").string());
  ASSERT_TRUE(plain["run"]["restart"].IsDefined());
  EXPECT_TRUE(plain["run"]["restart"].IsNull());
}

// ---- resolved.yaml round-trips exactly (sentinels such as infinity survive) ---------------------

TEST(CliResolved, RoundTripsExactlyWithAnInfiniteValue) {
  const fs::path dir = scratch_dir();
  const auto r = ejecta(tiny_run(dir / "a", {"--set", "timestep.dt_max=.inf", "--set", "run.end_time=1e-3 t_ff"}));
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const std::string written = read_text(dir / "a" / "resolved.yaml");
  ASSERT_TRUE(written.starts_with("# ")) << written;
  const YAML::Node tree = YAML::Load(written);
  EXPECT_TRUE(std::isinf(tree["timestep"]["dt_max"].as<double>()) && tree["timestep"]["dt_max"].as<double>() > 0)
      << "dt_max: " << tree["timestep"]["dt_max"].as<std::string>();
  EXPECT_EQ(written.find("1.79769"), std::string::npos) << "infinity written as the largest double\n" << written;

  // check reads it back and prints the same document.
  const auto check = ejecta({"check", (dir / "a" / "resolved.yaml").string()});
  ASSERT_EQ(check.exit_code, 0) << show(check);
  const auto valid = check.out.find(": valid\n");
  ASSERT_NE(valid, std::string::npos) << check.out;
  const std::string reprinted = check.out.substr(valid + 8);
  EXPECT_EQ(after_first_line(reprinted), after_first_line(written));
  EXPECT_TRUE(same_tree(YAML::Load(reprinted), tree));

  // And a run of the resolved file resolves to the same scenario (but for its output folder).
  const auto again = ejecta({"run", (dir / "a" / "resolved.yaml").string(), "--quiet", "--out", (dir / "b").string()});
  ASSERT_EQ(again.exit_code, 0) << show(again);
  YAML::Node second = YAML::LoadFile((dir / "b" / "resolved.yaml").string());
  EXPECT_EQ(second["output"]["directory"].as<std::string>(), (dir / "b").string());
  second["output"]["directory"] = tree["output"]["directory"].as<std::string>();
  EXPECT_TRUE(same_tree(second, tree));
}

// plugin_paths are relative to the scenario file, and resolved.yaml sits in another folder (the
// output's): read back from there, it must still find the same plugins.
TEST(CliResolved, RelativePluginPathsSurviveTheMove) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "scene");
  const fs::path plugins = fs::path(EJECTA_TEST_PLUGIN_DIR) / "test-good";
  const std::string relative = fs::relative(plugins, dir / "scene").string();
  ASSERT_FALSE(fs::path(relative).is_absolute());
  write_file(dir / "scene" / "s.yaml",
             small_scenario("sphere", "  test-constant: {dt: 1 s}\n", "plugin_paths: [" + relative + "]\n"));
  const auto r = ejecta({"run", (dir / "scene" / "s.yaml").string(), "--quiet", "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const std::string written = read_text(dir / "out" / "resolved.yaml");
  const auto check = ejecta({"check", (dir / "out" / "resolved.yaml").string()});
  ASSERT_EQ(check.exit_code, 0) << show(check) << "\nresolved.yaml:\n" << written;
  const auto valid = check.out.find(": valid\n");
  ASSERT_NE(valid, std::string::npos) << check.out;
  EXPECT_EQ(after_first_line(check.out.substr(valid + 8)), after_first_line(written));
  const YAML::Node paths = YAML::Load(written)["plugin_paths"];
  ASSERT_EQ(paths.size(), 1u) << written;
  EXPECT_EQ(fs::canonical(paths[0].as<std::string>()), fs::canonical(plugins));
}

// ---- exit codes: 0 ok, 1 runtime failure, 2 bad input --------------------------------------------

TEST(CliExitCodes, GoodRunIsZero) {
  const fs::path dir = scratch_dir();
  const auto r = ejecta(tiny_run(dir / "ok"));
  EXPECT_EQ(r.exit_code, 0) << show(r);
  EXPECT_EQ(read_json(dir / "ok" / "manifest.json")["status"], "finished");
}

TEST(CliExitCodes, BadInputIsTwo) {
  const fs::path dir = scratch_dir();
  const auto bad_file = ejecta({"check", "tests/errors/unknown_unit.yaml"});
  EXPECT_EQ(bad_file.exit_code, 2) << show(bad_file);
  const auto bad_run = ejecta({"run", "tests/errors/unknown_unit.yaml", "--out", (dir / "x").string()});
  EXPECT_EQ(bad_run.exit_code, 2) << show(bad_run);
  const auto missing = ejecta({"check", (dir / "no-such-file.yaml").string()});
  EXPECT_EQ(missing.exit_code, 2) << show(missing);
  EXPECT_NE(missing.err.find("no-such-file.yaml"), std::string::npos) << show(missing);
  const auto option = ejecta({"run", "scenarios/verification/cold_collapse.yaml", "--no-such-option"});
  EXPECT_EQ(option.exit_code, 2) << show(option);
  const auto subcommand = ejecta({"frobnicate"});
  EXPECT_EQ(subcommand.exit_code, 2) << show(subcommand);
  const auto threads = ejecta({"run", "scenarios/verification/cold_collapse.yaml", "--threads", "-1"});
  EXPECT_EQ(threads.exit_code, 2) << show(threads);
}

// A timestep of zero must not go unnoticed (the run would spin forever). The test plugin's
// constant criterion votes 0:
// the run must stop with exit 1, naming the criterion, and say the step must be positive.
TEST(CliExitCodes, ZeroStepIsARuntimeFailureNamingTheCriterion) {
  const fs::path dir = scratch_dir();
  const std::string plugins = std::string(EJECTA_TEST_PLUGIN_DIR) + "/test-good";
  write_file(dir / "zero.yaml", small_scenario("sphere", "  test-constant: {dt: 0}\n"));
  // Found through the scenario's plugin_paths ...
  const auto r = ejecta({"run", (dir / "zero.yaml").string(), "--quiet", "--out", (dir / "a").string(), "--set",
                         "plugin_paths=[" + plugins + "]"});
  EXPECT_EQ(r.exit_code, 1) << show(r);
  EXPECT_NE(r.err.find("timestep criterion 'test-constant' voted dt = 0"), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("a step must be positive"), std::string::npos) << show(r);
  EXPECT_EQ(read_json(dir / "a" / "manifest.json")["status"], "failed");
  // ... and through EJECTA_PLUGIN_PATH.
  const auto env = ejecta({"run", (dir / "zero.yaml").string(), "--quiet", "--out", (dir / "b").string()}, plugins);
  EXPECT_EQ(env.exit_code, 1) << show(env);
  EXPECT_NE(env.err.find("timestep criterion 'test-constant' voted dt = 0"), std::string::npos) << show(env);
  // A negative step is refused the same way.
  const auto negative = ejecta({"run", (dir / "zero.yaml").string(), "--quiet", "--out", (dir / "c").string(),
                                "--set", "timestep.test-constant.dt=-1"}, plugins);
  EXPECT_EQ(negative.exit_code, 1) << show(negative);
  EXPECT_NE(negative.err.find("timestep criterion 'test-constant' voted dt = -1"), std::string::npos) << show(negative);
}

// ---- docs/reference.md is generated, and the committed one is current --------------------------

TEST(CliDocs, CommittedReferenceIsCurrent) {
  const auto r = ejecta({"docs", "--output", "-"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  ASSERT_FALSE(r.out.empty());
  const fs::path committed = source_path("docs/reference.md");
  ASSERT_TRUE(fs::exists(committed)) << "docs/reference.md is missing: run `build/release/bin/ejecta docs` "
                                        "from the source folder and commit the file";
  EXPECT_TRUE(read_text(committed) == r.out)
      << "docs/reference.md is stale (a parameter declaration changed): run `build/release/bin/ejecta docs` "
         "from the source folder and commit the result";
  // Defaults in the reference are the declared ones (docs must not contradict the defaults).
  EXPECT_NE(r.out.find("| `theta` | real | 0.5 |"), std::string::npos);
  EXPECT_NE(r.out.find("| `adaptive_softening` | boolean | false |"), std::string::npos);
}

// ---- logging survives non-ASCII text (a log must not die silently on one character) -----------

TEST(CliLogging, NonAsciiLineDoesNotSilenceTheNextOnes) {
  const fs::path dir = scratch_dir();
  const std::string name = "mañana-ρ₀-10°";
  write_file(dir / "utf8.yaml", small_scenario("\"" + name + "\"", "  acceleration: {fraction: 0.05}\n"));
  // Checkpoints log a line each: those must follow the body's line.
  const auto r = ejecta({"run", (dir / "utf8.yaml").string(), "--quiet", "--out", (dir / "out").string(), "--set",
                         "run.checkpoint_every=1"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  for (const auto& [where, text] : {std::pair<std::string, std::string>{"stderr", r.err},
                                    {"run.log", read_text(dir / "out" / "run.log")}}) {
    const std::string needle = "body " + name + ": 136 nodes";
    const auto at = text.find(needle);
    ASSERT_NE(at, std::string::npos) << where << " lacks \"" << needle << "\":\n" << text;
    const auto eol = text.find('\n', at);
    ASSERT_NE(eol, std::string::npos) << where << " ends on the non-ASCII line";
    const std::string rest = text.substr(eol + 1);
    EXPECT_NE(rest.find("[info] checkpoint "), std::string::npos) << where << ": no log line after the non-ASCII one:\n"
                                                                 << text;
  }
  EXPECT_EQ(read_json(dir / "out" / "manifest.json")["status"], "finished");
}

// ---- --threads is honoured and reported (no backend may ignore the thread count) ---------------

TEST(CliThreads, ManifestReportsTheFlag) {
  const fs::path dir = scratch_dir();
  for (int n : {1, 3}) {
    const fs::path out = dir / ("t" + std::to_string(n));
    const auto r = ejecta(tiny_run(out, {"--threads", std::to_string(n)}));
    ASSERT_EQ(r.exit_code, 0) << show(r);
    EXPECT_EQ(read_json(out / "manifest.json")["threads"], n);
    EXPECT_EQ(YAML::LoadFile((out / "resolved.yaml").string())["run"]["threads"].as<int>(), n);
    EXPECT_NE(read_text(out / "run.log").find("(" + std::to_string(n) + (n == 1 ? " thread" : " threads")),
              std::string::npos)
        << read_text(out / "run.log");
  }
}

}  // namespace

// A component that reads a field no other component declares (the Courant criterion without a
// hydro solver) is refused by `check` and by `run` before anything is written.
TEST(CliFieldChecks, CourantWithoutHydroIsRefusedBeforeAnyOutput) {
  const fs::path dir = scratch_dir();
  const fs::path scenario = dir / "courant.yaml";
  {
    std::ofstream f(scenario);
    f << "schema_version: 1\n"
         "bodies:\n  sphere: {radius: 1000 km, density: 1000, placer: grid, nodes_across: 6}\n"
         "physics:\n  gravity: {solver: direct, softening_factor: 0.5}\n"
         "timestep:\n  courant: {factor: 0.3}\n"
         "run: {end_time: 0.1 t_ff}\n";
  }
  const std::string expected = scenario.string() +
                               ": error: timestep.courant: needs a hydro solver (physics.hydro): the signal speed "
                               "comes from it; nothing was run";
  const auto check = ejecta::test::run_cli({"check", scenario.string()});
  EXPECT_EQ(check.exit_code, 2);
  EXPECT_NE(check.err.find(expected), std::string::npos) << check.err;
  const auto run = ejecta::test::run_cli({"run", scenario.string(), "--out", (dir / "out").string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << "a refused scene must leave no output folder";
}

TEST(CliThreads, ACountPastTheLimitIsRefusedByEveryCommandThatTakesOne) {
  // OpenMP's runtime crashes on counts like these; they are bad input (exit 2), named.
  const std::string quickstart = source_path("scenarios/quickstart.yaml").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", quickstart, "--threads", "100000"},
        std::vector<std::string>{"mc", source_path("scenarios/lhb-saturn.yaml").string(), "--threads", "100000"},
        std::vector<std::string>{"sweep", quickstart, "--vary", "impact.speed=3km/s,4km/s", "--threads", "100000"},
        std::vector<std::string>{"compare-placers", quickstart, "--threads", "100000"}}) {
    const CommandResult r = ejecta::test::run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args.front() << ": " << show(r);
    EXPECT_NE(r.err.find("--threads: Value 100000 not in range 0 to 1024"), std::string::npos) << args.front() << ": " << r.err;
  }
}

TEST(CliPlugins, AMalformedLibraryOnThePathIsListedAsRefusedAndNothingCrashes) {
  // A library whose entry has a null register function, on EJECTA_PLUGIN_PATH beside the real
  // ones: `ejecta plugins` lists it as refused, check and describe go on (they load what the
  // scene names), and docs, which documents every library, refuses it by name (exit 2).
  const std::string path = std::string(EJECTA_TEST_PLUGIN_DIR) + "/test-malformed:" + EJECTA_PLUGIN_BUILD_DIR;
  auto with = [&](const std::vector<std::string>& args) {
    std::string line = "cd " + shell_quote(EJECTA_SOURCE_DIR) + " && EJECTA_TEST_MALFORMED=null_register " +
                       "EJECTA_PLUGIN_PATH=" + shell_quote(path) + " " + shell_quote(EJECTA_CLI);
    for (const auto& a : args) line += " " + shell_quote(a);
    return run_command(line);
  };
  const auto plugins = with({"plugins", "--json"});
  ASSERT_EQ(plugins.exit_code, 0) << show(plugins);
  EXPECT_NE(plugins.out.find("has no register function in its entry"), std::string::npos) << plugins.out;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", "scenarios/quickstart.yaml"}, {"describe", "hydro", "sph"}}) {
    const auto r = with(args);
    EXPECT_EQ(r.exit_code, 0) << args[0] << "\n" << show(r);
  }
  const auto docs = with({"docs", "--output", (ejecta::test::scratch_dir() / "reference.md").string()});
  EXPECT_EQ(docs.exit_code, 2) << show(docs);
  EXPECT_NE(docs.err.find("libejecta-test-malformed.so' has no register function in its entry"), std::string::npos)
      << docs.err;
}

TEST(CliRanges, OptionRangesSayWhatTheyMeanAndCountsPastTheTypeAreRefused) {
  // Issue 22: CLI11's PositiveNumber printed its range up to DBL_MAX in 300 digits, and a seed
  // past 64 bits was clamped to 9223372036854775807 and run.
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"compare-placers", "scenarios/quickstart.yaml", "--gravity-times", "-1"},
       "--gravity-times: must be a finite number >= 0, got -1"},
      {{"mc", "scenarios/lhb-saturn.yaml", "--runs", "0"}, "--runs: must be at least 1, got 0"},
      {{"mc", "scenarios/lhb-saturn.yaml", "--seed", "99999999999999999999999"},
       "--seed: '99999999999999999999999' is past the largest whole number, 9223372036854775807"},
      {{"sweep", "scenarios/quickstart.yaml", "--vary", "impact.speed=1km/s", "--jobs", "1.5"},
       "--jobs: '1.5' is not a whole number"}};
  for (const auto& [args, expected] : cases) {
    const auto r = ejecta::test::run_cli_in_source(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << "\n" << show(r);
    EXPECT_NE(r.err.find(expected), std::string::npos) << args[0] << "\n" << r.err;
    EXPECT_EQ(r.err.find("179769313486"), std::string::npos) << r.err;
  }
}
