// `ejecta scaling MODEL`: evaluates one collision with an outcome model (kind "scaling": ls12,
// power-law, ...): the regime, the largest remnant M_tr, the model's specific energy Q and its
// threshold Q*, and the model's intermediate values (details()). --solve-v50 finds the speed at
// which M_tr/(M+m) = 0.5 by bisection on the model itself.
//
// The model's parameters are built from --preset and --set exactly as a scenario's component
// would be (core::resolve_parameters), so their errors read the same. Values take units
// ("1000 km", "40km/s", "30 deg", "1 g/cm^3"); a bare number is SI, so a bare angle is in
// radians. Exit codes: 0 ok, 1 runtime failure, 2 bad input.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cli_values.hpp"
#include "commands.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/scaling.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::cli {

namespace {

using json = nlohmann::json;

constexpr double kHalfPi = std::numbers::pi / 2.0;
constexpr double kEscapeFactorLimit = 1e3;  // --solve-v50 gives up past this times v_esc
constexpr double kBisectionTolerance = 1e-12;
constexpr double kJumpTolerance = 1e-6;

struct ScalingArgs {
  std::string model, target_radius, impactor_radius, density, target_density, impactor_density, velocity,
      angle = "0 deg", preset;
  std::vector<std::string> sets;
  bool solve_v50 = false, json = false;
};

struct Inputs {
  double target_radius = 0, target_density = 0, target_mass = 0;
  double impactor_radius = 0, impactor_density = 0, impactor_mass = 0;
  double angle = 0;
  std::optional<double> velocity;
};

double positive(const std::string& option, const std::string& raw, const sdk::Dimension& d, const char* what) {
  const double v = parse_value(option, raw, d);
  if (!(v > 0.0)) throw sdk::InputError(option + ": " + what + " must be > 0, got '" + trim(raw) + "'");
  return v;
}

double sphere_mass(double radius, double density) { return 4.0 * std::numbers::pi / 3.0 * density * radius * radius * radius; }

Inputs parse_inputs(const ScalingArgs& a) {
  auto need = [](const std::string& value, const std::string& message) {
    if (trim(value).empty()) throw sdk::InputError("ejecta scaling: " + message);
  };
  need(a.target_radius, "give the target's radius with --target-radius (such as '1000 km')");
  need(a.impactor_radius, "give the impactor's radius with --impactor-radius (such as '200 km')");
  const bool both = !a.density.empty(), target = !a.target_density.empty(), impactor = !a.impactor_density.empty();
  if (both && (target || impactor))
    throw sdk::InputError(
        "ejecta scaling: --density sets both bodies' density; give it or --target-density and --impactor-density, not "
        "both");
  if (!both && !(target && impactor))
    throw sdk::InputError(std::string("ejecta scaling: give the densities with --density (both bodies, such as '1 "
                                      "g/cm^3') or with --target-density and --impactor-density") +
                          (target ? " (--impactor-density is missing)" : impactor ? " (--target-density is missing)" : ""));
  if (a.velocity.empty() && !a.solve_v50)
    throw sdk::InputError("ejecta scaling: give the impact speed with --velocity (such as '40 km/s'), or --solve-v50");

  Inputs in;
  in.target_radius = positive("--target-radius", a.target_radius, sdk::dim::length, "a radius");
  in.impactor_radius = positive("--impactor-radius", a.impactor_radius, sdk::dim::length, "a radius");
  if (both) {
    in.target_density = in.impactor_density = positive("--density", a.density, sdk::dim::density, "a density");
  } else {
    in.target_density = positive("--target-density", a.target_density, sdk::dim::density, "a density");
    in.impactor_density = positive("--impactor-density", a.impactor_density, sdk::dim::density, "a density");
  }
  if (!a.velocity.empty()) {
    const double v = parse_value("--velocity", a.velocity, sdk::dim::speed);
    if (!(v >= 0.0)) throw sdk::InputError("--velocity: a speed must be >= 0, got '" + trim(a.velocity) + "'");
    in.velocity = v;
  }
  in.angle = parse_value("--angle", a.angle, sdk::dim::angle);
  // "90 deg" may round one ulp above pi/2.
  if (in.angle > kHalfPi && in.angle <= kHalfPi * (1.0 + 1e-12)) in.angle = kHalfPi;
  if (!(in.angle >= 0.0 && in.angle <= kHalfPi)) {
    std::string hint;
    if (core::parse_plain_number(trim(a.angle)))
      hint = " (a bare number is in radians: " + number(in.angle * 180.0 / std::numbers::pi) + " deg; write '" +
             trim(a.angle) + " deg' for degrees)";
    throw sdk::InputError("--angle: the impact angle must be from 0 to 90 deg, got '" + trim(a.angle) + "'" + hint);
  }
  in.target_mass = sphere_mass(in.target_radius, in.target_density);
  in.impactor_mass = sphere_mass(in.impactor_radius, in.impactor_density);
  return in;
}

sdk::Collision collision(const Inputs& in, double speed) {
  sdk::Collision c;
  c.target_mass = in.target_mass;
  c.target_radius = in.target_radius;
  c.impactor_mass = in.impactor_mass;
  c.impactor_radius = in.impactor_radius;
  c.speed = speed;
  c.angle = in.angle;
  return c;
}

std::string regime_name(const std::vector<std::string>& names, std::uint8_t i) {
  return i < names.size() ? names[i] : "regime #" + std::to_string(i);
}

struct V50 {
  double speed = 0, below = 0, above = 0;  // the bracket [below, above] around the crossing
  double fraction_below = 0, fraction_above = 0;  // M_tr/(M+m) at its ends
  std::uint8_t regime_below = 0, regime_above = 0;
  bool jump = false;
};

// M_tr/(M+m) = 0.5 by bracketing ([0, v_hi], v_hi doubling from the mutual escape speed) and
// bisection to a relative 1e-12. A model whose fraction is not monotonic may have other
// crossings: this finds one where it is >= 0.5 just below and < 0.5 just above.
V50 solve_v50(const sdk::OutcomeModel& model, const std::string& label, const Inputs& in) {
  const double total = in.target_mass + in.impactor_mass;
  auto at = [&](double v) { return model.evaluate_one(collision(in, v)); };
  auto fraction = [&](const sdk::OutcomeModel::One& o) { return o.m_tr / total; };
  const double v_esc = std::sqrt(2.0 * sdk::constants::G * total / (in.target_radius + in.impactor_radius));
  sdk::OutcomeModel::One lo_out = at(0.0);
  double lo = 0.0;
  if (!(fraction(lo_out) >= 0.5))
    throw sdk::RuntimeError(label + ": M_tr/(M+m) = " + number(fraction(lo_out)) +
                            " at v = 0, already below 0.5: there is no V50");
  const double limit = kEscapeFactorLimit * v_esc;
  double hi = v_esc;
  sdk::OutcomeModel::One hi_out = at(hi);
  while (fraction(hi_out) >= 0.5) {
    if (hi >= limit)
      throw sdk::RuntimeError(label + ": M_tr/(M+m) never falls to 0.5 below " + number(limit / 1e3) + " km/s (" +
                              number(kEscapeFactorLimit) + " times the mutual escape speed, " + number(v_esc / 1e3) +
                              " km/s): it is " + number(fraction(hi_out)) + " there (" +
                              regime_name(model.regimes(), hi_out.regime) + ")");
    lo = hi, lo_out = hi_out;
    hi = std::min(2.0 * hi, limit);
    hi_out = at(hi);
  }
  for (int i = 0; i < 200 && hi - lo > kBisectionTolerance * hi; ++i) {
    const double mid = lo + 0.5 * (hi - lo);
    if (mid <= lo || mid >= hi) break;
    const sdk::OutcomeModel::One o = at(mid);
    if (fraction(o) >= 0.5) lo = mid, lo_out = o;
    else hi = mid, hi_out = o;
  }
  V50 r;
  r.speed = lo + 0.5 * (hi - lo);
  r.below = lo;
  r.above = hi;
  r.fraction_below = fraction(lo_out);
  r.fraction_above = fraction(hi_out);
  r.regime_below = lo_out.regime;
  r.regime_above = hi_out.regime;
  r.jump = std::abs(r.fraction_below - 0.5) > kJumpTolerance || std::abs(r.fraction_above - 0.5) > kJumpTolerance;
  return r;
}

// "40 km/s", "1000 km": the unit people read these in, beside the SI value where it helps.
std::string with_unit(double v, const sdk::Dimension& d) {
  if (d == sdk::dim::speed) return number(v) + " m s^-1 (" + number(v / 1e3) + " km/s)";
  if (d == sdk::dim::length) return number(v) + " m (" + number(v / 1e3) + " km)";
  if (d == sdk::dim::specific_energy) return number(v) + " J kg^-1";
  if (d.dimensionless()) return number(v);
  return number(v) + " " + d.si_unit();
}

void line(const std::string& key, const std::string& value) {
  constexpr std::size_t kWidth = 18;
  std::cout << "  " << key << std::string(key.size() < kWidth ? kWidth - key.size() : 1, ' ') << value << "\n";
}

int run_scaling(const ScalingArgs& a) {
  core::Registry registry;
  core::PluginLoader loader(registry);
  if (trim(a.model).empty()) {
    std::vector<std::string> known = loader.known_names("scaling");
    throw sdk::InputError("ejecta scaling: give the outcome model (" +
                          (known.empty() ? std::string("none found on the plugin path") : "known: " + core::join(known)) +
                          ")");
  }
  const auto l = load_component<sdk::OutcomeModel>(loader, a.model, a.preset, a.sets, "mu_bar=0.36 or 'rho1=1 g/cm^3'");
  const Inputs in = parse_inputs(a);
  const sdk::OutcomeModel& model = *l.component;
  const std::vector<std::string> regimes = model.regimes();

  std::optional<V50> v50;
  if (a.solve_v50) v50 = solve_v50(model, l.label, in);
  const double speed = in.velocity ? *in.velocity : v50->speed;
  const sdk::Collision c = collision(in, speed);
  const sdk::OutcomeModel::One o = model.evaluate_one(c);
  const std::vector<sdk::NamedValue> details = model.details(c);
  const double total = in.target_mass + in.impactor_mass;
  const double mu = in.target_mass * in.impactor_mass / total;
  const double q_r = mu * speed * speed / (2.0 * total);
  const double fraction = o.m_tr / total;
  const std::string regime = regime_name(regimes, o.regime);
  const bool finite = std::isfinite(o.m_tr) && std::isfinite(o.q);

  if (a.json) {
    json inputs{{"target_radius", in.target_radius},     {"target_density", in.target_density},
                {"target_mass", in.target_mass},         {"impactor_radius", in.impactor_radius},
                {"impactor_density", in.impactor_density}, {"impactor_mass", in.impactor_mass},
                {"velocity", speed},                     {"angle", in.angle}};
    json out{{"model", a.model},
             {"parameters", parameters_json(l.params)},
             {"inputs", inputs},
             {"regime", regime},
             {"regimes", regimes},
             {"m_tr", o.m_tr},
             {"m_tr_fraction", fraction},
             {"q", o.q},
             {"q_star", o.q_star},
             {"q_over_q_star", o.q / o.q_star},
             {"q_r", q_r}};
    if (!in.velocity) out["velocity_from"] = "v50";
    json d = json::object();
    for (const auto& nv : details) {
      d[nv.name] = nv.value;
      if (!out.contains(nv.name)) out[nv.name] = nv.value;  // the command's own keys come first
    }
    out["details"] = d;
    if (v50) {
      out["v50"] = v50->speed;
      out["v50_jump"] = v50->jump;
      out["v50_bracket"] = {{"below", v50->below},
                            {"above", v50->above},
                            {"fraction_below", v50->fraction_below},
                            {"fraction_above", v50->fraction_above},
                            {"regime_below", regime_name(regimes, v50->regime_below)},
                            {"regime_above", regime_name(regimes, v50->regime_above)}};
    }
    std::cout << out.dump(2) << "\n";  // a non-finite value shows as null
  } else {
    std::cout << l.label << "\n";
    std::cout << "inputs:\n";
    line("target", "R = " + number(in.target_radius / 1e3) + " km, rho = " + number(in.target_density) +
                       " kg m^-3, M = " + number(in.target_mass) + " kg");
    line("impactor", "r = " + number(in.impactor_radius / 1e3) + " km, rho = " + number(in.impactor_density) +
                         " kg m^-3, m = " + number(in.impactor_mass) + " kg");
    line("speed", number(speed / 1e3) + " km/s" + (in.velocity ? "" : " (V50, solved)"));
    line("angle", number(in.angle * 180.0 / std::numbers::pi) + " deg" + (in.angle == 0.0 ? " (head-on)" : ""));
    std::cout << "outcome:\n";
    line("regime", regime);
    line("M_tr", number(o.m_tr) + " kg");
    line("M_tr/(M+m)", number(fraction));
    line("Q", number(o.q) + " J kg^-1");
    line("Q*", number(o.q_star) + " J kg^-1");
    line("Q/Q*", number(o.q / o.q_star));
    line("Q_R", number(q_r) + " J kg^-1");
    if (!details.empty()) {
      std::cout << "details:\n";
      for (const auto& nv : details) line(nv.name, with_unit(nv.value, nv.dimension));
    }
    if (v50) {
      std::cout << "V50 (M_tr/(M+m) = 0.5):\n";
      line("V50", with_unit(v50->speed, sdk::dim::speed));
      if (v50->jump)
        line("crossing", "a jump, not a root: M_tr/(M+m) falls from " + number(v50->fraction_below) + " (" +
                             regime_name(regimes, v50->regime_below) + ") to " + number(v50->fraction_above) + " (" +
                             regime_name(regimes, v50->regime_above) + ") there");
      else
        line("crossing", "a root (" + regime_name(regimes, v50->regime_above) + ")");
    }
    print_parameters(l.params, l.entry->info.schema, "the model's own defaults");
  }
  std::cout.flush();
  if (!finite) {
    std::cerr << "error: " << l.label << " returned a non-finite " << (std::isfinite(o.m_tr) ? "Q" : "M_tr") << "\n";
    return kRuntimeFailure;
  }
  return kOk;
}

}  // namespace

Subcommand add_scaling_command(CLI::App& app) {
  auto a = std::make_shared<ScalingArgs>();
  auto* cmd = app.add_subcommand("scaling", "Evaluate an outcome model (ls12, power-law) for one collision; --solve-v50");
  cmd->footer(
      "Examples:\n"
      "  ejecta scaling ls12 --target-radius 1000km --impactor-radius 200km --density '1 g/cm^3' --velocity 40km/s\n"
      "  ejecta scaling ls12 --target-radius 1000km --impactor-radius 200km --density 1000 --solve-v50 --json\n"
      "  ejecta scaling power-law --preset movshovitz-ice --target-radius 100km --impactor-radius 10km \\\n"
      "      --density 917 --velocity 3km/s --angle 45deg\n"
      "Values take units (\"1000 km\", \"40km/s\", \"30 deg\", \"1 g/cm^3\"); a bare number is SI, so a bare\n"
      "angle is in radians (0 = head-on, 90 deg = grazing). Masses are 4 pi / 3 rho R^3.\n"
      "--solve-v50 finds the speed where M_tr/(M+m) = 0.5: bracketing from the mutual escape\n"
      "speed sqrt(2 G (M+m) / (R+r)) upwards (doubling, up to 1000 times it), then bisection to a\n"
      "relative 1e-12; the output says whether the fraction crosses 0.5 continuously (a root) or\n"
      "jumps over it (a regime boundary). Without --velocity the outcome shown is at V50.\n"
      "--json prints SI values: model, parameters, inputs, regime, m_tr, m_tr_fraction, q, q_star,\n"
      "q_r (mu v^2 / (2 (M+m))), every details() value (also under \"details\"), and v50.");
  cmd->add_option("model", a->model, "Outcome model (kind scaling: ls12, power-law; `ejecta plugins` lists them)");
  cmd->add_option("--preset", a->preset, "Parameter preset (the model's `preset` parameter), e.g. ls12");
  cmd->add_option("--set", a->sets, "Set a parameter: --set mu_bar=0.36 (repeatable)")->allow_extra_args(false);
  cmd->add_option("--target-radius", a->target_radius, "Target radius R (\"1000 km\")");
  cmd->add_option("--impactor-radius", a->impactor_radius, "Impactor radius r (\"200 km\")");
  cmd->add_option("--density", a->density, "Bulk density of both bodies (\"1 g/cm^3\", \"1000\")");
  cmd->add_option("--target-density", a->target_density, "Target bulk density");
  cmd->add_option("--impactor-density", a->impactor_density, "Impactor bulk density");
  cmd->add_option("--velocity", a->velocity, "Impact speed (\"40 km/s\")");
  cmd->add_option("--angle", a->angle, "Impact angle from head-on, 0..90 deg (default 0 deg; bare: radians)");
  cmd->add_flag("--solve-v50", a->solve_v50, "Find the speed where M_tr/(M+m) = 0.5 (--velocity optional then)");
  cmd->add_flag("--json", a->json, "Print the result as one JSON object (SI units)");
  return {cmd, [a] { return run_scaling(*a); }};
}

}  // namespace ejecta::cli
