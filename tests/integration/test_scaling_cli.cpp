// `ejecta scaling MODEL` (one collision with an outcome model; --solve-v50) and `ejecta sizes
// MODEL` (a size distribution at given radii; --sample: the seed's Figure S2), plus the core
// sampling functions they share with `ejecta mc` (core/size_sample.hpp).
//
// Every command runs with EJECTA_PLUGIN_PATH emptied, so only this tree's plugins are found.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "csv.hpp"
#include "ejecta/tools/size_sample.hpp"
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

// `EJECTA_PLUGIN_PATH= ejecta COMMAND ARGS...`
CommandResult cli(const std::string& command, const std::vector<std::string>& args) {
  std::string line = "EJECTA_PLUGIN_PATH= " + shell_quote(EJECTA_CLI) + " " + command;
  for (const auto& a : args) line += " " + shell_quote(a);
  return run_command(line);
}
CommandResult scaling(const std::vector<std::string>& args) { return cli("scaling", args); }
CommandResult sizes(const std::vector<std::string>& args) { return cli("sizes", args); }

json parse_json(const CommandResult& r) {
  try {
    return json::parse(r.out);
  } catch (const json::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << show(r);
    return json::object();
  }
}

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

bool is_png_of_size(const fs::path& p, std::uint32_t width, std::uint32_t height) {
  if (!fs::exists(p)) return false;
  const std::string data = read_text(p);
  if (data.size() < 10000 || data.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || data.compare(12, 4, "IHDR") != 0) return false;
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(data[at])) << 24) | (std::uint32_t(std::uint8_t(data[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(data[at + 2])) << 8) | std::uint32_t(std::uint8_t(data[at + 3]));
  };
  return be32(16) == width && be32(20) == height;
}

// The seed's case (Appendix B): a 200 km impactor on a 1000 km target, both 1000 kg/m^3.
const std::vector<std::string> kSeedBodies = {"--target-radius", "1000km", "--impactor-radius", "200 km", "--density",
                                              "1 g/cm^3"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// The closed-form V50 of a head-on impact in the disruption regime (seed B5-B11, B17):
// M_tr/(M+m) = 1 - Q_R / (2 Q*_RD) = 1/2 at Q_R = mu v^2 / (2 (M+m)) = Q*_RD.
double closed_form_v50(double R, double r, double rho, double mu_bar) {
  constexpr double G = 6.67430e-11, c_star = 1.9, rho1 = 1000.0;
  const double M = 4.0 * std::numbers::pi / 3.0 * rho * R * R * R, m = 4.0 * std::numbers::pi / 3.0 * rho * r * r * r;
  const double r_c1 = std::cbrt(3.0 * (M + m) / (4.0 * std::numbers::pi * rho1));
  const double q_gamma1 = c_star * 4.0 * std::numbers::pi / 5.0 * rho1 * G * r_c1 * r_c1;
  const double gamma = m / M;
  const double q_rd = q_gamma1 * std::pow(0.25 * (gamma + 1) * (gamma + 1) / gamma, 2.0 / (3.0 * mu_bar) - 1.0);
  const double mu = M * m / (M + m);
  return std::sqrt(2.0 * q_rd * (M + m) / mu);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// ejecta scaling

TEST(ScalingCli, SeedCaseAt40KmPerSecondIsADisruptionAsJson) {
  const CommandResult r = scaling(with(with({"ls12"}, kSeedBodies), {"--velocity", "40km/s", "--json"}));
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  EXPECT_EQ(j["model"], "ls12");
  EXPECT_EQ(j["parameters"]["preset"], "seed");
  EXPECT_EQ(j["regime"], "disruption");
  const json& in = j["inputs"];
  const double M = 4.0 * std::numbers::pi / 3.0 * 1000.0 * 1e18, m = 4.0 * std::numbers::pi / 3.0 * 1000.0 * 8e15;
  EXPECT_EQ(in["target_radius"].get<double>(), 1e6);
  EXPECT_EQ(in["impactor_radius"].get<double>(), 2e5);
  EXPECT_LT(rel(in["target_density"].get<double>(), 1000.0), 1e-12);  // 1 g/cm^3
  EXPECT_LT(rel(in["impactor_density"].get<double>(), 1000.0), 1e-12);
  EXPECT_LT(rel(in["target_mass"].get<double>(), M), 1e-12);
  EXPECT_LT(rel(in["impactor_mass"].get<double>(), m), 1e-12);
  EXPECT_EQ(in["velocity"].get<double>(), 40000.0);
  EXPECT_EQ(in["angle"].get<double>(), 0.0);
  // Every details() value is a key, and the outcome follows B17.
  for (const char* key : {"v_esc_prime", "q_rd_prime", "v_e", "v_sc", "q_r", "m_tr", "m_tr_fraction", "q", "q_star"})
    ASSERT_TRUE(j.contains(key) && j[key].is_number()) << key << "\n" << r.out;
  const double mu = M * m / (M + m), q_r = mu * 40000.0 * 40000.0 / (2 * (M + m));
  EXPECT_LT(rel(j["q_r"].get<double>(), q_r), 1e-12);
  EXPECT_LT(rel(j["q"].get<double>(), q_r), 1e-12);  // LS12's Q is Q_R
  EXPECT_EQ(j["q_star"].get<double>(), j["q_rd_prime"].get<double>());
  const double fraction = 1.0 - 0.5 * q_r / j["q_rd_prime"].get<double>();
  EXPECT_LT(rel(j["m_tr_fraction"].get<double>(), fraction), 1e-9);
  EXPECT_LT(rel(j["m_tr"].get<double>(), fraction * (M + m)), 1e-9);
  EXPECT_GT(j["v_sc"].get<double>(), 40000.0);
  EXPECT_LT(j["v_esc_prime"].get<double>(), 40000.0);
  EXPECT_FALSE(j.contains("v50"));
}

TEST(ScalingCli, SolveV50GivesTheClosedFormForBothMuBars) {
  struct Case {
    std::vector<std::string> extra;
    double mu_bar, want;
  };
  for (const Case& c : {Case{{}, 0.35, 43117.77}, Case{{"--set", "mu_bar=0.36"}, 0.36, 39348.38},
                        Case{{"--preset", "ls12"}, 0.36, 39348.38}}) {
    const CommandResult r = scaling(with(with(with({"ls12"}, kSeedBodies), c.extra), {"--solve-v50", "--json"}));
    ASSERT_EQ(r.exit_code, 0) << show(r);
    const json j = parse_json(r);
    ASSERT_TRUE(j.contains("v50")) << r.out;
    const double v50 = j["v50"].get<double>();
    EXPECT_LT(rel(v50, c.want), 1e-3) << v50;
    EXPECT_LT(rel(v50, closed_form_v50(1e6, 2e5, 1000.0, c.mu_bar)), 1e-9) << v50;
    EXPECT_EQ(j["v50_jump"], false) << r.out;
    EXPECT_NEAR(j["v50_bracket"]["fraction_below"].get<double>(), 0.5, 1e-9);
    EXPECT_NEAR(j["v50_bracket"]["fraction_above"].get<double>(), 0.5, 1e-9);
    // Without --velocity the outcome is shown at V50.
    EXPECT_EQ(j["inputs"]["velocity"].get<double>(), v50);
    EXPECT_NEAR(j["m_tr_fraction"].get<double>(), 0.5, 1e-9);
    EXPECT_EQ(j["regime"], "disruption");
  }
}

TEST(ScalingCli, TextOutputNamesTheRegimeAndTheDetails) {
  const CommandResult r = scaling(with(with({"ls12"}, kSeedBodies), {"--velocity", "40 km/s", "--solve-v50"}));
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_NE(r.out.find("scaling.ls12 (preset seed)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  regime            disruption\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  M_tr/(M+m)        0.56969"), std::string::npos) << r.out;
  for (const char* key : {"  Q*  ", "  Q/Q*  ", "  Q_R  ", "  v_esc_prime  ", "  q_rd_prime  ", "  v_sc  "})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  EXPECT_NE(r.out.find("m s^-1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  V50               43117.7"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("a root"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

// movshovitz-ice (B = 0.05 J/kg, b = 1.1876) on a 100 km target hit by a 10 km impactor, both
// 917 kg/m^3, at 3 km/s and 45 deg. By hand: m/M = (10/100)^3 = 1e-3, so
//   Q = m v^2 / (2 M) = 1e-3 x 9e6 / 2 = 4500 J/kg,
//   Q*_D = 0.05 x (1e5)^1.1876 = 43348.0938 J/kg (python3: 43348.093787910824),
//   M_tr = M (1 - Q / (2 Q*_D)) = 0.9480946 M, M_tr / (M + m) = 0.9480946 / 1.001 = 0.9471475,
// sub-catastrophic. At 45 deg l = 110 km (1 - sin 45 deg) = 32.2 km >= 2 r: alpha = 1, m' = m.
TEST(ScalingCli, PowerLawWithAPreset) {
  const CommandResult r =
      scaling({"power-law", "--preset", "movshovitz-ice", "--target-radius", "100 km", "--impactor-radius", "10 km",
               "--density", "917", "--velocity", "3 km/s", "--angle", "45deg", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  EXPECT_EQ(j["model"], "power-law");
  EXPECT_EQ(j["parameters"]["preset"], "movshovitz-ice");
  EXPECT_LT(rel(j["inputs"]["angle"].get<double>(), std::numbers::pi / 4), 1e-12);
  const double M = j["inputs"]["target_mass"].get<double>(), m = j["inputs"]["impactor_mass"].get<double>();
  const double q_star = j["q_star"].get<double>();
  EXPECT_TRUE(q_star > 0 && std::isfinite(q_star)) << r.out;
  ASSERT_TRUE(j.contains("q_d_star")) << r.out;
  EXPECT_EQ(j["q_d_star"].get<double>(), q_star);
  EXPECT_LT(rel(q_star, 43348.093787910824), 1e-12) << r.out;
  EXPECT_LT(rel(j["q"].get<double>(), 4500.0), 1e-12) << r.out;
  EXPECT_LT(rel(j["m_tr"].get<double>(), M * (1 - 4500.0 / (2 * 43348.093787910824))), 1e-12) << r.out;
  EXPECT_NEAR(j["m_tr_fraction"].get<double>(), 0.9471475, 1e-7) << r.out;
  EXPECT_EQ(j["regime"], "sub-catastrophic") << r.out;
  EXPECT_TRUE(j["regimes"].is_array() && !j["regimes"].empty());
  bool known = false;
  for (const auto& name : j["regimes"]) known = known || name == j["regime"];
  EXPECT_TRUE(known) << r.out;
  // Q_R is the command's own: mu v^2 / (2 (M + m)).
  EXPECT_LT(rel(j["q_r"].get<double>(), M * m / (M + m) * 9e6 / (2 * (M + m))), 1e-12);
  EXPECT_LT(rel(j["m_tr_fraction"].get<double>(), j["m_tr"].get<double>() / (M + m)), 1e-12);
  EXPECT_EQ(j["m_prime"].get<double>(), m) << r.out;  // alpha = 1 at 45 deg here
  EXPECT_EQ(j["q_interacting"].get<double>(), j["q"].get<double>()) << r.out;

  // --solve-v50 is generic: it works for this model too, and lands on 0.5. By hand: M_tr/(M + m)
  // = 0.5 at Q = 2 Q*_D (1 - (1 + m/M)/2) = 2 x 43348.0938 x 0.4995 = 43304.7457 J/kg, i.e.
  // v = sqrt(2 Q M / m) = sqrt(2000 Q) = 9306.42 m/s.
  const CommandResult v = scaling({"power-law", "--preset", "movshovitz-ice", "--target-radius", "100 km",
                                   "--impactor-radius", "10 km", "--density", "917", "--solve-v50", "--json"});
  ASSERT_EQ(v.exit_code, 0) << show(v);
  const json jv = parse_json(v);
  EXPECT_NEAR(jv["m_tr_fraction"].get<double>(), 0.5, 1e-9) << v.out;
  EXPECT_EQ(jv["v50_jump"], false);
  EXPECT_LT(rel(jv["v50"].get<double>(), std::sqrt(2000.0 * 2 * 43348.093787910824 * 0.4995)), 1e-9) << v.out;
  EXPECT_NEAR(jv["v50"].get<double>(), 9306.42, 0.01) << v.out;
}

// energy=interacting through --set, on a grazing impact where only part of the impactor meets
// the target (seed B1-B3): the same bodies at 80 deg. By hand: l = 110 km x (1 - sin 80 deg) =
// 110 km x 0.0151922 = 1.671147 km < 2 r = 20 km, alpha = (3 r l^2 - l^3) / (4 r^3) =
// (30 x 2.792733 - 4.667068) / 4000 = 0.0197787 [km^3 / km^3], so Q = alpha x 4500 J/kg =
// 89.004 J/kg (python3: alpha = 0.01977872954216707).
// The ice presets of Benz & Asphaug (1999) are gone (unverified): asking for one is an error
// that lists the presets there are.
TEST(ScalingCli, PowerLawInteractingEnergyAndTheKnownPresets) {
  const CommandResult r = scaling({"power-law", "--preset", "ba99-basalt-3kms", "--set", "energy=interacting",
                                   "--target-radius", "100 km", "--impactor-radius", "10 km", "--density", "917",
                                   "--velocity", "3 km/s", "--angle", "80deg", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  EXPECT_EQ(j["parameters"]["energy"], "interacting");
  const double m = j["inputs"]["impactor_mass"].get<double>();
  const double l = 110e3 * (1 - std::sin(80.0 * std::numbers::pi / 180)), r3 = 1e4 * 1e4 * 1e4;
  const double alpha = (3 * 1e4 * l * l - l * l * l) / (4 * r3);
  EXPECT_NEAR(alpha, 0.0197787, 1e-7);
  EXPECT_LT(rel(j["m_prime"].get<double>(), alpha * m), 1e-12) << r.out;
  EXPECT_LT(rel(j["q"].get<double>(), alpha * 4500.0), 1e-12) << r.out;
  EXPECT_EQ(j["q_interacting"].get<double>(), j["q"].get<double>()) << r.out;
  EXPECT_LT(rel(j["q_target"].get<double>(), 4500.0), 1e-12) << r.out;
  // ba99-basalt-3kms: B = 1e-4 x 0.3 x 2.7 x 100^1.36 J/kg, Q*_D = B (1e5)^1.36.
  EXPECT_LT(rel(j["q_star"].get<double>(), 1e-4 * 0.3 * 2.7 * std::pow(100.0, 1.36) * std::pow(1e5, 1.36)), 1e-12);

  for (const char* gone : {"ba99-ice-3kms", "ba99-ice-0.5kms"}) {
    const CommandResult e = scaling({"power-law", "--preset", gone, "--target-radius", "100 km", "--impactor-radius",
                                     "10 km", "--density", "917", "--velocity", "3 km/s"});
    EXPECT_NE(e.exit_code, 0) << show(e);
    EXPECT_NE(e.err.find(gone), std::string::npos) << show(e);
    for (const char* k : {"movshovitz-ice", "movshovitz-basalt", "ba99-basalt-3kms", "ba99-basalt-5kms"})
      EXPECT_NE(e.err.find(k), std::string::npos) << k << "\n" << show(e);
  }
}

TEST(ScalingCli, UnitsAndBareSiNumbersAgree) {
  const CommandResult a = scaling({"ls12", "--target-radius", "1000km", "--impactor-radius", "200km", "--density",
                                   "1 g/cm^3", "--velocity", "40km/s", "--angle", "30deg", "--json"});
  const CommandResult b = scaling({"ls12", "--target-radius", "1e6", "--impactor-radius", "200000", "--target-density",
                                   "1000", "--impactor-density", "1000", "--velocity", "40000", "--angle",
                                   "0.5235987755982988", "--json"});
  ASSERT_EQ(a.exit_code, 0) << show(a);
  ASSERT_EQ(b.exit_code, 0) << show(b);
  const json ja = parse_json(a), jb = parse_json(b);
  EXPECT_LT(rel(ja["inputs"]["angle"].get<double>(), jb["inputs"]["angle"].get<double>()), 1e-15);
  EXPECT_LT(rel(ja["m_tr"].get<double>(), jb["m_tr"].get<double>()), 1e-12);
  EXPECT_EQ(ja["regime"], jb["regime"]);
}

TEST(ScalingCli, AJumpOverOneHalfIsReportedAsSuch) {
  // A grazing impact by a larger impactor: merging (M_tr = M + m) up to v'_esc, then hit-and-run
  // (M_tr = M < (M + m) / 2): the fraction jumps over 0.5.
  const CommandResult r = scaling({"ls12", "--target-radius", "1000 km", "--impactor-radius", "1100 km", "--density",
                                   "1000", "--angle", "80 deg", "--solve-v50", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  EXPECT_EQ(j["v50_jump"], true) << r.out;
  EXPECT_EQ(j["v50_bracket"]["regime_below"], "perfect-merging");
  EXPECT_EQ(j["v50_bracket"]["regime_above"], "hit-and-run");
  EXPECT_LT(rel(j["v50"].get<double>(), j["v_esc_prime"].get<double>()), 1e-9) << r.out;
  const CommandResult t = scaling({"ls12", "--target-radius", "1000 km", "--impactor-radius", "1100 km", "--density",
                                   "1000", "--angle", "80 deg", "--solve-v50"});
  ASSERT_EQ(t.exit_code, 0) << show(t);
  EXPECT_NE(t.out.find("a jump, not a root"), std::string::npos) << t.out;
}

TEST(ScalingCli, AFractionThatNeverFallsToOneHalfIsARuntimeFailure) {
  // At 90 deg nothing of the impactor intercepts the target: hit-and-run at any speed.
  const CommandResult r = scaling(with(with({"ls12"}, kSeedBodies), {"--angle", "90 deg", "--solve-v50"}));
  EXPECT_EQ(r.exit_code, 1) << show(r);
  EXPECT_NE(r.err.find("M_tr/(M+m) never falls to 0.5 below 685.33"), std::string::npos) << show(r);
  EXPECT_NE(r.err.find(" km/s"), std::string::npos) << show(r);
}

TEST(ScalingCli, BadInputIsOneClearLine) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<std::string> speed = {"--velocity", "40 km/s"};
  const std::vector<Case> cases = {
      {with({"ls12", "--impactor-radius", "200km", "--density", "1000"}, speed),
       "ejecta scaling: give the target's radius with --target-radius (such as '1000 km')"},
      {with({"ls12", "--target-radius", "1000km", "--density", "1000"}, speed),
       "ejecta scaling: give the impactor's radius with --impactor-radius (such as '200 km')"},
      {with({"ls12", "--target-radius", "1000km", "--impactor-radius", "200km"}, speed),
       "ejecta scaling: give the densities with --density (both bodies, such as '1 g/cm^3') or with --target-density "
       "and --impactor-density"},
      {with({"ls12", "--target-radius", "1000km", "--impactor-radius", "200km", "--target-density", "1000"}, speed),
       "ejecta scaling: give the densities with --density (both bodies, such as '1 g/cm^3') or with --target-density "
       "and --impactor-density (--impactor-density is missing)"},
      {with(with({"ls12"}, kSeedBodies), {"--target-density", "1000", "--velocity", "1"}),
       "ejecta scaling: --density sets both bodies' density; give it or --target-density and --impactor-density, not "
       "both"},
      {with({"ls12"}, kSeedBodies),
       "ejecta scaling: give the impact speed with --velocity (such as '40 km/s'), or --solve-v50"},
      {with({"ls12", "--target-radius", "-5 km", "--impactor-radius", "200km", "--density", "1000"}, speed),
       "--target-radius: a radius must be > 0, got '-5 km'"},
      {with({"ls12", "--target-radius", "1000 km", "--impactor-radius", "0", "--density", "1000"}, speed),
       "--impactor-radius: a radius must be > 0, got '0'"},
      {with(with({"ls12"}, kSeedBodies), {"--velocity", "-1 km/s"}), "--velocity: a speed must be >= 0, got '-1 km/s'"},
      {with(with({"ls12"}, kSeedBodies), {"--velocity", "3 km"}),
       "--velocity: expected a speed [m s^-1], got '3 km' (a length [m])"},
      {with(with(with({"ls12"}, kSeedBodies), speed), {"--angle", "100 deg"}),
       "--angle: the impact angle must be from 0 to 90 deg, got '100 deg'"},
      {with(with(with({"ls12"}, kSeedBodies), speed), {"--angle", "-1deg"}),
       "--angle: the impact angle must be from 0 to 90 deg, got '-1deg'"},
      {with(with(with({"ls12"}, kSeedBodies), speed), {"--angle", "30"}),
       "--angle: the impact angle must be from 0 to 90 deg, got '30' (a bare number is in radians: 1718.87339 deg; "
       "write '30 deg' for degrees)"},
      {with(with(with({"ls12"}, kSeedBodies), speed), {"--angle", "3 km"}),
       "--angle: expected an angle [rad], got '3 km' (a length [m])"},
      {with(with({"ls12"}, kSeedBodies), {"--set", "mu_bar"}),
       "command line: --set mu_bar: error: expected KEY=VALUE, such as mu_bar=0.36 or 'rho1=1 g/cm^3'"},
  };
  for (const Case& c : cases) {
    const CommandResult r = scaling(c.args);
    EXPECT_EQ(r.exit_code, 2) << show(r);
    EXPECT_EQ(r.err, c.message + "\n") << show(r);
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(ScalingCli, UnknownModelAndKeyGetSuggestions) {
  CommandResult r = scaling(with(with({"ls13"}, kSeedBodies), {"--velocity", "1"}));
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_EQ(r.err.rfind("unknown scaling 'ls13'; did you mean 'ls12'? (known: ", 0), 0u) << show(r);
  EXPECT_NE(r.err.find("power-law"), std::string::npos) << show(r);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << show(r);  // one line

  // An unknown --set key reads like a scenario's error (the key, a suggestion, where it is).
  r = scaling(with(with({"ls12"}, kSeedBodies), {"--velocity", "1", "--set", "mu_barr=0.36"}));
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("unknown key 'mu_barr' in scaling.ls12; did you mean 'mu_bar'?"), std::string::npos) << show(r);
  EXPECT_TRUE(r.out.empty()) << r.out;

  r = scaling(with(with({"ls12"}, kSeedBodies), {"--velocity", "1", "--preset", "ls21"}));
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_NE(r.err.find("did you mean 'ls12'?"), std::string::npos) << show(r);
}

// ---------------------------------------------------------------------------------------------
// ejecta sizes

TEST(SizesCli, MassFractionsInTheLimitOfNoSmallestRadiusFollowC9) {
  const CommandResult r =
      sizes({"segmented-power-law", "--preset", "isd", "--set", "r_min=0", "--radius", "1km,10km", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  ASSERT_TRUE(j["radii"].is_array() && j["radii"].size() == 2) << r.out;
  // C8, C9 (r in km, r_min -> 0): eta^-1 = 12 r1 r2^0.5 - 4 r1^1.5; below r1 M_c = eta r^1.5,
  // between r1 and r2 M_c = eta (5 r1 r^0.5 - 4 r1^1.5).
  const double r1 = 7.5, r2 = 100.0;
  const double eta = 1.0 / (12 * r1 * std::sqrt(r2) - 4 * std::pow(r1, 1.5));
  const double at1 = eta, at10 = eta * (5 * r1 * std::sqrt(10.0) - 4 * std::pow(r1, 1.5));
  EXPECT_LT(rel(at1, 0.0012227), 1e-4);  // 1/817.84 (the brief's "1/817.8 = 0.00122277" rounds eta^-1)
  EXPECT_LT(rel(at10, 0.04454), 1e-3);
  EXPECT_EQ(j["radii"][0]["radius"].get<double>(), 1000.0);
  EXPECT_EQ(j["radii"][1]["radius"].get<double>(), 10000.0);
  EXPECT_LT(rel(j["radii"][0]["mass_fraction_smaller"].get<double>(), at1), 1e-12) << r.out;
  EXPECT_LT(rel(j["radii"][1]["mass_fraction_smaller"].get<double>(), at10), 1e-12) << r.out;
  EXPECT_TRUE(j["radii"][0]["fraction_larger"].is_null()) << r.out;  // numbers are undefined at r_min = 0
  EXPECT_EQ(j["r_min"].get<double>(), 0.0);
}

TEST(SizesCli, TableOfNumberAndMassFractions) {
  const CommandResult r = sizes({"segmented-power-law", "--preset", "isd", "--radius", "2 km, 7.5km,1e5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  ASSERT_EQ(j["radii"].size(), 3u) << r.out;
  // C3 with r_min = 1 km: N = r^-1.5 below r1, r1 r^-2.5 between r1 and r2.
  const double n2 = std::pow(2.0, -1.5), n75 = std::pow(7.5, -1.5), n100 = 7.5 * std::pow(100.0, -2.5);
  EXPECT_LT(rel(j["radii"][0]["fraction_larger"].get<double>(), n2), 1e-12);
  EXPECT_LT(rel(j["radii"][0]["cdf"].get<double>(), 1 - n2), 1e-12);
  EXPECT_LT(rel(j["radii"][1]["fraction_larger"].get<double>(), n75), 1e-12);
  EXPECT_LT(rel(j["radii"][2]["fraction_larger"].get<double>(), n100), 1e-12);
  // C9 with r_min = 1 km: eta^-1 = 12 r1 r2^0.5 - 4 r1^1.5 - r_min^1.5.
  const double eta = 1.0 / (12 * 7.5 * 10.0 - 4 * std::pow(7.5, 1.5) - 1.0);
  EXPECT_LT(rel(j["radii"][0]["mass_fraction_smaller"].get<double>(), eta * (std::pow(2.0, 1.5) - 1.0)), 1e-12);

  const CommandResult t = sizes({"segmented-power-law", "--preset", "isd"});
  ASSERT_EQ(t.exit_code, 0) << show(t);
  EXPECT_NE(t.out.find("N(r) larger"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("M_c(r) smaller"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("\n  7.5 km "), std::string::npos) << t.out;  // the breaks are in the default radii
  EXPECT_NE(t.out.find("\n  100 km "), std::string::npos) << t.out;
}

TEST(SizesCli, SampleScaledLikeFigureS2FollowsTheAnalyticCurve) {
  const fs::path dir = scratch_dir() / "fig";
  const CommandResult r = sizes({"segmented-power-law", "--preset", "isd", "--sample", "200000", "--seed", "3",
                                 "--scale-to", "800", "--above", "1100km", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_NE(r.out.find("sampled 200000 radii"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("scale factor: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("r >= 7.5 km"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("r >= 100 km"), std::string::npos) << r.out;
  const std::string text = read_text(dir / "sizes.csv");
  ASSERT_EQ(text.substr(0, text.find('\n')), "radius,count,analytic");
  const auto csv = parse_csv(text);
  ASSERT_GE(csv.rows.size(), 200u);
  ASSERT_LE(csv.rows.size(), 202u);
  EXPECT_EQ(csv.value(0, "radius"), 1000.0);  // from r_min
  EXPECT_LT(rel(csv.value(0, "count"), csv.value(0, "analytic")), 1e-12);  // every radius >= r_min
  // The scale: n N(1100 km) -> 800, N = r1 r2 r_min^1.5 r^-3.5 (km).
  const double scale = 800.0 / (200000.0 * 7.5 * 100.0 * std::pow(1100.0, -3.5));
  bool saw_above = false;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const double radius = csv.value(i, "radius"), count = csv.value(i, "count"), analytic = csv.value(i, "analytic");
    if (i > 0) {
      EXPECT_GT(radius, csv.value(i - 1, "radius"));
    }
    if (radius == 1.1e6) {
      saw_above = true;
      EXPECT_NEAR(analytic, 800.0, 1e-6) << i;
    }
    const double raw = count / scale, expected = analytic / scale;
    EXPECT_NEAR(raw, std::round(raw), 1e-6 * raw) << i;  // whole sampled numbers, scaled
    // Counting statistics: within 4 sigma everywhere there are 100 or more, within 5 % where
    // there are more than 2000 (at 1000-2000, 5 % is only 1.6-2.2 sigma; seed 3 dips 5.3 %
    // below at 16 km, a 2 sigma excursion).
    if (expected >= 100) {
      EXPECT_LE(std::abs(raw - expected), 4.0 * std::sqrt(expected)) << radius;
    }
    if (raw > 2000) {
      EXPECT_LT(rel(count, analytic), 0.05) << radius;
      ++checked;
    }
  }
  EXPECT_TRUE(saw_above) << "no row at 1100 km";
  EXPECT_GT(checked, 50u);
  EXPECT_TRUE(is_png_of_size(dir / "sizes.png", 1200, 800));
  EXPECT_EQ(files_in(dir), (std::set<std::string>{"sizes.csv", "sizes.png"}));
}

TEST(SizesCli, SameSeedSameFilesWhateverTheThreadCount) {
  const fs::path dir = scratch_dir();
  std::string csv[2];
  for (int t = 1; t <= 2; ++t) {
    const fs::path out = dir / ("t" + std::to_string(t));
    // 200000 radii: 4 blocks of 65536, the last partial.
    const CommandResult r = sizes({"segmented-power-law", "--preset", "isd", "--sample", "2e5", "--seed", "3",
                                   "--scale-to", "800", "--above", "1100 km", "--threads", std::to_string(t), "--out",
                                   out.string(), "--json"});
    ASSERT_EQ(r.exit_code, 0) << show(r);
    const json j = parse_json(r);
    EXPECT_EQ(j["sample"]["threads"], t);
    EXPECT_EQ(j["sample"]["n"], 200000);
    csv[t - 1] = read_text(out / "sizes.csv");
  }
  EXPECT_FALSE(csv[0].empty());
  EXPECT_EQ(csv[0], csv[1]);
  // Another seed draws another sample.
  const fs::path other = dir / "seed4";
  const CommandResult r = sizes({"segmented-power-law", "--preset", "isd", "--sample", "200000", "--seed", "4",
                                 "--scale-to", "800", "--above", "1100 km", "--no-plot", "--out", other.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_NE(read_text(other / "sizes.csv"), csv[0]);
  EXPECT_EQ(files_in(other), (std::set<std::string>{"sizes.csv"}));  // --no-plot
}

TEST(SizesCli, RawCountsWithoutScaling) {
  const fs::path dir = scratch_dir();
  const CommandResult r =
      sizes({"segmented-power-law", "--preset", "isd", "--sample", "1000", "--no-plot", "--out", dir.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const json j = parse_json(r);
  EXPECT_EQ(j["sample"]["scale"].get<double>(), 1.0);
  EXPECT_TRUE(j["sample"]["scale_to"].is_null());
  EXPECT_EQ(j["sample"]["above"][0]["count"], 1000);  // all above r_min
  const auto csv = parse_csv(read_text(dir / "sizes.csv"));
  EXPECT_EQ(csv.value(0, "count"), 1000.0);
  EXPECT_EQ(csv.value(csv.rows.size() - 1, "count"), 1.0);  // the grid ends at the largest sample
}

TEST(SizesCli, BadInputIsBadInput) {
  struct Case {
    std::vector<std::string> args;
    std::string message;  // the whole of stderr, less its newline; "" to check the exit code only
  };
  const std::vector<Case> cases = {
      {{"segmented-power-law", "--preset", "isd", "--radius", "3 km/s"},
       "--radius: expected a length [m], got '3 km/s' (a speed [m s^-1])"},
      {{"segmented-power-law", "--preset", "isd", "--radius", "1km,,2km"},
       "--radius: an empty value in '1km,,2km' (give R1,R2,...)"},
      {{"segmented-power-law", "--preset", "isd", "--radius", "-1km"}, "--radius: a radius must be >= 0, got '-1km'"},
      {{"segmented-power-law", "--preset", "isd", "--sample", "0"},
       "--sample: expected a whole number from 1 to 2e+08 (such as 10000000 or 1e7), got '0'"},
      {{"segmented-power-law", "--preset", "isd", "--sample", "1.5"},
       "--sample: expected a whole number from 1 to 2e+08 (such as 10000000 or 1e7), got '1.5'"},
      {{"segmented-power-law", "--preset", "isd", "--sample", "100", "--scale-to", "800"},
       "ejecta sizes: --scale-to COUNT and --above R go together (the number of bodies larger than R is made COUNT)"},
      {{"segmented-power-law", "--preset", "isd", "--sample", "100", "--scale-to", "800", "--above", "3 s"},
       "--above: expected a length [m], got '3 s' (a time [s])"},
      {{"segmented-power-law", "--preset", "isd", "--set", "r_min=0", "--sample", "100"},
       "--sample: size-distribution.segmented-power-law (preset isd) has r_min = 0 (the r_min -> 0 limit): only its "
       "mass fractions are defined; set r_min > 0 to draw radii (--set r_min=1km)"},
      {{"segmented-power-law", "--seed", "3"}, ""},  // --seed needs --sample (CLI11)
      {{"segmented-powerlaw", "--preset", "isd"}, ""},
  };
  for (const Case& c : cases) {
    const CommandResult r = sizes(c.args);
    EXPECT_EQ(r.exit_code, 2) << show(r);
    if (!c.message.empty()) {
      EXPECT_EQ(r.err, c.message + "\n") << show(r);
    }
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  const CommandResult r = sizes({"segmented-powerlaw"});
  EXPECT_NE(r.err.find("unknown size-distribution 'segmented-powerlaw'; did you mean 'segmented-power-law'?"),
            std::string::npos)
      << show(r);
}

// ---------------------------------------------------------------------------------------------
// core/size_sample.hpp on a distribution of its own: N(r) = (r / r0)^-2 above r0 = 1 m, one
// segment up to 10 m and N = 0.1^-2 ... (r / 10)^-4 beyond: a two-segment power law.

namespace {

class TwoSegments final : public ejecta::sdk::SizeDistribution {
 public:
  double r_min() const override { return 1.0; }
  static double n(double r) { return r < 1.0 ? 1.0 : r < 10.0 ? 1.0 / (r * r) : 0.01 * std::pow(r / 10.0, -4.0); }
  void fraction_larger(std::span<const double> radius, std::span<double> fraction) const override {
    for (std::size_t i = 0; i < radius.size(); ++i) fraction[i] = n(radius[i]);
  }
  void mass_fraction_smaller(std::span<const double> radius, std::span<double> fraction) const override {
    for (std::size_t i = 0; i < radius.size(); ++i) fraction[i] = std::nan("");
  }
  void sample(std::span<const double> uniform, std::span<double> radius) const override {
    for (std::size_t i = 0; i < uniform.size(); ++i) {
      const double y = 1.0 - uniform[i];  // N(r) = y
      radius[i] = y > 0.01 ? 1.0 / std::sqrt(y) : 10.0 * std::pow(y / 0.01, -0.25);
    }
  }
  double mean_cube_radius() const override { return std::nan(""); }
};

}  // namespace

TEST(SizeSample, RadiiDependOnTheSeedAloneNotOnThreadsOrBlocks) {
  const TwoSegments d;
  const std::size_t n = 3 * ejecta::core::kSampleBlock + 17;
  const std::vector<double> one = ejecta::core::sample_radii(d, n, 42, 1);
  const std::vector<double> four = ejecta::core::sample_radii(d, n, 42, 4);
  EXPECT_EQ(one, four);
  // A shorter sample is a prefix of a longer one: radius i comes from block i / kSampleBlock.
  const std::vector<double> shorter = ejecta::core::sample_radii(d, 70000, 42, 2);
  EXPECT_TRUE(std::equal(shorter.begin(), shorter.end(), one.begin()));
  EXPECT_NE(ejecta::core::sample_radii(d, 100, 43, 1), std::vector<double>(one.begin(), one.begin() + 100));
  for (double r : one) ASSERT_GE(r, 1.0);
  EXPECT_EQ(ejecta::core::count_at_least(one, 1.0), n);
}

TEST(SizeSample, CumulativeCurveScalesTheExpectedCountAboveARadius) {
  const TwoSegments d;
  const std::vector<double> radii = ejecta::core::sample_radii(d, 100000, 7, 2);
  const auto curve = ejecta::core::cumulative_curve(radii, d, std::make_pair(5.0, 30.0), 50);
  ASSERT_EQ(curve.radius.size(), curve.count.size());
  ASSERT_EQ(curve.radius.size(), curve.analytic.size());
  EXPECT_EQ(curve.radius.front(), 1.0);
  EXPECT_EQ(curve.samples, 100000u);
  EXPECT_LT(rel(curve.scale, 5.0 / (100000.0 * TwoSegments::n(30.0))), 1e-12);
  bool saw = false;
  for (std::size_t i = 0; i < curve.radius.size(); ++i) {
    if (curve.radius[i] == 30.0) {
      saw = true;
      EXPECT_NEAR(curve.analytic[i], 5.0, 1e-9);
    }
    const double raw = curve.count[i] / curve.scale;
    EXPECT_EQ(std::llround(raw), static_cast<long long>(ejecta::core::count_at_least(radii, curve.radius[i])));
  }
  EXPECT_TRUE(saw);
  const auto raw = ejecta::core::cumulative_curve(radii, d, std::nullopt, 50);
  EXPECT_EQ(raw.scale, 1.0);
  EXPECT_EQ(raw.radius.size(), 50u);
  EXPECT_EQ(raw.radius.back(), raw.largest);
  EXPECT_EQ(raw.count.front(), 100000.0);
  EXPECT_THROW(ejecta::core::cumulative_curve({}, d, std::nullopt, 50), ejecta::sdk::InputError);
}

TEST(SizeSample, PowerLawSegmentsAreFoundFromTheCurve) {
  const TwoSegments d;
  const auto s = ejecta::core::power_law_segments(d, 1.0, 1000.0);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].index, 2.0, 1e-9);
  EXPECT_NEAR(s[1].index, 4.0, 1e-9);
  EXPECT_LT(rel(s[0].end, 10.0), 1e-9);
  EXPECT_EQ(s[0].start, 1.0);
  EXPECT_EQ(s[1].end, 1000.0);
}
