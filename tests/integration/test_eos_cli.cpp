// `ejecta eos NAME`: one state (P, c_s, regime; --json), parameters from --preset/--set validated
// like a scenario's, quantities with units, exit codes, and --grid (CSV + PNG); plus the line-plot
// utility it draws with (core/plot.hpp).
//
// Every command runs with EJECTA_PLUGIN_PATH emptied, so only this tree's plugins are found.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "csv.hpp"
#include "ejecta/tools/plot.hpp"
#include "ejecta/sdk/error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using ejecta::test::CommandResult;
using ejecta::test::parse_csv;
using ejecta::test::read_text;
using ejecta::test::run_command;
using ejecta::test::scratch_dir;
using ejecta::test::shell_quote;

using ejecta::test::show;

namespace {

// `EJECTA_PLUGIN_PATH= [env...] ejecta eos ARGS...`
CommandResult eos(const std::vector<std::string>& args, const std::string& env = "") {
  std::string line = "EJECTA_PLUGIN_PATH= " + env + (env.empty() ? "" : " ") + shell_quote(EJECTA_CLI) + " eos";
  for (const auto& a : args) line += " " + shell_quote(a);
  return run_command(line);
}

json parse_json(const CommandResult& r) {
  try {
    return json::parse(r.out);
  } catch (const json::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << show(r);
    return json::object();
  }
}

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

// Checks the PNG signature, a non-trivial size and the IHDR image size.
::testing::AssertionResult is_png(const fs::path& p, std::uint32_t width, std::uint32_t height) {
  if (!fs::exists(p)) return ::testing::AssertionFailure() << p << " does not exist";
  const std::string data = read_text(p);
  static const std::string magic = "\x89PNG\r\n\x1a\n";
  if (data.compare(0, magic.size(), magic) != 0) return ::testing::AssertionFailure() << p << " lacks the PNG signature";
  if (data.size() < 10000) return ::testing::AssertionFailure() << p << " is only " << data.size() << " bytes";
  if (data.compare(12, 4, "IHDR") != 0) return ::testing::AssertionFailure() << p << ": no IHDR chunk first";
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(data[at])) << 24) | (std::uint32_t(std::uint8_t(data[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(data[at + 2])) << 8) | std::uint32_t(std::uint8_t(data[at + 3]));
  };
  if (be32(16) != width || be32(20) != height)
    return ::testing::AssertionFailure() << p << " is " << be32(16) << "x" << be32(20) << ", expected " << width << "x"
                                         << height;
  return ::testing::AssertionSuccess();
}

// Nothing but the named files in `dir` (no temporary leftovers).
std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// The Tillotson ice state of the issue: rho = 1.01 rho0, u = 0, so P = A mu + B mu^2 with
// A = B = 9.47e9 Pa and mu = 0.01: 9.5647e7 Pa.
constexpr double kIcePressure = 9.47e9 * 0.01 + 9.47e9 * 0.01 * 0.01;

}  // namespace

TEST(EosCli, TillotsonIceCompressedPressureAsJson) {
  const CommandResult r = eos({"tillotson", "--preset", "ice", "--rho", "926.17", "--u", "0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  ASSERT_TRUE(j.contains("pressure") && j.contains("sound_speed") && j.contains("regime")) << r.out;
  EXPECT_LT(rel(j["pressure"].get<double>(), kIcePressure), 1e-9) << j["pressure"];
  EXPECT_EQ(j["regime"], "compressed");
  const double c = j["sound_speed"].get<double>();
  EXPECT_TRUE(std::isfinite(c) && c > 1000.0 && c < 10000.0) << c;  // ~ sqrt(A/rho0) = 3.2 km/s
  EXPECT_EQ(j["density"].get<double>(), 926.17);
  EXPECT_EQ(j["internal_energy"].get<double>(), 0.0);
  EXPECT_EQ(j["eos"], "tillotson");
  EXPECT_EQ(j["parameters"]["preset"], "ice");
  EXPECT_EQ(j["reference_density"].get<double>(), 917.0);
}

TEST(EosCli, TillotsonIcePrintsTheCompressedPressureForPeople) {
  const CommandResult r = eos({"tillotson", "--preset", "ice", "--rho", "926.17", "--u", "0"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_NE(r.out.find("pressure         9.5647e+07 Pa"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("regime           compressed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sound speed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("preset ice"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(EosCli, QuantitiesWithUnitsGiveTheSameState) {
  const CommandResult si = eos({"tillotson", "--preset", "ice", "--rho", "926.17", "--u", "0", "--json"});
  const CommandResult cgs =
      eos({"tillotson", "--preset", "ice", "--rho", "0.92617 g/cm^3", "--u", "0 MJ/kg", "--json"});
  ASSERT_EQ(si.exit_code, 0) << show(si);
  ASSERT_EQ(cgs.exit_code, 0) << show(cgs);
  const json a = parse_json(si), b = parse_json(cgs);
  EXPECT_LT(rel(b["density"].get<double>(), 926.17), 1e-12) << b["density"];
  EXPECT_LT(rel(b["pressure"].get<double>(), a["pressure"].get<double>()), 1e-9);
  EXPECT_LT(rel(b["pressure"].get<double>(), kIcePressure), 1e-9);
  EXPECT_EQ(b["regime"], "compressed");
}

TEST(EosCli, SetTakesUnitsLikeAScenario) {
  // rho0 given in g/cm^3 overrides the preset's; the state at 1.01 rho0 is the same.
  const CommandResult r = eos(
      {"tillotson", "--preset", "ice", "--set", "rho0=0.917 g/cm^3", "--rho", "926.17", "--u", "0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  EXPECT_LT(rel(j["parameters"]["rho0"].get<double>(), 917.0), 1e-12) << j["parameters"];
  EXPECT_LT(rel(j["pressure"].get<double>(), kIcePressure), 1e-9);
  // A different rho0 moves the state: 926.17 kg/m^3 is then expanded, not compressed.
  const CommandResult moved =
      eos({"tillotson", "--preset", "ice", "--set", "rho0=1 g/cm^3", "--rho", "926.17", "--u", "0", "--json"});
  ASSERT_EQ(moved.exit_code, 0) << show(moved);
  EXPECT_NE(parse_json(moved)["regime"], "compressed") << moved.out;
}

TEST(EosCli, IdealGasWithGamma) {
  const CommandResult r = eos({"ideal-gas", "--set", "gamma=1.4", "--rho", "1", "--u", "2.5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  EXPECT_LT(rel(j["pressure"].get<double>(), 1.0), 1e-12) << j["pressure"];            // (gamma - 1) rho u
  EXPECT_LT(rel(j["sound_speed"].get<double>(), std::sqrt(1.4)), 1e-12) << j["sound_speed"];  // sqrt(gamma (gamma - 1) u)
  EXPECT_EQ(j["parameters"]["gamma"].get<double>(), 1.4);
  EXPECT_TRUE(j["regime"].is_string());
}

TEST(EosCli, LaterSetReplacesEarlier) {
  const CommandResult r =
      eos({"ideal-gas", "--set", "gamma=3", "--set", "gamma=1.4", "--rho", "1", "--u", "2.5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_LT(rel(parse_json(r)["pressure"].get<double>(), 1.0), 1e-12) << r.out;
}

TEST(EosCli, BadSetKeyIsBadInputWithASuggestion) {
  const CommandResult r = eos({"ideal-gas", "--set", "gama=1.4", "--rho", "1", "--u", "2.5"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("unknown key 'gama'"), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("did you mean 'gamma'?"), std::string::npos) << show(r);
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(EosCli, BadSetValuesAreReportedTogetherLikeScenarioErrors) {
  const CommandResult r = eos({"ideal-gas", "--set", "gamma=0.5", "--set", "reference_density=3 km", "--rho", "1",
                               "--u", "1"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("gamma = 0.5 is out of range: expected gamma > 1"), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("expected a density [kg m^-3], got '3 km' (a length [m])"), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("2 errors"), std::string::npos) << show(r);
}

TEST(EosCli, SetWithoutEqualsIsBadInput) {
  const CommandResult r = eos({"ideal-gas", "--set", "gamma", "--rho", "1", "--u", "1"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("expected KEY=VALUE"), std::string::npos) << show(r);
}

TEST(EosCli, UnknownPresetSuggestsTheClosest) {
  const CommandResult r = eos({"tillotson", "--preset", "icee", "--rho", "1", "--u", "0"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("did you mean 'ice'?"), std::string::npos) << show(r);
}

TEST(EosCli, PresetForAnEosWithoutPresetsIsBadInput) {
  const CommandResult r = eos({"ideal-gas", "--preset", "ice", "--rho", "1", "--u", "1"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("eos.ideal-gas has no presets"), std::string::npos) << show(r);
}

TEST(EosCli, UnknownEosNameListsTheKnownOnes) {
  const CommandResult r = eos({"tillotsen", "--rho", "1", "--u", "0"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("unknown eos 'tillotsen'; did you mean 'tillotson'?"), std::string::npos) << show(r);
  const auto known = r.err.find("(known: ");
  ASSERT_NE(known, std::string::npos) << show(r);
  EXPECT_NE(r.err.find("ideal-gas", known), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("tillotson", known), std::string::npos) << show(r);
}

TEST(EosCli, StateOfTheWrongDimensionIsBadInput) {
  CommandResult r = eos({"tillotson", "--preset", "ice", "--rho", "3 km", "--u", "0"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--rho: expected a density [kg m^-3], got '3 km' (a length [m])"), std::string::npos) << show(r);
  r = eos({"tillotson", "--preset", "ice", "--rho", "917", "--u", "3 GPa"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--u: expected a specific energy"), std::string::npos) << show(r);
  r = eos({"tillotson", "--preset", "ice", "--rho", "917", "--u", "2 furlongs"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--u: "), std::string::npos) << show(r);
}

TEST(EosCli, NonFiniteOrNegativeDensityIsBadInput) {
  for (const std::string rho : {"nan", "inf", "-1"}) {
    const CommandResult r = eos({"tillotson", "--preset", "ice", "--rho", rho, "--u", "0"});
    EXPECT_EQ(r.exit_code, 2) << rho << "\n" << show(r);
    EXPECT_NE(r.err.find("--rho"), std::string::npos) << show(r);
  }
}

TEST(EosCli, MissingStateOrMixedModesIsBadInput) {
  CommandResult r = eos({"ideal-gas", "--rho", "1"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("--rho and --u"), std::string::npos) << show(r);
  r = eos({"ideal-gas", "--rho", "1", "--u", "1", "--grid"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  r = eos({"ideal-gas", "--rho", "1", "--u", "1", "--rho-range", "1:2:3"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
}

TEST(EosCli, GridWritesTableAndPlot) {
  const fs::path dir = scratch_dir() / "grid";
  const CommandResult r = eos({"tillotson", "--preset", "ice", "--grid", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const std::string text = read_text(dir / "eos_grid.csv");
  ASSERT_EQ(text.substr(0, text.find('\n')), "density,internal_energy,pressure,sound_speed,regime");
  const auto csv = parse_csv(text);
  // Defaults: 181 densities (0.01..10 rho0) x 6 energies (0 and 1e5..1e7 J/kg in half decades:
  // ice's largest regime switch is u_cv = 3.04e6 J/kg).
  ASSERT_EQ(csv.rows.size(), 181u * 6u) << r.out;
  EXPECT_LT(rel(csv.value(0, "density"), 9.17), 1e-12);
  EXPECT_LT(rel(csv.value(180, "density"), 9170.0), 1e-12);
  std::set<double> energies;
  std::set<std::string> regimes;
  bool saw_reference_state = false;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    energies.insert(csv.value(i, "internal_energy"));
    regimes.insert(csv.rows[i].at(csv.column("regime")));
    EXPECT_TRUE(std::isfinite(csv.value(i, "pressure")) && std::isfinite(csv.value(i, "sound_speed"))) << i;
    if (csv.value(i, "density") == 917.0 && csv.value(i, "internal_energy") == 0.0) {
      saw_reference_state = true;
      EXPECT_EQ(csv.value(i, "pressure"), 0.0);  // P(rho0, 0) = 0, rho0 is on the grid exactly
    }
  }
  EXPECT_TRUE(saw_reference_state);
  EXPECT_EQ(energies, (std::set<double>{0.0, 1e5, 3e5, 1e6, 3e6, 1e7}));
  EXPECT_TRUE(regimes.count("compressed") && regimes.count("expanded") && regimes.count("hybrid")) << text.substr(0, 500);
  EXPECT_TRUE(is_png(dir / "eos_grid.png", 1200, 800));
  EXPECT_EQ(files_in(dir), (std::set<std::string>{"eos_grid.csv", "eos_grid.png"}));
}

TEST(EosCli, GridRangesTakeUnitsAndListsOfEnergies) {
  const fs::path dir = scratch_dir();
  const CommandResult r = eos({"ideal-gas", "--set", "gamma=1.4", "--grid", "--rho-range", "0.1 g/cm^3:1 g/cm^3:3",
                               "--u-values", "0, 1e3,2 kJ/kg", "--out", dir.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  EXPECT_EQ(j["rows"], 9);
  EXPECT_EQ(j["internal_energies"], json::array({0.0, 1000.0, 2000.0}));
  const auto csv = parse_csv(read_text(dir / "eos_grid.csv"));
  ASSERT_EQ(csv.rows.size(), 9u);
  const double rhos[] = {100.0, 100.0 * std::sqrt(10.0), 1000.0};
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_LT(rel(csv.value(i, "density"), rhos[i % 3]), 1e-12) << i;
    EXPECT_EQ(csv.value(i, "internal_energy"), 1000.0 * static_cast<double>(i / 3)) << i;
    EXPECT_NEAR(csv.value(i, "pressure"), 0.4 * csv.value(i, "density") * csv.value(i, "internal_energy"),
                1e-9 * csv.value(i, "pressure") + 1e-300) << i;
  }
  EXPECT_TRUE(is_png(dir / "eos_grid.png", 1200, 800));
}

TEST(EosCli, GridEnergyRangeIsLinearFromZeroAndLogAboveIt) {
  const fs::path dir = scratch_dir();
  CommandResult r = eos({"ideal-gas", "--grid", "--rho-range", "1:10:2", "--u-range", "0:3e6:4", "--out",
                         (dir / "lin").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_EQ(parse_json(r)["internal_energies"], json::array({0.0, 1e6, 2e6, 3e6}));
  r = eos({"ideal-gas", "--grid", "--rho-range", "1:10:2", "--u-range", "1e4:1e6:3", "--out", (dir / "log").string(),
           "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json us = parse_json(r)["internal_energies"];
  ASSERT_EQ(us.size(), 3u);
  EXPECT_LT(rel(us[1].get<double>(), 1e5), 1e-12) << us;
}

TEST(EosCli, BadGridRangesAreBadInput) {
  const fs::path dir = scratch_dir();
  for (const std::string range : {"0:10:5", "10:1:5", "1:10", "1:10:1", "1:10:x", "1 km:10:5"}) {
    const CommandResult r = eos({"ideal-gas", "--grid", "--rho-range", range, "--out", dir.string()});
    EXPECT_EQ(r.exit_code, 2) << range << "\n" << show(r);
    EXPECT_NE(r.err.find("--rho-range"), std::string::npos) << show(r);
  }
  EXPECT_FALSE(fs::exists(dir / "eos_grid.csv"));
}

TEST(EosCli, MissingMatplotlibIsAClearErrorAndTheTableIsStillWritten) {
  const fs::path dir = scratch_dir();
  // A python3 whose `import matplotlib` fails.
  const fs::path fake = dir / "python-without-matplotlib";
  {
    std::ofstream f(fake);
    f << "#!/bin/sh\nshift\nexec /usr/bin/python3 -I -c 'import sys; sys.modules[\"matplotlib\"] = None; "
         "sys.argv = sys.argv[1:]; exec(open(sys.argv[0]).read())' \"$@\"\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  int n = 0;
  for (const std::string python : {fake.string(), (dir / "no-such-python").string()}) {
    const fs::path out = dir / ("out" + std::to_string(n++));
    const CommandResult r =
        eos({"ideal-gas", "--grid", "--out", out.string()}, "EJECTA_PLOT_PYTHON=" + shell_quote(python));
    EXPECT_EQ(r.exit_code, 1) << python << "\n" << show(r);
    EXPECT_NE(r.err.find("PNG plots need python3-matplotlib: apt-get install python3-matplotlib"), std::string::npos)
        << show(r);
    EXPECT_EQ(parse_csv(read_text(out / "eos_grid.csv")).rows.size(), 181u * 5u);  // 0 and 1e5..1e8 J/kg
    EXPECT_EQ(files_in(out), (std::set<std::string>{"eos_grid.csv"}));             // no PNG, no leftovers
  }
}

TEST(LinePlot, LiteralLabelsWithAnyCharacters) {
  const fs::path dir = scratch_dir();
  ejecta::core::PlotSpec spec;
  spec.title = "quotes \" ' \\ $x$ {braces} %s \u03c1 \n newline";
  spec.xlabel = "_underscore first";
  spec.ylabel = "$\\frac{unbalanced";
  spec.yscale = ejecta::core::AxisScale::symlog;
  spec.width_px = 640;
  spec.height_px = 480;
  spec.series.push_back({"'); import os; os.remove('x') #", {1, 2, 3}, {-1e3, 0, 1e6}});
  spec.series.push_back({"_hidden?", {1, 2, 3}, {1, NAN, 3}, true, "--", "tab:red"});
  ejecta::core::write_line_plot(dir / "plot.png", spec);
  EXPECT_TRUE(is_png(dir / "plot.png", 640, 480));
  EXPECT_EQ(files_in(dir), (std::set<std::string>{"plot.png"}));
}

TEST(LinePlot, MismatchedSeriesIsRefusedAndNothingIsWritten) {
  const fs::path dir = scratch_dir();
  ejecta::core::PlotSpec spec;
  spec.series.push_back({"bad", {1, 2, 3}, {1, 2}});
  EXPECT_THROW(ejecta::core::write_line_plot(dir / "plot.png", spec), ejecta::sdk::InputError);
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(LinePlot, AScriptFailureLeavesTheOldFileInPlace) {
  const fs::path dir = scratch_dir();
  {
    std::ofstream f(dir / "plot.png");
    f << "old";
  }
  ejecta::core::PlotSpec spec;
  spec.series.push_back({"line", {1, 2}, {1, 2}, false, "", "not-a-colour"});
  try {
    ejecta::core::write_line_plot(dir / "plot.png", spec);
    ADD_FAILURE() << "an invalid colour was accepted";
  } catch (const ejecta::sdk::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("not-a-colour"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(dir / "plot.png"), "old");
  EXPECT_EQ(files_in(dir), (std::set<std::string>{"plot.png"}));
}

TEST(LinePlot, AutoLinthreshIsAPowerOfTenWithinSixDecadesOfTheLargest) {
  using ejecta::core::auto_linthresh;
  EXPECT_EQ(auto_linthresh({{"", {0, 1}, {0, 5e2}}, {"", {0}, {-2e9}}}, true), 1e3);  // 1e-6 * 2e9 = 2e3 -> 1e3
  EXPECT_EQ(auto_linthresh({{"", {0, 1}, {0, 6.6e6}}, {"", {0}, {8e11}}}, true), 1e6);  // smallest nonzero 6.6e6
  EXPECT_EQ(auto_linthresh({{"", {0, 1}, {0, 0}}}, true), 1.0);
  EXPECT_EQ(auto_linthresh({{"", {0.5, 20}, {0, 0}}}, false), 0.1);
}
