// `ejecta eos NAME`: evaluates one equation of state, for EOS authors and users checking a
// material. One state (--rho, --u) prints P, c_s and the regime; --grid writes a table over
// density and internal energy and a PNG of P(rho) on isoenergetic lines.
//
// The EOS parameters are built from --preset and --set exactly as a scenario's material would
// be (core::resolve_parameters: units, ranges, did-you-mean), so their errors read the same.
// Exit codes: 0 ok, 1 runtime failure (the EOS throws, or returns a non-finite value), 2 bad input.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "cli_values.hpp"
#include "commands.hpp"
#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/tools/plot.hpp"
#include "ejecta/core/limits.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/eos.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr std::size_t kMaxPoints = 100000, kMaxLines = 1000;
constexpr int kDefaultDensityPoints = 181;  // 60 per decade over 0.01..10 rho0, rho0 itself included

struct EosArgs {
  std::string name, preset, rho, u, rho_range, u_range, u_values, out = ".";
  std::vector<std::string> sets;
  bool json = false, grid = false;
};

// "LO:HI:N" -> N values, log-spaced when `log` (then 0 < LO required), evenly spaced otherwise.
std::vector<double> parse_range(const std::string& option, const std::string& text, const sdk::Dimension& want,
                                bool log) {
  const auto parts = split(text, ':');
  if (parts.size() != 3)
    throw sdk::InputError(option + ": expected LO:HI:N (such as 10:1e4:100 or '1 g/cm^3:5 g/cm^3:50'), got '" + text + "'");
  const double lo = parse_value(option + " (LO)", parts[0], want), hi = parse_value(option + " (HI)", parts[1], want);
  const std::string n_text = trim(parts[2]);
  std::size_t n = 0;
  auto [ptr, ec] = std::from_chars(n_text.data(), n_text.data() + n_text.size(), n);
  if (n_text.empty() || ec != std::errc() || ptr != n_text.data() + n_text.size() || n < 2 || n > kMaxPoints)
    throw sdk::InputError(option + ": N must be a whole number from 2 to " + std::to_string(kMaxPoints) + ", got '" +
                          n_text + "'");
  if (!(hi > lo)) throw sdk::InputError(option + ": HI must be larger than LO ('" + text + "')");
  if (log && !(lo > 0)) throw sdk::InputError(option + ": the values are log-spaced, so LO must be > 0 ('" + text + "')");
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    v[i] = log ? std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo))) : lo + t * (hi - lo);
  }
  v.front() = lo;
  v.back() = hi;
  return v;
}

using LoadedEos = LoadedComponent<sdk::Eos>;

LoadedEos load_eos(core::PluginLoader& loader, const EosArgs& a) {
  return load_component<sdk::Eos>(loader, a.name, a.preset, a.sets);
}

json parameters_json(const LoadedEos& l) { return cli::parameters_json(l.params); }

void print_parameters(const LoadedEos& l) { cli::print_parameters(l.params, l.entry->info.schema, "the EOS's own defaults"); }

int one_state(const EosArgs& a, const LoadedEos& l) {
  if (a.rho.empty() || a.u.empty())
    throw sdk::InputError("ejecta eos: give the state with --rho and --u (or --grid for a table)");
  const double rho = parse_value("--rho", a.rho, sdk::dim::density);
  const double u = parse_value("--u", a.u, sdk::dim::specific_energy);
  if (rho < 0) throw sdk::InputError("--rho: a density must be >= 0, got '" + a.rho + "'");
  double p = 0, c = 0;
  l.component->evaluate_one(rho, u, p, c);
  const std::string regime = l.component->regime(rho, u);
  const double rho0 = l.component->reference_density();
  const bool finite = std::isfinite(p) && std::isfinite(c);

  if (a.json) {
    json out{{"eos", a.name},          {"parameters", parameters_json(l)}, {"density", rho},
             {"internal_energy", u},   {"pressure", p},                    {"sound_speed", c},
             {"regime", regime},       {"reference_density", rho0}};
    std::cout << out.dump(2) << "\n";  // a non-finite value shows as null
  } else {
    std::cout << l.label << "\n";
    std::string rel;
    if (std::isfinite(rho0) && rho0 > 0) rel = "  (" + number(rho / rho0) + " rho0; rho0 = " + number(rho0) + " kg m^-3)";
    std::cout << "  density          " << number(rho) << " kg m^-3" << rel << "\n"
              << "  internal energy  " << number(u) << " J kg^-1\n"
              << "  pressure         " << number(p) << " Pa\n"
              << "  sound speed      " << number(c) << " m s^-1\n"
              << "  regime           " << (regime.empty() ? "(single branch)" : regime) << "\n";
    print_parameters(l);
  }
  std::cout.flush();
  if (!finite) {
    std::cerr << "error: " << l.label << " returned a non-finite " << (std::isfinite(p) ? "sound speed" : "pressure")
              << " at rho = " << number(rho) << " kg m^-3, u = " << number(u) << " J kg^-1\n";
    return kRuntimeFailure;
  }
  return kOk;
}

// The energies where the EOS switches regime (Tillotson's u_iv and u_cv below rho0), found by
// scanning u from 1 to 1e12 J/kg at 20 points per decade at a few densities around rho0.
std::vector<double> regime_switch_energies(const sdk::Eos& eos, double rho0) {
  std::vector<double> found;
  if (!(std::isfinite(rho0) && rho0 > 0)) return found;
  for (double f : {0.1, 0.5, 0.9, 2.0}) {
    const double rho = f * rho0;
    try {
      std::string last = eos.regime(rho, 0.0);
      for (int i = 0; i <= 240; ++i) {
        const double u = std::pow(10.0, i / 20.0);
        std::string r = eos.regime(rho, u);
        if (r != last) found.push_back(u);
        last = std::move(r);
      }
    } catch (const std::exception&) {
      // An EOS that cannot say its regime here has no scale to offer.
    }
  }
  return found;
}

// The default isoenergetic lines: u = 0 and five half-decade values (1 or 3 times a power of
// ten) whose largest is the first at or above 3 S, S being the EOS's largest natural energy
// scale: the highest energy at which it switches regime (Tillotson: u_cv), else its largest
// specific-energy parameter. 0 and 1e5..1e8 J/kg for an EOS with neither.
std::vector<double> default_energies(const LoadedEos& l) {
  double scale = 0.0;
  for (double u : regime_switch_energies(*l.component, l.component->reference_density())) scale = std::max(scale, u);
  if (scale <= 0.0)
    for (const auto& [k, v] : l.params.values()) {
      const sdk::ParamSpec* s = l.entry->info.schema.find(k);
      if (s && s->type == sdk::ParamType::real && s->dimension == sdk::dim::specific_energy &&
          std::holds_alternative<double>(v)) {
        const double x = std::get<double>(v);
        if (std::isfinite(x) && x > scale) scale = x;
      }
    }
  if (scale <= 0.0) return {0.0, 1e5, 1e6, 1e7, 1e8};
  // Half-decade steps: k even -> 10^(k/2), k odd -> 3 * 10^((k-1)/2).
  auto value = [](int k) {
    const int e = k >= 0 ? k / 2 : -((1 - k) / 2);
    return (k - 2 * e == 1 ? 3.0 : 1.0) * std::pow(10.0, e);
  };
  int top = -40;
  while (value(top) < 3.0 * scale * (1 - 1e-9) && top < 80) ++top;
  std::vector<double> us{0.0};
  for (int k = top - 4; k <= top; ++k) us.push_back(value(k));
  return us;
}

int grid(const EosArgs& a, const LoadedEos& l) {
  const double rho0 = l.component->reference_density();
  std::vector<double> rhos;
  if (!a.rho_range.empty()) {
    rhos = parse_range("--rho-range", a.rho_range, sdk::dim::density, /*log=*/true);
  } else {
    if (!(std::isfinite(rho0) && rho0 > 0))
      throw sdk::InputError(l.label + " has no positive reference density (" + number(rho0) +
                            "): give the densities with --rho-range LO:HI:N");
    for (int i = 0; i < kDefaultDensityPoints; ++i)
      rhos.push_back(rho0 * std::pow(10.0, -2.0 + 3.0 * i / (kDefaultDensityPoints - 1)));
  }
  std::vector<double> us;
  if (!a.u_values.empty()) {
    for (const auto& s : split(a.u_values, ',')) us.push_back(parse_value("--u-values", s, sdk::dim::specific_energy));
    if (us.empty() || us.size() > kMaxLines)
      throw sdk::InputError("--u-values: give 1 to " + std::to_string(kMaxLines) + " comma-separated energies");
  } else if (!a.u_range.empty()) {
    std::vector<double> r = parse_range("--u-range", a.u_range, sdk::dim::specific_energy, false);
    const double lo = r.front();
    if (lo > 0) r = parse_range("--u-range", a.u_range, sdk::dim::specific_energy, true);
    if (r.size() > kMaxLines) throw sdk::InputError("--u-range: at most " + std::to_string(kMaxLines) + " lines");
    us = std::move(r);
  } else {
    us = default_energies(l);
  }

  // One batch call per isoenergetic line. The table is held whole (values, then its CSV text,
  // about 120 bytes a state) before it is written: refuse one that cannot fit (issue 22, item 4).
  const std::size_t n = rhos.size();
  {
    const std::uint64_t states = static_cast<std::uint64_t>(n) * us.size();
    core::check_memory(states * 120, "ejecta eos --grid: the table",
                       std::to_string(n) + " densities x " + std::to_string(us.size()) + " energies x 120 bytes",
                       "give fewer points (--rho-range LO:HI:N) or energies");
  }
  std::vector<std::vector<double>> pressure(us.size(), std::vector<double>(n)), sound(us.size(), std::vector<double>(n));
  std::size_t bad = 0;
  std::string first_bad;
  for (std::size_t j = 0; j < us.size(); ++j) {
    const std::vector<double> u(n, us[j]);
    l.component->evaluate(rhos, u, pressure[j], sound[j]);
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(pressure[j][i]) || !std::isfinite(sound[j][i])) {
        if (bad++ == 0) first_bad = "rho = " + number(rhos[i]) + " kg m^-3, u = " + number(us[j]) + " J kg^-1";
      }
  }

  const fs::path dir = a.out;
  fs::create_directories(dir);
  const fs::path csv = dir / "eos_grid.csv", png = dir / "eos_grid.png";
  std::string table = "density,internal_energy,pressure,sound_speed,regime\n";
  for (std::size_t j = 0; j < us.size(); ++j)
    for (std::size_t i = 0; i < n; ++i)
      table += sdk::format_number(rhos[i], sdk::round_trip) + "," + sdk::format_number(us[j], sdk::round_trip) + "," +
               sdk::format_number(pressure[j][i], sdk::round_trip) + "," +
               sdk::format_number(sound[j][i], sdk::round_trip) + "," + csv_cell(l.component->regime(rhos[i], us[j])) +
               "\n";
  io::write_text_atomic(csv, table);
  const std::size_t rows = n * us.size();
  if (!a.json) std::cout << "wrote " << csv.string() << " (" << rows << " rows: " << n << " densities x " << us.size() << " energies)\n" << std::flush;

  // P(rho) on isoenergetic lines, log density axis. The pressure axis is log when every P is
  // positive, otherwise symlog (log beyond a small linear band around 0, so zero and tension
  // are shown).
  core::PlotSpec spec;
  spec.title = l.label + ": P(\u03c1) on isoenergetic lines";
  spec.xlabel = "density \u03c1 [kg m^-3]";
  spec.xscale = core::AxisScale::log;
  spec.colormap = "viridis";
  bool all_positive = true;
  double pmin = HUGE_VAL, pmax = -HUGE_VAL;
  for (std::size_t j = 0; j < us.size(); ++j) {
    core::LineSeries s;
    s.label = "u = " + number(us[j]) + " J/kg";
    s.x = rhos;
    s.y = pressure[j];
    for (double p : s.y)
      if (std::isfinite(p)) {
        all_positive = all_positive && p > 0;
        pmin = std::min(pmin, p), pmax = std::max(pmax, p);
      }
    spec.series.push_back(std::move(s));
  }
  if (all_positive) {
    spec.yscale = core::AxisScale::log;
    spec.ylabel = "pressure P [Pa]";
  } else {
    spec.yscale = core::AxisScale::symlog;
    spec.y_linthresh = core::auto_linthresh(spec.series, true);
    spec.ylabel = "pressure P [Pa] (symlog: linear within \u00b1" + number(spec.y_linthresh) + " Pa)";
  }
  if (std::isfinite(rho0) && rho0 > 0 && pmin <= pmax && rho0 >= rhos.front() && rho0 <= rhos.back()) {
    core::LineSeries ref;
    ref.label = "\u03c1\u2080 = " + number(rho0) + " kg/m^3";
    ref.x = {rho0, rho0};
    ref.y = {all_positive ? pmin : std::min(pmin, 0.0), pmax};
    ref.linestyle = "--";
    ref.color = "0.5";
    spec.series.push_back(std::move(ref));
  }
  core::write_line_plot(png, spec);  // throws (exit 1) after the CSV is written when matplotlib is missing

  if (a.json)
    std::cout << json{{"eos", a.name}, {"parameters", parameters_json(l)}, {"csv", csv.string()}, {"png", png.string()},
                      {"rows", rows}, {"densities", n}, {"internal_energies", us}, {"non_finite", bad}}.dump(2)
              << "\n";
  else
    std::cout << "wrote " << png.string() << "\n";
  std::cout.flush();
  if (bad > 0) {
    std::cerr << "error: " << l.label << " returned " << bad << " non-finite value(s), first at " << first_bad << "\n";
    return kRuntimeFailure;
  }
  return kOk;
}

int run_eos(const EosArgs& a) {
  core::Registry registry;
  core::PluginLoader loader(registry);
  const LoadedEos l = load_eos(loader, a);
  return a.grid ? grid(a, l) : one_state(a, l);
}

}  // namespace

Subcommand add_eos_command(CLI::App& app) {
  auto a = std::make_shared<EosArgs>();
  auto* cmd = app.add_subcommand("eos", "Evaluate an equation of state: P, c_s and regime at one state, or a table and plot (--grid)");
  cmd->footer(
      "Examples:\n"
      "  ejecta eos tillotson --preset ice --rho 926.17 --u 0\n"
      "  ejecta eos ideal-gas --set gamma=1.4 --rho '1 g/cm^3' --u 2.5 --json\n"
      "  ejecta eos tillotson --preset basalt --grid --out eos-basalt\n"
      "Quantities take units (\"0.92617 g/cm^3\", \"3 MJ/kg\"); a bare number is SI.\n"
      "--grid writes DIR/eos_grid.csv (density,internal_energy,pressure,sound_speed,regime) and\n"
      "DIR/eos_grid.png: P(rho) on isoenergetic lines, log density axis; the pressure axis is log\n"
      "when every P > 0, otherwise symlog (linear within a band around 0 given in the axis label).\n"
      "Defaults: densities 0.01..10 rho0 (181 log-spaced points); energies 0 and five half-decade\n"
      "values (1e6, 3e6, ...) up to the first at or above 3 times the EOS's largest energy scale:\n"
      "the highest energy where its regime changes (Tillotson: u_cv), else its largest\n"
      "specific-energy parameter, else 0 and 1e5..1e8 J/kg.\n"
      "The PNG needs python3-matplotlib.");
  cmd->add_option("name", a->name, "EOS component name (`ejecta plugins` lists them)")->required();
  cmd->add_option("--preset", a->preset, "Parameter preset (the EOS's `preset` parameter), e.g. ice");
  cmd->add_option("--set", a->sets, "Set a parameter: --set gamma=1.4, --set 'rho0=0.917 g/cm^3' (repeatable)")
      ->allow_extra_args(false);
  auto* rho = cmd->add_option("--rho", a->rho, "Density (\"926.17\", \"0.92617 g/cm^3\")");
  auto* u = cmd->add_option("--u", a->u, "Specific internal energy (\"0\", \"2 MJ/kg\")");
  cmd->add_flag("--json", a->json, "Print the result as JSON (SI units)");
  auto* grid_flag = cmd->add_flag("--grid", a->grid, "Write a table and a PNG over density and internal energy");
  rho->excludes(grid_flag);
  u->excludes(grid_flag);
  cmd->add_option("--rho-range", a->rho_range, "Grid densities LO:HI:N, log-spaced (default 0.01 rho0:10 rho0:181)")
      ->needs(grid_flag);
  auto* u_range = cmd->add_option("--u-range", a->u_range,
                                  "Grid energies LO:HI:N: log-spaced when LO > 0, evenly spaced otherwise")
                      ->needs(grid_flag);
  cmd->add_option("--u-values", a->u_values, "Grid energies as a list: 0,1e6,'3 MJ/kg'")
      ->needs(grid_flag)
      ->excludes(u_range);
  cmd->add_option("--out", a->out, "Folder for eos_grid.csv and eos_grid.png (default: the current folder)")
      ->needs(grid_flag);
  return {cmd, [a] { return run_eos(*a); }};
}

}  // namespace ejecta::cli
