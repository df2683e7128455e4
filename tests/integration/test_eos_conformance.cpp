// The EOS conformance tester (core::run_eos_conformance and `ejecta eos-conformance`): every data
// file of the in-tree EOS plugins (plugins/*/conformance*.yaml, beside each plugin as in
// sdk/template) passes, and each deliberately wrong file in tests/conformance/eos/bad/ fails, naming
// the failing check (a wrong reference pressure, a wrong regime, a pressure jump at a regime
// switch, c_s = 0 on the grid) or is refused as bad input (exit 2).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ejecta/tools/eos_conformance.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/sdk/error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using ejecta::test::CommandResult;
using ejecta::test::run_command;
using ejecta::test::scratch_dir;
using ejecta::test::shell_quote;
using ejecta::test::source_path;

namespace {

ejecta::core::ConformanceReport run(const fs::path& file) {
  ejecta::core::Registry registry;
  ejecta::core::PluginLoader loader(registry);
  loader.set_search_paths({fs::path(EJECTA_PLUGIN_BUILD_DIR)});
  return ejecta::core::run_eos_conformance(file, loader);
}

std::string text(const ejecta::core::ConformanceReport& r) {
  std::string s;
  for (const auto& l : r.lines) s += l + "\n";
  return s;
}

const ejecta::core::ConformanceCheck* find(const ejecta::core::ConformanceReport& r, const std::string& name) {
  for (const auto& c : r.checks)
    if (c.name == name) return &c;
  return nullptr;
}

std::string input_error(const fs::path& file) {
  try {
    (void)run(file);
  } catch (const ejecta::sdk::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

CommandResult ejecta_cli(const std::vector<std::string>& args) {
  std::string line = "cd " + shell_quote(EJECTA_SOURCE_DIR) + " && EJECTA_PLUGIN_PATH= " + shell_quote(EJECTA_CLI);
  for (const auto& a : args) line += " " + shell_quote(a);
  return run_command(line);
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << body;
  return p;
}

TEST(EosConformance, EveryDataFilePasses) {
  std::vector<fs::path> files;
  for (const auto& plugin : fs::directory_iterator(source_path("plugins")))
    if (plugin.is_directory())
      for (const auto& e : fs::directory_iterator(plugin.path()))
        if (e.is_regular_file() && e.path().extension() == ".yaml" && e.path().stem().string().starts_with("conformance"))
          files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 4u);
  for (const char* required : {"eos-tillotson/conformance-ice.yaml", "eos-tillotson/conformance-basalt.yaml",
                               "eos-ideal-gas/conformance.yaml", "eos-tillotson/conformance-pure-ice-spheral.yaml"})
    EXPECT_TRUE(fs::exists(source_path("plugins") / required)) << required;
  for (const auto& f : files) {
    const auto report = run(f);
    EXPECT_TRUE(report.ok) << f << "\n" << text(report);
    EXPECT_EQ(report.lines.size(), report.checks.size());
    for (const auto& line : report.lines) EXPECT_EQ(line.rfind("PASS ", 0), 0u) << line;
  }
}

TEST(EosConformance, IceRunsEveryCheckOfTheDataFile) {
  const auto report = run(source_path("plugins/eos-tillotson/conformance-ice.yaml"));
  EXPECT_EQ(report.eos, "tillotson");
  for (const char* name : {"reference_states[0]", "zero_pressure_at_reference", "positive_sound_speed_squared",
                           "continuity_at_regime_switches", "monotone_in_density_compressed"})
    ASSERT_NE(find(report, name), nullptr) << name << "\n" << text(report);
  // The grid spans 1e-6 rho0 .. 20 rho0 and 0 .. 1000 u_cv; the smallest c_s^2 is the floor
  // (0.01 c0)^2 = 1e-4 A/rho0, and the switches at rho0, u_iv and u_cv are all found.
  EXPECT_NEAR(find(report, "positive_sound_speed_squared")->worst, 1e-4 * 9.47e9 / 917, 1e-6);
  const std::string cont = find(report, "continuity_at_regime_switches")->detail;
  for (const char* kind : {"cold-expanded | hybrid (in u)", "hybrid | expanded (in u)", "cold-expanded | compressed (in rho)",
                           "hybrid | compressed (in rho)", "expanded | compressed (in rho)"})
    EXPECT_NE(cont.find(kind), std::string::npos) << kind << "\n" << cont;
}

TEST(EosConformance, AWrongReferencePressureFailsAndIsNamed) {
  const auto report = run(source_path("tests/conformance/eos/bad/ice-wrong-pressure.yaml"));
  EXPECT_FALSE(report.ok);
  const auto* bad = find(report, "reference_states[1]");
  ASSERT_NE(bad, nullptr);
  EXPECT_FALSE(bad->passed);
  EXPECT_NEAR(bad->worst, std::abs(9.5647e7 - 9.6e7) / 9.6e7, 1e-9);
  EXPECT_TRUE(find(report, "reference_states[0]")->passed);
  EXPECT_TRUE(find(report, "zero_pressure_at_reference")->passed);
  const std::string t = text(report);
  EXPECT_NE(t.find("FAIL reference_states[1]: rho = 926.17 kg/m^3, u = 0 J/kg; P = 95647000 Pa (expected 96000000"),
            std::string::npos)
      << t;
}

TEST(EosConformance, AWrongRegimeFails) {
  const auto report = run(source_path("tests/conformance/eos/bad/ice-wrong-regime.yaml"));
  EXPECT_FALSE(report.ok);
  EXPECT_NE(text(report).find("FAIL reference_states[0]: rho = 825.3 kg/m^3, u = 2000000 J/kg; P = "), std::string::npos)
      << text(report);
  EXPECT_NE(text(report).find("regime 'hybrid' (expected 'expanded') <- wrong"), std::string::npos) << text(report);
}

TEST(EosConformance, APressureJumpAtARegimeSwitchFails) {
  // zero-below-eta with the cut at eta = 1 zeroes P_c just below rho0 while the compressed form
  // keeps its thermal term just above: a jump at rho0 for every u > 0.
  const auto report = run(source_path("tests/conformance/eos/bad/tillotson-jump-at-rho0.yaml"));
  EXPECT_FALSE(report.ok);
  const auto* c = find(report, "continuity_at_regime_switches");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->passed) << c->detail;
  EXPECT_GT(c->worst, 1.0);
  EXPECT_NE(c->detail.find("first jump at rho = 917"), std::string::npos) << c->detail;
  EXPECT_TRUE(find(report, "positive_sound_speed_squared")->passed);
}

TEST(EosConformance, AZeroSoundSpeedOnTheGridFails) {
  // An ideal gas at u = 0 has c_s = 0: a grid that includes u = 0 must fail the c_s^2 > 0 check.
  const auto report = run(source_path("tests/conformance/eos/bad/ideal-gas-cold-grid.yaml"));
  EXPECT_FALSE(report.ok);
  const auto* c = find(report, "positive_sound_speed_squared");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->passed);
  EXPECT_EQ(c->worst, 0.0);
  EXPECT_NE(c->detail.find("first failure at rho = 1e-06 kg/m^3, u = 0 J/kg"), std::string::npos) << c->detail;
}

TEST(EosConformance, BadInputIsRefusedWithEveryProblemAndItsPlace) {
  const fs::path dir = scratch_dir();
  const std::string e = input_error(source_path("tests/conformance/eos/bad/unknown-parameter.yaml"));
  EXPECT_NE(e.find("unknown-parameter.yaml:3:13: error: unknown key 'presett' in parameters; did you mean 'preset'?"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("parameters.cold_expanded: expected one of none, zero-below-eta, ramp, got 'rampp'; did you mean 'ramp'?"),
            std::string::npos)
      << e;

  const std::string unknown = input_error(write(dir, "unknown_eos.yaml", "eos: tilotson\nreference_states: [{rho: 1, u: 0}]\n"));
  EXPECT_NE(unknown.find("unknown_eos.yaml:1:6: error: eos: unknown eos 'tilotson'; did you mean 'tillotson'?"),
            std::string::npos)
      << unknown;
  EXPECT_NE(input_error(write(dir, "missing.yaml", "")).find("expected a map"), std::string::npos);
  EXPECT_NE(input_error(dir / "no-such-file.yaml").find("cannot read the EOS conformance data file"),
            std::string::npos);
  const std::string several = input_error(write(dir, "several.yaml",
                                                "eos: tillotson\n"
                                                "parameters: {preset: ice}\n"
                                                "reference_states:\n"
                                                "  - {rho: 1 km, u: 0, presure: 0}\n"
                                                "checks:\n"
                                                "  positive_sound_speed_squared: {rho: [1, 0, 10], u: [0, 1, 1]}\n"
                                                "  monotone: true\n"));
  EXPECT_NE(several.find("several.yaml:4:23: error: unknown key 'presure' in reference_states[0]; did you mean 'pressure'?"),
            std::string::npos)
      << several;
  EXPECT_NE(several.find("reference_states[0].rho: expected a density [kg m^-3], got '1 km' (a length [m])"),
            std::string::npos)
      << several;
  EXPECT_NE(several.find("checks.positive_sound_speed_squared.rho: expected finite lo < hi, got 1 and 0"), std::string::npos)
      << several;
  EXPECT_NE(several.find("checks.positive_sound_speed_squared.u[2]: expected a whole number of points, 2 to 1e6"),
            std::string::npos)
      << several;
  EXPECT_NE(several.find("unknown key 'monotone' in checks (allowed: zero_pressure_at_reference,"),
            std::string::npos)
      << several;
  // A wrong material parameter is reported by the EOS itself.
  EXPECT_NE(input_error(write(dir, "no_preset.yaml", "eos: tillotson\nparameters: {A: 1e10}\nreference_states: [{rho: 1, u: 0}]\n"))
                .find("no preset chosen and these material parameters are missing: rho0, B, u0"),
            std::string::npos);
}

TEST(EosConformance, UnitsAndGridListsAreAccepted) {
  const fs::path dir = scratch_dir();
  const auto report = run(write(dir, "units.yaml",
                                "eos: tillotson\n"
                                "parameters: {preset: ice, A: 9.47 GPa, rho0: 0.917 g/cm^3}\n"
                                "units: {u_cv: 3.04 MJ/kg}\n"
                                "reference_states:\n"
                                "  - {rho: 1.01 rho0, u: 0 J/kg, pressure: 95.647 MPa, rel_tol: 1e-10}\n"
                                "grid:\n"
                                "  - {rho: [0.5 rho0, 2 rho0, 31], u: [0, 2 u_cv, 31]}\n"
                                "  - {rho: [1e-3 rho0, 2 rho0, 11, log], u: [1 J/kg, 10 u_cv, 11, log]}\n"
                                "checks: {positive_sound_speed_squared: true, continuity_at_regime_switches: {rel_tol: 1e-8}}\n"));
  EXPECT_TRUE(report.ok) << text(report);
  EXPECT_NE(text(report).find("PASS positive_sound_speed_squared: 1082 states"), std::string::npos) << text(report);
}

TEST(EosConformance, CommandLineExitCodesAndJson) {
  const CommandResult ok = ejecta_cli({"eos-conformance", "plugins/eos-tillotson/conformance-ice.yaml"});
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("PASS reference_states[0]: rho = 926.17 kg/m^3, u = 0 J/kg; P = 95647000 Pa"), std::string::npos)
      << ok.out;
  EXPECT_NE(ok.out.find("15 of 15 checks passed"), std::string::npos) << ok.out;

  const CommandResult fail = ejecta_cli({"eos-conformance", "tests/conformance/eos/bad/ice-wrong-pressure.yaml"});
  EXPECT_EQ(fail.exit_code, 1) << fail.out << fail.err;
  EXPECT_NE(fail.out.find("FAIL reference_states[1]"), std::string::npos) << fail.out;
  EXPECT_NE(fail.out.find("2 of 3 checks passed"), std::string::npos) << fail.out;

  const CommandResult bad = ejecta_cli({"eos-conformance", "tests/conformance/eos/bad/unknown-parameter.yaml"});
  EXPECT_EQ(bad.exit_code, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("did you mean 'preset'?"), std::string::npos) << bad.err;
  EXPECT_EQ(ejecta_cli({"eos-conformance", "tests/conformance/eos/no-such.yaml"}).exit_code, 2);

  const CommandResult js = ejecta_cli({"eos-conformance", "tests/conformance/eos/bad/ice-wrong-pressure.yaml", "--json"});
  EXPECT_EQ(js.exit_code, 1) << js.out << js.err;
  const auto j = nlohmann::json::parse(js.out);
  EXPECT_EQ(j["eos"], "tillotson");
  EXPECT_EQ(j["ok"], false);
  EXPECT_EQ(j["passed"], 2);
  EXPECT_EQ(j["total"], 3);
  ASSERT_EQ(j["checks"].size(), 3u);
  EXPECT_EQ(j["checks"][1]["name"], "reference_states[1]");
  EXPECT_EQ(j["checks"][1]["passed"], false);
  EXPECT_NEAR(j["checks"][1]["worst"].get<double>(), std::abs(9.5647e7 - 9.6e7) / 9.6e7, 1e-9);
}

}  // namespace
