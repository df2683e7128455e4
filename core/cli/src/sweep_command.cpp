// `ejecta sweep SCENARIO --vary KEY=V1,V2,... [--vary KEY2=W1,W2,...] [--reference KEY=V[,KEY2=W]]
//  [--value PASS.VALUE | verify.METRIC] [--verify PROBLEM] [--error NAME] [--cost cpu|wall]
//  [--threshold X] [--out DIR] [--set K=V ...] [--threads N] [--jobs J] [--no-plot] [--quiet] [--json]`
//
// Runs one scenario over a grid of settings and tabulates, for each run, a value, its cost and
// its errors: speed against accuracy, measured. One --vary is the classic sweep (bound-mass.
// bound_fraction against impact.speed, and the interpolated key value where it crosses 0.5,
// catastrophic disruption); several --vary give every combination of their values (the
// cartesian product; the first key varies slowest), such as bodies.target.nodes_across ×
// physics.gravity.theta × timestep.courant.factor, physics.hydro.kernel, physics.hydro.density,
// bodies.target.placer, physics.hydro.h_max, timestep.acceleration.fraction, ... (any key of the
// scenario; values with units as anywhere: "13 km/s", "3 t_grav").
//
// Each run is this same binary as a child process (`ejecta run SCENARIO --out DIR/run_NN --set
// ... --threads T --quiet`, started with posix_spawn: no shell, so no quoting), at most --jobs at
// a time (default 1; --threads each, default cores / jobs), with its console output in
// DIR/run_NN.log. Children rather than in-process runs: the core's logger cannot drop a file
// sink again (see compare-placers), OpenMP's thread count is process-wide, a run that crashes
// takes only itself down, and each child's own resource usage comes back with it from wait4()
// (sweep_runs.hpp). A progress bar across the runs on stderr, with one line per finished run.
//
// Per run (sweep.csv, sweep.md, sweep.json):
//   value         VALUE of the last record in DIR/run_NN/analysis/PASS.json (a scenario without an
//                 `analysis.PASS` section gets `analysis.PASS.at=end`), or with --value
//                 verify.METRIC a metric of the --verify check; by default
//                 bound-mass.bound_fraction, or with --verify the check's main error (density_l1
//                 for sod and sedov, else its first thresholded metric).
//   cost          wall_s (the process's wall time as the sweep measured it), cpu_s (its user +
//                 system CPU time, ru_utime + ru_stime from wait4), max_rss_mib (its peak resident
//                 memory, ru_maxrss), steps (manifest.json), and the manifest's timings_s.
//   errors        reference_error = |value - value of the reference run| when --reference names
//                 it: the reference run has the scenario's settings (with the --set list) but
//                 for the varied keys --reference names, which take its values; it is run too
//                 (DIR/run_ref/) unless a grid point has the same settings (compared in the
//                 resolved scenarios). energy_drift = |E_tot(end) - E_tot(0)| / (|E_kin(0)| +
//                 |E_int(0)| + |E_pot(0)|) from diagnostics.csv (the scale of
//                 analysis.conservation). With --verify PROBLEM, every metric of `ejecta verify
//                 PROBLEM DIR/run_NN` (core/tools/include/ejecta/tools/verification/checks.hpp), run in
//                 process when the run ends, as verify.METRIC: sod and sedov density_l1 against the
//                 exact solution, sphere-potential the potential error of the gravity solver, ...
//   Pareto        --cost (cpu, default; or wall) against --error (default reference_error with a
//                 reference, else verify.<main metric> with --verify, else energy_drift; also
//                 `value` when the value is itself an error): a run is Pareto-optimal when no other
//                 run is both cheaper and more accurate (sweep_pareto.hpp). The reference run is
//                 not rated (its error is 0 by definition).
//
// Outputs in DIR (default output/<scenario name>-sweep), tables first: sweep.csv (full precision,
// SI), sweep.md (the table, the Pareto-optimal settings cheapest first, the command line, the
// crossing), sweep.json (the same, each run's manifest timings), sweep.png (the value against
// the first key, a line per combination of the others; one key: the threshold dashed and the
// crossing dotted) and pareto.png (cost against error, the Pareto-optimal settings marked and
// labelled); --no-plot skips the PNGs, a missing matplotlib only warns. --json prints sweep.json.
// A key's axis is its SI value in each variant's resolved scenario, shown in the unit its values
// were written in when they share one; keys whose values are not numbers (a placer name) are
// placed by their index in the list.
//
// The crossing (one key only): the grid runs sorted by the key, the first adjacent pair whose
// values lie on either side of the threshold (>= on one side, < on the other), interpolated.
//
// Before anything runs: the options are checked (a duplicate --vary key, a --reference key that
// is not varied or named twice, an unknown --verify problem, --value, --error or --cost), and
// every variant and the reference are loaded with the core's scenario loader with the overrides
// their runs get, so a bad key or value is reported with the loader's located error; nothing is
// written then.
//
// Exit codes: 0 ok; 1 a run failed (the others still run and are reported); 2 bad input
// (reported before anything runs or is written).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "ejecta/core/limits.hpp"
#include "ejecta/core/initial_conditions.hpp"
#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/tools/verification/checks.hpp"
#include "ejecta/sdk/analysis.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/log.hpp"
#include "ejecta/sdk/units.hpp"
#include "sweep_grid.hpp"
#include "sweep_output.hpp"
#include "sweep_pareto.hpp"
#include "sweep_runs.hpp"
#include "ejecta/core/interrupt.hpp"

namespace ejecta::cli {

namespace {

using namespace sweep;
namespace verification = core::verification;

constexpr int kOk = 0, kRuntimeFailure = 1;
constexpr const char* kDefaultValue = "bound-mass.bound_fraction";
// Values of the bound-mass pass tabulated beside the chosen one when its records have them.
const std::vector<std::string> kBoundMassExtras{"bound_fraction_of_target", "bound_mass"};

struct Args {
  std::string scenario, out, value, verify, error, cost = "cpu";
  std::vector<std::string> varies, references, sets;
  double threshold = 0.5;
  int threads = -1, jobs = 1;
  bool no_plot = false, quiet = false, json = false, resume = false;
};

// The command line as typed, with the program named `ejecta` (no machine-specific path).
std::string command_line_text(const Args& a) {
  if (std::string typed = typed_command_line(); !typed.empty()) return typed;
  // No /proc: rebuild it from the parsed options.
  std::string line = "ejecta sweep " + shell_word(a.scenario);
  for (const auto& v : a.varies) line += " --vary " + shell_word(v);
  for (const auto& r : a.references) line += " --reference " + shell_word(r);
  if (!a.value.empty()) line += " --value " + shell_word(a.value);
  if (!a.verify.empty()) line += " --verify " + shell_word(a.verify);
  if (!a.error.empty()) line += " --error " + shell_word(a.error);
  line += " --cost " + shell_word(a.cost) + " --threshold " + core::format_real(a.threshold);
  if (!a.out.empty()) line += " --out " + shell_word(a.out);
  for (const auto& s : a.sets) line += " --set " + shell_word(s);
  if (a.threads >= 0) line += " --threads " + std::to_string(a.threads);
  line += " --jobs " + std::to_string(a.jobs);
  if (a.no_plot) line += " --no-plot";
  if (a.quiet) line += " --quiet";
  if (a.json) line += " --json";
  if (a.resume) line += " --resume";
  return line;
}

// ---- the options ----------------------------------------------------------------------------

ValueName parse_value_name(const std::string& text) {
  const auto dot = text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == text.size())
    throw sdk::InputError("command line: --value " + text +
                          ": expected PASS.VALUE, an analysis pass and a value it reports, such as " + kDefaultValue +
                          " (or verify.METRIC with --verify PROBLEM)");
  return {text.substr(0, dot), text.substr(dot + 1)};
}

// The thresholded metrics of a verification problem (those its settings name).
std::vector<std::string> verify_metric_names(const std::string& problem) {
  std::vector<std::string> names;
  for (const auto& p : verification::verification_problems())
    if (p.name == problem)
      for (const auto& s : p.settings)
        if (s.threshold) names.push_back(s.name);
  return names;
}

// The main error of a problem: density_l1 where it has one (sod, sedov), else its first metric.
std::string main_verify_metric(const std::string& problem) {
  const auto names = verify_metric_names(problem);
  if (std::find(names.begin(), names.end(), "density_l1") != names.end()) return "density_l1";
  return names.empty() ? std::string() : names.front();
}

void check_verify_metric(const std::string& option, const std::string& text, const std::string& problem,
                         const std::string& metric) {
  if (problem.empty())
    throw sdk::InputError("command line: " + option + " " + text + ": verify.METRIC needs --verify PROBLEM (" +
                          core::join(verification::verification_problem_names()) + ")");
  const auto names = verify_metric_names(problem);
  if (std::find(names.begin(), names.end(), metric) == names.end())
    throw sdk::InputError("command line: " + option + " " + text + ": " +
                          core::unknown_name("metric of verify " + problem, metric, names));
}

// ---- the variants, loaded before anything runs ----------------------------------------------

// A grid point or the reference run, as its run will load it.
struct Variant {
  std::vector<std::string> texts;      // each key's value as written
  std::vector<std::string> overrides;  // the --set list its run gets (without its folder and threads)
  std::vector<double> xs;              // each key in the resolved scenario (NaN: not a number)
  std::vector<std::optional<std::string>> resolved;  // each key's resolved YAML, to compare settings
  sdk::UnitTable scene_units;          // t_grav etc. of this variant, for its written units
  bool loaded = false;
};

std::optional<YAML::Node> node_at(const YAML::Node& node, const std::vector<std::string>& parts, std::size_t i) {
  if (i == parts.size()) return node;
  if (!node.IsMap()) return std::nullopt;
  const YAML::Node child = node[parts[i]];
  if (!child.IsDefined()) return std::nullopt;
  return node_at(child, parts, i + 1);
}

// Every problem of every variant in one report, each once (a bad key is bad in all of them).
class VariantProblems {
 public:
  explicit VariantProblems(const std::string& scenario) {
    std::ifstream in(scenario, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    list_.add_source(scenario, ss.str());
  }
  // A problem already reported for another value is left out; the override's own text is not
  // compared (no.such.key=1 and no.such.key=2 are one mistake), while a bad value is (its
  // message quotes it).
  void add(const core::ScenarioError& e) {
    for (const auto& p : e.problems()) {
      const std::string id = p.where.file + ":" + std::to_string(p.where.line) + ":" +
                             std::to_string(p.where.column) + ":" + p.message;
      if (std::find(seen_.begin(), seen_.end(), id) != seen_.end()) continue;
      seen_.push_back(id);
      list_.add(p.where, p.message);
    }
  }
  void throw_if_any() const {
    if (!list_.empty()) throw core::ScenarioError(list_);
  }

 private:
  core::ProblemList list_;
  std::vector<std::string> seen_;
};

bool has_pass(const core::Scenario& s, const std::string& pass) {
  return std::any_of(s.analyses.begin(), s.analyses.end(),
                     [&](const core::AnalysisSpec& an) { return an.pass.name == pass; });
}

// A pass that declares its value names must declare VALUE; checked before anything runs.
void check_value_name(const core::Scenario& s, const ValueName& v, core::Registry& registry) {
  for (const auto& an : s.analyses) {
    if (an.pass.name != v.pass) continue;
    const auto names = registry.create<sdk::Analysis>(an.pass.name, an.pass.params)->value_names();
    if (!names.empty() && std::find(names.begin(), names.end(), v.value) == names.end())
      throw sdk::InputError("command line: --value " + v.pass + "." + v.value + ": " +
                            core::unknown_name("value of analysis pass '" + v.pass + "'", v.value, names));
  }
}

// ---- the axes -------------------------------------------------------------------------------

struct AxisPoint {
  const std::string* text;
  double x_si;
  const sdk::UnitTable* units;
};

// The SI unit of the parameter a dotted key names ("m s^-1" for impact.speed); "" when it is
// dimensionless or not found. Only labels values written as bare SI numbers.
std::string key_si_unit(const std::string& key, const core::Scenario& s, const core::Registry& registry) {
  const std::vector<std::string> parts = split(key, '.');
  if (parts.size() < 2) return "";
  const std::string name = parts.back();
  const std::vector<std::string> section(parts.begin(), parts.end() - 1);
  auto unit_in = [&](const sdk::ParameterSchema& schema) -> std::optional<std::string> {
    const sdk::ParamSpec* spec = schema.find(name);
    if (!spec) return std::nullopt;
    return spec->dimension.dimensionless() ? std::string() : spec->dimension.si_unit();
  };
  for (const auto& sec : core::core_sections()) {
    const std::vector<std::string> pattern = split(sec.path, '.');
    bool match = pattern.size() == section.size();
    for (std::size_t i = 0; match && i < pattern.size(); ++i) match = pattern[i] == "NAME" || pattern[i] == section[i];
    if (match)
      if (auto u = unit_in(sec.schema)) return *u;
  }
  // A component's own parameter (physics.gravity.theta, bodies.NAME.<placer key>, ...).
  std::string kind, component;
  if (section.size() == 2 && section[0] == "physics" && section[1] == "gravity" && s.gravity) {
    kind = "gravity", component = s.gravity->name;
  } else if (section.size() == 2 && section[0] == "physics" && section[1] == "hydro" && s.hydro) {
    kind = "hydro", component = s.hydro->name;
  } else if (section.size() == 2 && (section[0] == "timestep" || section[0] == "analysis")) {
    kind = section[0], component = section[1];
  } else if (section.size() == 2 && section[0] == "bodies") {
    for (const auto& b : s.bodies)
      if (b.name == section[1]) kind = "placer", component = b.placer.name;
  } else if (section.size() == 2 && section[0] == "materials") {
    for (const auto& m : s.materials)
      if (m.name == section[1]) kind = "eos", component = m.eos.name;
  }
  if (const core::RegistryEntry* e = kind.empty() ? nullptr : registry.find(kind, component))
    if (auto u = unit_in(e->info.schema)) return *u;
  return "";
}

// The unit part of a value as written ("km/s" of "13 km/s", "" of "13000"); nullopt when the
// text does not start with a number.
std::optional<std::string> written_unit(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  std::strtod(begin, &end);
  if (end == begin) return std::nullopt;
  return trimmed(end);
}

XAxis choose_axis(const std::vector<AxisPoint>& points, const std::string& key, const core::Scenario& first,
                  const core::Registry& registry) {
  XAxis axis;
  if (std::any_of(points.begin(), points.end(), [](const AxisPoint& p) { return std::isnan(p.x_si); })) {
    axis.by_index = true;
    return axis;
  }
  // The SI unit: from a value written with units, else from the key's declaration.
  for (const auto& p : points) {
    const auto unit = written_unit(*p.text);
    if (!unit || unit->empty()) continue;
    try {
      const sdk::Dimension d = sdk::parse_quantity(*p.text, p.units).dimension;
      if (!d.dimensionless()) axis.si_unit = d.si_unit();
    } catch (const sdk::InputError&) {
      // The loader accepted it, so this cannot fail; an unlabelled axis is the fallback anyway.
    }
    break;
  }
  if (axis.si_unit.empty()) axis.si_unit = key_si_unit(key, first, registry);
  axis.unit = axis.si_unit;

  const auto common = written_unit(*points.front().text);
  if (!common || common->empty()) return axis;
  std::optional<double> factor;
  for (const auto& p : points) {
    const auto unit = written_unit(*p.text);
    if (!unit || *unit != *common) return axis;
    double f = 0;
    try {
      f = sdk::parse_unit(*unit, p.units).value;
    } catch (const sdk::InputError&) {
      return axis;
    }
    if (factor && std::abs(f - *factor) > 1e-12 * std::abs(*factor)) return axis;
    factor = f;
  }
  if (!factor || !(*factor > 0) || !std::isfinite(*factor)) return axis;
  axis.unit = *common;
  axis.factor = *factor;
  return axis;
}

// ---- the command ----------------------------------------------------------------------------

// run_00, run_01, ...: zero-padded to the widest index (at least two digits), so that the
// folders list in run order.
std::string run_name(std::size_t k, std::size_t count) {
  const std::size_t width = std::max<std::size_t>(2, std::to_string(count ? count - 1 : 0).size());
  const std::string digits = std::to_string(k);
  return "run_" + std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits;
}

// `ejecta run SCENARIO --out DIR --set ... --threads T --quiet --overwrite`, argv[0] the binary.
std::vector<std::string> run_argv(const Args& a, const std::vector<std::string>& overrides, const fs::path& dir,
                                  int threads) {
  std::vector<std::string> argv{self_exe().string(), "run", a.scenario, "--out", dir.string()};
  for (const auto& o : overrides) {
    argv.push_back("--set");
    argv.push_back(o);
  }
  // The sweep owns DIR/run_NN: a run again replaces what an earlier sweep left there.
  argv.insert(argv.end(), {"--threads", std::to_string(threads), "--quiet", "--overwrite"});
  return argv;
}

int run_sweep(const Args& a) {
  // 1. The options, checked before any scenario is loaded.
  if (!std::isfinite(a.threshold)) throw sdk::InputError("command line: --threshold must be a finite number");
  const std::vector<Vary> varies = parse_varies(a.varies);
  if (!a.verify.empty()) {
    const auto names = verification::verification_problem_names();
    if (std::find(names.begin(), names.end(), a.verify) == names.end())
      throw sdk::InputError("command line: --verify " + a.verify + ": " +
                            core::unknown_name("verification problem", a.verify, names));
  }
  const std::string value_text_given =
      !a.value.empty() ? a.value : !a.verify.empty() ? "verify." + main_verify_metric(a.verify) : kDefaultValue;
  const ValueName v = parse_value_name(value_text_given);
  if (v.from_verify()) check_verify_metric("--value", value_text_given, a.verify, v.value);
  const std::vector<ReferenceSetting> reference = parse_reference(a.references, varies);
  if (a.cost != "cpu" && a.cost != "wall")
    throw sdk::InputError("command line: --cost " + a.cost + ": " + core::unknown_name("cost", a.cost, {"cpu", "wall"}));
  std::string error_name = a.error == "reference" ? "reference_error" : a.error;
  if (error_name.empty())
    error_name = !reference.empty() ? "reference_error"
                 : !a.verify.empty() ? "verify." + main_verify_metric(a.verify)
                                     : "energy_drift";
  if (error_name.rfind("verify.", 0) == 0) {
    check_verify_metric("--error", a.error, a.verify, error_name.substr(7));
  } else if (error_name == "reference_error") {
    if (reference.empty())
      throw sdk::InputError("command line: --error " + a.error +
                            ": the error against a reference run needs --reference KEY=V (its settings)");
  } else if (error_name != "energy_drift" && error_name != "value") {
    std::vector<std::string> known{"reference", "energy_drift", "value"};
    for (const auto& m : a.verify.empty() ? std::vector<std::string>{} : verify_metric_names(a.verify))
      known.push_back("verify." + m);
    throw sdk::InputError("command line: --error " + a.error + ": " + core::unknown_name("error measure", a.error, known));
  }
  for (const auto& s : a.sets)
    for (const auto& vary : varies)
      if (s.rfind(vary.key + "=", 0) == 0)
        sdk::log::warn("--set " + s + " is overridden by --vary " + vary.key + " in every run");
  const std::string command_line = command_line_text(a);
  const fs::path out_dir =
      a.out.empty() ? fs::path("output") / (fs::path(a.scenario).stem().string() + "-sweep") : fs::path(a.out);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = a.threads >= 0 ? a.threads : std::max(1, static_cast<int>(cores) / a.jobs);

  core::Registry registry;
  core::PluginLoader loader(registry);

  const std::size_t n = grid_size(varies);
  auto run_dir = [&](std::size_t k) { return out_dir / run_name(k, n); };
  const fs::path ref_dir = out_dir / "run_ref";

  // The overrides of grid point k (or, k = n, of the reference): the sweep's --set list, then
  // the varied keys (so they win), then what the sweep itself needs.
  auto overrides_of = [&](std::size_t k, const std::vector<std::string>& extra) {
    std::vector<std::string> o = a.sets;
    if (k < n) {
      const auto idx = grid_point(varies, k);
      for (std::size_t j = 0; j < varies.size(); ++j) o.push_back(varies[j].key + "=" + varies[j].values[idx[j]]);
    } else {
      for (const auto& r : reference) o.push_back(r.key + "=" + r.value);
    }
    o.insert(o.end(), extra.begin(), extra.end());
    return o;
  };

  // 2. Does the scenario (with the first grid point) run the pass? If not, the sweep adds it.
  std::vector<std::string> extra;
  if (!v.from_verify()) {
    try {
      const core::Scenario s0 = core::load_scenario(a.scenario, core::ScenarioOptions{overrides_of(0, {})}, loader);
      if (!has_pass(s0, v.pass)) {
        if (!loader.ensure("analysis", v.pass))
          throw sdk::InputError("command line: --value " + v.text() + ": " +
                                core::unknown_name("analysis pass", v.pass, loader.known_names("analysis"),
                                                   "no analysis passes found on the plugin path"));
        extra.push_back("analysis." + v.pass + ".at=end");
      }
    } catch (const core::ScenarioError&) {
      // Reported below with the problems of every other variant.
    }
  }

  // 3. Every variant as its run will load it, the reference last; every problem reported
  //    before anything runs.
  std::vector<Variant> variants(n + (reference.empty() ? 0 : 1));
  std::optional<core::Scenario> first;
  VariantProblems problems(a.scenario);
  for (std::size_t k = 0; k < variants.size(); ++k) {
    Variant& var = variants[k];
    std::vector<std::string> own = extra;
    own.push_back("output.directory=" + yaml_quoted((k < n ? run_dir(k) : ref_dir).string()));
    own.push_back("run.threads=" + std::to_string(threads));
    var.overrides = overrides_of(k, extra);
    if (k < n) {
      const auto idx = grid_point(varies, k);
      for (std::size_t j = 0; j < varies.size(); ++j) var.texts.push_back(varies[j].values[idx[j]]);
    }
    try {
      // Resolved as the run will be (initial_conditions.hpp), so values in t_grav are final.
      core::Scenario s =
          core::resolve_bodies(core::load_scenario(a.scenario, core::ScenarioOptions{overrides_of(k, own)}, loader), loader);
      const YAML::Node root = YAML::Load(s.resolved_yaml);
      for (const auto& vary : varies) {
        const auto node = node_at(root, split(vary.key, '.'), 0);
        double x = kNaN;
        if (node && node->IsScalar())
          if (const auto number = core::parse_plain_number(node->Scalar())) x = *number;
        var.xs.push_back(x);
        var.resolved.push_back(node ? std::optional<std::string>(YAML::Dump(*node)) : std::nullopt);
      }
      if (k == n) {
        // The reference's settings as shown: its own value, or the scenario's resolved one.
        for (const auto& vary : varies) {
          const auto it = std::find_if(reference.begin(), reference.end(),
                                       [&](const ReferenceSetting& r) { return r.key == vary.key; });
          const std::size_t j = var.texts.size();
          var.texts.push_back(it != reference.end() ? it->value
                              : var.resolved[j]     ? *var.resolved[j]
                                                    : std::string("(scenario)"));
        }
      }
      var.scene_units = s.scene_units;
      var.loaded = true;
      if (!first) first = std::move(s);
    } catch (const core::ScenarioError& e) {
      problems.add(e);
    }
  }
  problems.throw_if_any();
  if (!v.from_verify()) check_value_name(*first, v, registry);

  std::vector<XAxis> axes;
  for (std::size_t j = 0; j < varies.size(); ++j) {
    std::vector<AxisPoint> points;
    for (std::size_t k = 0; k < n; ++k) points.push_back({&variants[k].texts[j], variants[k].xs[j], &variants[k].scene_units});
    axes.push_back(choose_axis(points, varies[j].key, *first, registry));
    // Only the first key is an axis (of the crossing and of sweep.png).
    if (j == 0 && axes.back().by_index && !a.quiet)
      sdk::log::warn("sweep: " + varies[j].key + " is not a number in every variant: the runs are placed by index");
  }

  // The reference: a grid point with the same resolved settings, else a run of its own.
  std::optional<std::size_t> reference_point;
  if (!reference.empty())
    for (std::size_t k = 0; k < n && !reference_point; ++k)
      if (variants[k].resolved == variants[n].resolved) reference_point = k;
  const bool extra_reference = !reference.empty() && !reference_point;

  // 4. The runs. Their argv carries the sweep's overrides but not the folder or threads, which
  //    travel as the run command's own --out and --threads. An extra reference run goes first:
  //    it is usually the dearest.
  fs::create_directories(out_dir);
  Sweep s;
  s.scenario = a.scenario;
  s.command_line = command_line;
  s.out_dir = out_dir;
  s.varies = varies;
  s.axes = axes;
  s.value = v;
  s.verify_problem = a.verify;
  if (!a.verify.empty()) s.verify_shown = verify_metric_names(a.verify);
  s.reference = reference;
  s.error_name = error_name;
  s.cost_name = a.cost == "wall" ? "wall_s" : "cpu_s";
  s.threshold = a.threshold;
  s.runs.resize(n + (extra_reference ? 1 : 0));
  std::vector<std::size_t> order;
  if (extra_reference) order.push_back(n);
  for (std::size_t k = 0; k < s.runs.size(); ++k) {
    Run& r = s.runs[k];
    const Variant& var = variants[k];
    r.index = k;
    r.extra = k == n;
    r.is_reference = r.extra || (reference_point && *reference_point == k);
    r.name = r.extra ? "run_ref" : run_name(k, n);
    r.texts = var.texts;
    r.xs = var.xs;
    r.dir = r.extra ? ref_dir : run_dir(k);
    r.log = out_dir / (r.name + ".log");
    if (!r.extra) {
      const auto idx = grid_point(varies, k);
      r.x = axes.front().by_index ? static_cast<double>(idx.front()) : var.xs.front();
      order.push_back(k);
    }
    r.argv = run_argv(a, var.overrides, r.dir, threads);
    r.record = out_dir / (r.name + ".pieces.json");
  }
  if (reference_point) s.reference_run = &s.runs[*reference_point];
  if (extra_reference) s.reference_run = &s.runs[n];

  OutcomeOptions outcome{v, a.verify, &loader, kBoundMassExtras};
  std::vector<fs::path> stale{"manifest.json", "diagnostics.csv"};
  if (!v.from_verify()) stale.push_back(fs::path("analysis") / (v.pass + ".json"));
  ProgressBar bar(!a.quiet, s.runs.size());
  bool any_failed = false;
  // SIGINT, SIGTERM, SIGHUP: passed on to the running runs, which end at a step with a
  // checkpoint; no new run starts, and the tables below say what finished (interrupt.hpp).
  core::install_stop_handlers();
  run_all(s.runs, order, a.jobs, stale, bar, [&](Run& r, std::size_t finished) {
    if (r.exit_code >= 0) read_outcome(r, outcome);
    any_failed = any_failed || !r.ok;
    std::string head = "[" + std::to_string(finished) + "/" + std::to_string(s.runs.size()) + "] ";
    if (r.extra) head += "reference run (";
    for (std::size_t j = 0; j < varies.size(); ++j) head += (j ? ", " : "") + varies[j].key + " = " + r.texts[j];
    head += r.extra ? "): " : ": ";
    std::string what = r.ok ? v.value + " = " + value_text(r.value, r.value_unit) : r.status;
    what += " (" + seconds_text(std::isfinite(r.wall_s) ? r.wall_s : 0.0);
    if (std::isfinite(r.cpu_s)) what += ", CPU " + seconds_text(r.cpu_s);
    what += ")";
    bar.line(head + what);
  }, a.resume);

  // 5. Errors, costs and the Pareto front.
  const Run* ref = s.reference_run;
  for (auto& r : s.runs) {
    if (r.ok && ref && ref->ok) r.reference_error = std::abs(r.value - ref->value);
    if (r.is_reference && r.ok) r.reference_error = 0.0;
    r.cost = s.cost_name == "wall_s" ? r.wall_s : r.cpu_s;
    if (!r.ok) continue;
    if (error_name == "reference_error") r.error = r.reference_error;
    else if (error_name == "energy_drift") r.error = r.energy_drift;
    else if (error_name == "value") r.error = r.value;
    else
      for (const auto& [name, value] : r.verify)
        if ("verify." + name == error_name) r.error = value;
    for (const auto& [name, value] : r.verify)
      if (std::find(s.verify_metrics.begin(), s.verify_metrics.end(), name) == s.verify_metrics.end())
        s.verify_metrics.push_back(name);
    for (const auto& [name, value] : r.extras)
      if (std::find(s.extras.begin(), s.extras.end(), name) == s.extras.end()) s.extras.push_back(name);
    if (s.value_unit.empty()) s.value_unit = r.value_unit;
  }
  {
    std::vector<CostError> points;
    std::vector<Run*> rated;
    for (auto& r : s.runs)
      if (!r.is_reference && r.ok) {
        points.push_back({r.cost, r.error});
        rated.push_back(&r);
      }
    const std::vector<bool> optimal = pareto_optimal(points);
    for (std::size_t i = 0; i < rated.size(); ++i) rated[i]->pareto = optimal[i];
  }
  const auto front = pareto_runs(s);
  std::string front_text = "Pareto-optimal (" + std::string(s.cost_name == "wall_s" ? "wall" : "CPU") +
                           " time against " + error_label(s) + "): ";
  if (front.empty()) front_text += "none (no run gave both a cost and an error)";
  for (std::size_t i = 0; i < front.size(); ++i)
    front_text += (i ? "; " : "") + front[i]->name + " (" + settings_text(s, *front[i]) + ", " +
                  seconds_text(front[i]->cost) + ", error " + fmt("%.3g", front[i]->error) + ")";

  // 6. The crossing (one key), tables first (the plots may fail for want of matplotlib).
  if (s.single_key()) {
    s.crossing = find_crossing(s.runs, a.threshold);
    s.sentence = crossing_sentence(s.crossing, v.text(), a.threshold, varies.front().key, axes.front(), n);
  } else {
    s.sentence = std::to_string(n) + " runs over the grid of ";
    for (std::size_t j = 0; j < varies.size(); ++j)
      s.sentence += (j ? " × " : "") + varies[j].key + " (" + std::to_string(varies[j].values.size()) + " values)";
    s.sentence += "; " + front_text;
  }
  io::write_text_atomic(out_dir / "sweep.csv", csv_text(s));
  io::write_text_atomic(out_dir / "sweep.md", markdown_text(s));
  const json j = sweep_json(s);
  io::write_text_atomic(out_dir / "sweep.json", j.dump(2) + "\n");
  std::string wrote = "wrote " + (out_dir / "sweep.csv").string() + ", sweep.md, sweep.json";
  if (!a.no_plot) {
    try {
      write_value_plot(out_dir / "sweep.png", s);
      wrote += ", sweep.png";
    } catch (const sdk::RuntimeError& e) {
      sdk::log::warn(std::string("no plot: ") + e.what());
    }
    try {
      write_pareto_plot(out_dir / "pareto.png", s);
      wrote += ", pareto.png";
    } catch (const sdk::RuntimeError& e) {
      sdk::log::warn(std::string("no Pareto plot: ") + e.what());
    }
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << s.sentence << "\n";
    if (s.single_key()) std::cout << front_text << "\n";
    std::cout << wrote << "\n";
    const auto failed = std::count_if(s.runs.begin(), s.runs.end(), [](const Run& r) { return !r.ok; });
    if (failed)
      std::cout << failed << " of " << s.runs.size() << " runs failed: see sweep.md and the runs' logs\n";
  }
  if (const int sig = core::stop_signal(); sig != 0) {
    sdk::log::warn("sweep interrupted by " + core::signal_name(sig) + ": the tables hold the runs that finished");
    return 128 + sig;
  }
  return any_failed ? kRuntimeFailure : kOk;
}

}  // namespace

Subcommand add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a scenario over a grid of settings: a value, its cost (wall, CPU, memory) and its errors per run, the "
      "Pareto-optimal settings, and for one key the value's threshold crossing");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--vary", args->varies,
                  "KEY=V1,V2,...: a key to vary and its values, each passed as --set KEY=V (units allowed: "
                  "impact.speed=6km/s,9km/s,12km/s); repeat for a grid of every combination")
      ->required()
      ->allow_extra_args(false);
  cmd->add_option("--reference", args->references,
                  "KEY=V[,KEY2=V2]: the settings of the reference run, whose value the others' errors are measured "
                  "against (varied keys only; the others keep the scenario's values); run too unless a grid point")
      ->allow_extra_args(false);
  cmd->add_option("--value", args->value,
                  "PASS.VALUE: the analysis value to tabulate, from the last record of the pass (default " +
                      std::string(kDefaultValue) + "), or verify.METRIC with --verify (default: its main error)");
  cmd->add_option("--verify", args->verify,
                  "PROBLEM: run `ejecta verify PROBLEM` on each run and tabulate its metrics (" +
                      core::join(verification::verification_problem_names()) + ")");
  cmd->add_option("--error", args->error,
                  "The Pareto plot's error: reference (|value - reference|; the default with --reference), "
                  "verify.METRIC (the default with --verify), energy_drift (else), or value");
  cmd->add_option("--cost", args->cost, "The Pareto plot's cost: cpu (CPU time of each run, default) or wall");
  cmd->add_option("--threshold", args->threshold, "The level whose crossing is interpolated (one key; default 0.5)");
  cmd->add_option("--out", args->out, "Output folder: DIR/run_NN/ and DIR/run_NN.log for each run, "
                                      "DIR/sweep.{csv,md,json,png} and pareto.png (default: output/<scenario name>-sweep)");
  cmd->add_option("--set", args->sets, "Override a scenario key in every run: --set run.end_time=2 t_grav (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--threads", args->threads, "OpenMP threads per run; 0: all cores (default: cores / jobs)")
      ->check(CLI::Range(0, core::kMaxThreads));
  cmd->add_option("--jobs", args->jobs, "Runs at the same time (default 1)")->check(whole_number_from(1));
  cmd->add_flag("--no-plot", args->no_plot, "Do not draw sweep.png and pareto.png");
  cmd->add_flag("--quiet", args->quiet, "No progress bar or lines");
  cmd->add_flag("--json", args->json, "Print sweep.json at the end");
  cmd->add_flag("--resume", args->resume,
                "Continue an earlier sweep into the same --out: a run that finished with the same settings is read, "
                "not run again; an interrupted one (a signal, or the sweep killed) continues from the last checkpoint "
                "in its folder (run.checkpoint_every, or the one a signal writes); its cost adds up the pieces");
  return {cmd, [args]() -> int { return run_sweep(*args); }};
}

}  // namespace ejecta::cli
