// `ejecta sweep SCENARIO --vary KEY=V1,V2,... [--value PASS.VALUE] [--threshold X] [--out DIR]
//  [--set K=V ...] [--threads N] [--jobs J] [--no-plot] [--quiet] [--json]`
//
// Runs one scenario once per value of one key and tabulates a value an analysis pass reports
// at the end of each run: by default bound-mass.bound_fraction against impact.speed, and the
// interpolated key value at which it crosses 0.5 (catastrophic disruption).
//
// Each value is passed verbatim as `--set KEY=VALUE` (so "13 km/s" and "3 t_grav" work) to a run
// of this same binary, a child process (`ejecta run SCENARIO --out DIR/run_NN --set ... --threads
// T --quiet`, started with posix_spawn: no shell, so no quoting), at most --jobs at a time, each
// with its console output in DIR/run_NN.log. Children rather than in-process runs: the core's
// logger cannot drop a file sink again (see compare-placers), OpenMP's thread count is
// process-wide, and a run that crashes takes only itself down.
//
// Before anything runs, every variant is loaded with the core's scenario loader (with the same
// overrides its run gets), so a bad key or value is reported with the loader's located error
// and nothing is written. A scenario without an `analysis.PASS` section gets
// `analysis.PASS.at=end`. The x axis is the key's SI value in each variant's resolved scenario;
// keys whose values are not numbers (a placer name) are placed by run index.
//
// From each finished run: the LAST record's VALUE in DIR/run_NN/analysis/PASS.json
// (core/src/io/analysis_output.cpp) and `steps` and `timings_s` from DIR/run_NN/manifest.json;
// wall_s is the run's process wall time as the sweep measured it (the manifest's phases do not
// add up to it: they leave out start-up and overlap). Writes DIR/sweep.csv, sweep.md, sweep.json
// and sweep.png (--no-plot skips it, a missing matplotlib only warns), tables first.
//
// The crossing: runs sorted by x, the first adjacent pair whose values lie on either side of the
// threshold (>= on one side, < on the other), linearly interpolated.
//
// Exit codes: 0 ok; 1 a run failed (the others still run and are reported); 2 bad input
// (reported before anything runs or is written).
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/core/plot.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/analysis.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/log.hpp"
#include "ejecta/sdk/units.hpp"

extern char** environ;

namespace ejecta::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // sweep.json keeps the order its keys are written in

constexpr int kOk = 0, kRuntimeFailure = 1;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kDefaultValue = "bound-mass.bound_fraction";
// Values of the bound-mass pass tabulated beside the chosen one when its records have them.
const std::vector<std::string> kBoundMassExtras{"bound_fraction_of_target", "bound_mass"};

struct Args {
  std::string scenario, out, value = kDefaultValue;
  std::vector<std::string> varies, sets;
  double threshold = 0.5;
  int threads = -1, jobs = 1;
  bool no_plot = false, quiet = false, json = false;
};

// ---- small text helpers ---------------------------------------------------------------------

std::string fmt(const char* format, double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string seconds_text(double s) { return s < 10 ? fmt("%.1f s", s) : fmt("%.0f s", s); }

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

// The command line as typed, with the program named `ejecta` (no machine-specific path).
std::string command_line_text(const Args& a) {
  if (std::string typed = typed_command_line(); !typed.empty()) return typed;
  std::string line = "ejecta";
  // No /proc: rebuild it from the parsed options.
  line += " sweep " + shell_word(a.scenario);
  for (const auto& v : a.varies) line += " --vary " + shell_word(v);
  line += " --value " + shell_word(a.value) + " --threshold " + core::format_real(a.threshold);
  if (!a.out.empty()) line += " --out " + shell_word(a.out);
  for (const auto& s : a.sets) line += " --set " + shell_word(s);
  if (a.threads >= 0) line += " --threads " + std::to_string(a.threads);
  line += " --jobs " + std::to_string(a.jobs);
  if (a.no_plot) line += " --no-plot";
  if (a.quiet) line += " --quiet";
  if (a.json) line += " --json";
  return line;
}

// ---- the command line's own values ----------------------------------------------------------

struct Vary {
  std::string key;
  std::vector<std::string> values;  // as written, trimmed
};

// "impact.speed=6km/s, 9 km/s,12km/s" -> key and values. Commas inside [...] or {...} do not
// separate values, so a vector value ("[0, 0, 1 km/s]") stays one value.
Vary parse_vary(const std::string& text) {
  const std::string hint = " (write --vary KEY=V1,V2,..., such as --vary impact.speed=6km/s,9km/s,12km/s)";
  const auto eq = text.find('=');
  if (eq == std::string::npos || trim(text.substr(0, eq)).empty())
    throw sdk::InputError("command line: --vary " + text + ": expected KEY=V1,V2,..." + hint);
  Vary v{trim(text.substr(0, eq)), {}};
  std::string current;
  int depth = 0;
  auto flush = [&] {
    const std::string value = trim(current);
    if (value.empty())
      throw sdk::InputError("command line: --vary " + text + ": an empty value in the list" + hint);
    v.values.push_back(value);
    current.clear();
  };
  for (char c : text.substr(eq + 1)) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') depth = std::max(0, depth - 1);
    if (c == ',' && depth == 0)
      flush();
    else
      current += c;
  }
  flush();
  return v;
}

struct ValueName {
  std::string pass, value;
};

ValueName parse_value_name(const std::string& text) {
  const auto dot = text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == text.size())
    throw sdk::InputError("command line: --value " + text +
                          ": expected PASS.VALUE, an analysis pass and a value it reports, such as " + kDefaultValue);
  return {text.substr(0, dot), text.substr(dot + 1)};
}

// ---- the variants, loaded before anything runs ----------------------------------------------

struct Variant {
  std::string text;                     // the value as written in --vary ("12 km/s")
  std::vector<std::string> overrides;   // the --set list its run gets
  double x_si = kNaN;                   // the key in the resolved scenario (NaN: not a number)
  sdk::UnitTable scene_units;           // t_grav etc. of this variant, for its written unit
};

// The scalar at a dotted path of a resolved scenario, as a number; nullopt if it is missing or
// not a number (a name, a vector).
std::optional<double> resolved_number(const std::string& resolved_yaml, const std::string& key) {
  YAML::Node node = YAML::Load(resolved_yaml);
  for (const auto& part : split(key, '.')) {
    if (!node.IsMap()) return std::nullopt;
    node = node[part];
    if (!node.IsDefined()) return std::nullopt;
  }
  if (!node.IsScalar()) return std::nullopt;
  return core::parse_plain_number(node.Scalar());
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

// The overrides of variant k: the sweep's --set list, then the varied key (so it wins), then
// what the sweep itself needs (the analysis pass, the run's folder and threads).
std::vector<std::string> variant_overrides(const Args& a, const Vary& vary, std::size_t k,
                                           const std::vector<std::string>& extra) {
  std::vector<std::string> o = a.sets;
  o.push_back(vary.key + "=" + vary.values[k]);
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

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

// ---- the x axis -----------------------------------------------------------------------------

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
  return trim(end);
}

// How the key's values are shown: in the unit the user wrote when every value has the same one
// (with the same SI factor in every variant: "t_grav" changes with the target's density), else
// in SI with the unit of the dimension.
struct XAxis {
  bool by_index = false;  // the key's values are not numbers: runs are placed by index
  std::string unit;       // shown unit ("km/s"); "" for a plain number
  double factor = 1.0;    // SI per shown unit
  std::string si_unit;    // the key's SI unit ("m s^-1"); "" when unknown or dimensionless
  double shown(double si) const { return si / factor; }
  std::string number(double si) const { return fmt("%.4g", shown(si)); }
  std::string text(double si) const { return number(si) + (unit.empty() ? "" : " " + unit); }
  std::string label(const std::string& key) const {
    if (by_index) return key + " (run index)";
    return unit.empty() ? key : key + " [" + unit + "]";
  }
};

XAxis choose_axis(const std::vector<Variant>& variants, const std::string& key, const core::Scenario& first,
                  const core::Registry& registry) {
  XAxis axis;
  if (std::any_of(variants.begin(), variants.end(), [](const Variant& v) { return std::isnan(v.x_si); })) {
    axis.by_index = true;
    return axis;
  }
  // The SI unit: from a value written with units, else from the key's declaration.
  for (const auto& v : variants) {
    const auto unit = written_unit(v.text);
    if (!unit || unit->empty()) continue;
    try {
      const sdk::Dimension d = sdk::parse_quantity(v.text, &v.scene_units).dimension;
      if (!d.dimensionless()) axis.si_unit = d.si_unit();
    } catch (const sdk::InputError&) {
      // The loader accepted it, so this cannot fail; an unlabelled axis is the fallback anyway.
    }
    break;
  }
  if (axis.si_unit.empty()) axis.si_unit = key_si_unit(key, first, registry);
  axis.unit = axis.si_unit;

  const auto common = written_unit(variants.front().text);
  if (!common || common->empty()) return axis;
  std::optional<double> factor;
  for (const auto& v : variants) {
    const auto unit = written_unit(v.text);
    if (!unit || *unit != *common) return axis;
    double f = 0;
    try {
      f = sdk::parse_unit(*unit, &v.scene_units).value;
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

// ---- the runs -------------------------------------------------------------------------------

struct Run {
  std::size_t index = 0;
  std::string name;  // run_NN
  std::string text;  // the key's value as written in --vary
  fs::path dir, log;
  std::string status = "not run";
  bool ok = false;
  int exit_code = -1;
  double x = kNaN;       // SI value of the key, or the run index when the axis is by index
  double value = kNaN;
  double wall_s = kNaN;  // the process's wall time
  std::int64_t steps = -1;
  json timings = nullptr;
  std::map<std::string, double> extras;  // bound_fraction_of_target, bound_mass
  std::string value_unit;                // from PASS.json's units
};

// The binary this process runs, so that each run is exactly this build.
fs::path self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("/proc/self/exe") : p;
}

// Starts `argv` (argv[0] is the program) with stdin from /dev/null and stdout and stderr into
// `log`. Throws sdk::RuntimeError when the process cannot be started.
pid_t spawn_run(const fs::path& exe, const std::vector<std::string>& argv, const fs::path& log) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log_path = log.string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw sdk::RuntimeError("cannot start " + exe.string() + " (log " + log_path + "): " + std::strerror(rc));
  return pid;
}

// Why a failed run stopped, from its log: the first error line (a run's "[error] run failed:
// ...", or the first of the loader's located "file:line:col: error: ..." lines, which end with a
// count), else the last line.
std::string failure_reason(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  std::string line, last, first_error;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (t.empty()) continue;
    last = t;
    if (first_error.empty() && (t.rfind("[error]", 0) == 0 || t.find("error: ") != std::string::npos)) first_error = t;
  }
  std::string why = first_error.empty() ? last : first_error;
  if (why.size() > 300) why = why.substr(0, 297) + "...";
  return why;
}

std::optional<json> read_json(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  json j = json::parse(ss.str(), nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

// steps and timings from the manifest (a failed run writes one too), then VALUE of the last
// record of PASS.json. Sets status and ok.
void read_outcome(Run& r, const ValueName& v) {
  if (const auto m = read_json(r.dir / "manifest.json"); m && m->is_object()) {
    if (m->contains("steps") && (*m)["steps"].is_number_integer()) r.steps = (*m)["steps"].get<std::int64_t>();
    if (m->contains("timings_s")) r.timings = (*m)["timings_s"];
  }
  if (r.exit_code != 0) {
    const std::string why = failure_reason(r.log);
    r.status = (r.exit_code > 128 ? "failed: killed by signal " + std::to_string(r.exit_code - 128)
                                  : "failed: exit " + std::to_string(r.exit_code)) +
               (why.empty() ? "" : ": " + why) + " (log " + r.log.string() + ")";
    return;
  }
  const fs::path file = r.dir / "analysis" / (v.pass + ".json");
  const auto doc = read_json(file);
  if (!doc || !doc->is_object() || !doc->contains("records") || !(*doc)["records"].is_array() ||
      (*doc)["records"].empty()) {
    r.status = "failed: no record of analysis pass '" + v.pass + "' in " + file.string() +
               (doc ? "" : " (missing or not JSON)") + " (log " + r.log.string() + ")";
    return;
  }
  const json& last = (*doc)["records"].back();
  if (!last.is_object() || !last.contains(v.value)) {
    std::vector<std::string> names;
    if (last.is_object())
      for (const auto& [k, val] : last.items())
        if (val.is_number() || val.is_null()) names.push_back(k);
    r.status = "failed: the last record in " + file.string() + " has no value '" + v.value + "' (it has: " +
               core::join(names) + ")";
    return;
  }
  if (!last[v.value].is_number()) {
    r.status = "failed: " + v.pass + "." + v.value + " is null (not a finite number) in the last record of " +
               file.string();
    return;
  }
  r.value = last[v.value].get<double>();
  if (doc->contains("units") && (*doc)["units"].is_object() && (*doc)["units"].contains(v.value) &&
      (*doc)["units"][v.value].is_string())
    r.value_unit = (*doc)["units"][v.value].get<std::string>();
  if (v.pass == "bound-mass")
    for (const auto& extra : kBoundMassExtras)
      if (extra != v.value && last.contains(extra) && last[extra].is_number()) r.extras[extra] = last[extra].get<double>();
  r.ok = true;
  r.status = "ok";
}

std::string value_text(double value, const std::string& unit) {
  return fmt("%.4g", value) + (unit.empty() || unit == "1" ? "" : " " + unit);
}

// Runs every variant as a child process, at most `jobs` at a time, reading each one's outcome
// as it finishes; `done(run, finished_count)` reports it.
void run_all(std::vector<Run>& runs, const std::vector<std::vector<std::string>>& argvs, int jobs, const ValueName& v,
             const std::function<void(const Run&, std::size_t)>& done) {
  const fs::path exe = self_exe();
  struct Running {
    pid_t pid;
    std::size_t run;
    std::chrono::steady_clock::time_point start;
  };
  std::vector<Running> running;
  std::size_t next = 0, finished = 0;
  auto finish = [&](Run& r) {
    read_outcome(r, v);
    done(r, ++finished);
  };
  while (next < runs.size() || !running.empty()) {
    while (static_cast<int>(running.size()) < jobs && next < runs.size()) {
      Run& r = runs[next];
      // Files of an earlier sweep into the same folder must not pass for this run's results.
      std::error_code ec;
      fs::remove(r.dir / "manifest.json", ec);
      fs::remove(r.dir / "analysis" / (v.pass + ".json"), ec);
      try {
        running.push_back({spawn_run(exe, argvs[next], r.log), next, std::chrono::steady_clock::now()});
      } catch (const sdk::RuntimeError& e) {
        r.status = std::string("failed: ") + e.what();
        done(r, ++finished);
      }
      ++next;
    }
    if (running.empty()) continue;
    int status = 0;
    // Any child: the runs are this process's only children while the sweep waits.
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw sdk::RuntimeError(std::string("waiting for the runs: ") + std::strerror(errno));
    }
    const auto it = std::find_if(running.begin(), running.end(), [&](const Running& c) { return c.pid == pid; });
    if (it == running.end()) continue;
    Run& r = runs[it->run];
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    running.erase(it);
    finish(r);
  }
}

// ---- the crossing ---------------------------------------------------------------------------

struct Crossing {
  bool found = false, falling = false;
  double x = kNaN, x_lo = kNaN, x_hi = kNaN;
  const Run* lo = nullptr;
  const Run* hi = nullptr;
  std::size_t measured = 0;
  bool all_above = false;  // no crossing: every measured value >= threshold
  double x_min = kNaN, x_max = kNaN;
};

Crossing find_crossing(const std::vector<Run>& runs, double threshold) {
  std::vector<const Run*> ok;
  for (const auto& r : runs)
    if (r.ok && std::isfinite(r.value) && std::isfinite(r.x)) ok.push_back(&r);
  std::stable_sort(ok.begin(), ok.end(), [](const Run* a, const Run* b) { return a->x < b->x; });
  Crossing c;
  c.measured = ok.size();
  if (ok.empty()) return c;
  c.x_min = ok.front()->x;
  c.x_max = ok.back()->x;
  c.all_above = std::all_of(ok.begin(), ok.end(), [&](const Run* r) { return r->value >= threshold; });
  for (std::size_t i = 0; i + 1 < ok.size(); ++i) {
    const Run& a = *ok[i];
    const Run& b = *ok[i + 1];
    if ((a.value >= threshold) == (b.value >= threshold)) continue;
    c.found = true;
    c.falling = a.value >= threshold;
    c.lo = &a;
    c.hi = &b;
    c.x_lo = a.x;
    c.x_hi = b.x;
    c.x = a.x + (threshold - a.value) * (b.x - a.x) / (b.value - a.value);
    break;
  }
  return c;
}

std::string crossing_sentence(const Crossing& c, const std::string& value, double threshold, const std::string& key,
                              const XAxis& axis, std::size_t runs) {
  const std::string thr = fmt("%.4g", threshold);
  if (c.measured < 2)
    return value + ": too few runs measured for a crossing of " + thr + " (" + std::to_string(c.measured) + " of " +
           std::to_string(runs) + ")";
  if (axis.by_index) {
    if (!c.found)
      return value + " stays " + (c.all_above ? "above " : "below ") + thr + " over all " +
             std::to_string(c.measured) + " measured runs of " + key;
    return value + " crosses " + thr + " between " + c.lo->name + " (" + key + " = " + c.lo->text + ") and " +
           c.hi->name + " (" + key + " = " + c.hi->text + "), " +
           (c.falling ? "from above to below" : "from below to above") + "; " + key +
           " is not a number, so the runs are placed by index (crossing at index " + fmt("%.4g", c.x) + ")";
  }
  if (!c.found)
    return value + " stays " + (c.all_above ? "above " : "below ") + thr + " over " + key + " = " +
           axis.number(c.x_min) + " to " + axis.text(c.x_max);
  return value + " crosses " + thr + " at " + key + " = " + axis.text(c.x) + " (between " + axis.number(c.x_lo) +
         " and " + axis.text(c.x_hi) + "), " + (c.falling ? "from above to below" : "from below to above");
}

// ---- the outputs ----------------------------------------------------------------------------

struct Table {
  std::string key, value_column, value_unit, si_unit;
  std::vector<std::string> extras;  // extra value columns present in some run
};

Table table_of(const std::vector<Run>& runs, const std::string& key, const ValueName& v, const XAxis& axis) {
  Table t{key, v.value, "", axis.by_index ? "" : axis.si_unit, {}};
  for (const auto& r : runs) {
    if (t.value_unit.empty() && r.ok) t.value_unit = r.value_unit;
    for (const auto& [name, value] : r.extras)
      if (std::find(t.extras.begin(), t.extras.end(), name) == t.extras.end()) t.extras.push_back(name);
  }
  return t;
}

std::string num(double v) { return std::isfinite(v) ? core::format_real(v) : std::string(); }

std::string csv_text(const std::vector<Run>& runs, const std::vector<Variant>& variants, const Table& t,
                     const XAxis& axis) {
  // Full precision, SI; empty cells where a run gave no value.
  std::ostringstream out;
  out << "run," << csv_cell(t.key) << "," << csv_cell(t.key + "_si") << "," << csv_cell(t.value_column)
      << ",steps,wall_s,status";
  for (const auto& e : t.extras) out << "," << e;
  out << "\n";
  for (const auto& r : runs) {
    out << r.index << "," << csv_cell(variants[r.index].text) << "," << (axis.by_index ? "" : num(r.x)) << ","
        << (r.ok ? num(r.value) : "") << "," << (r.steps >= 0 ? std::to_string(r.steps) : "") << ","
        << fmt("%.3f", r.wall_s) << "," << csv_cell(r.status);
    for (const auto& e : t.extras) out << "," << (r.extras.count(e) ? num(r.extras.at(e)) : "");
    out << "\n";
  }
  return out.str();
}

std::string markdown_text(const std::vector<Run>& runs, const std::vector<Variant>& variants, const Table& t,
                          const XAxis& axis, const std::string& scenario, const std::string& command_line,
                          const std::string& value, const std::string& sentence, const fs::path& out_dir) {
  std::ostringstream md;
  md << "# Sweep: " << scenario << ", `" << t.key << "`\n\n";
  md << "```\n" << command_line << "\n```\n\n";
  md << "`" << value << "`" << (t.value_unit.empty() || t.value_unit == "1" ? "" : " [" + t.value_unit + "]")
     << " at the end of each run, against `" << t.key << "`: " << runs.size() << " runs in " << out_dir.string()
     << "/run_NN/ (console output in run_NN.log).\n\n";
  md << "| run | " << md_cell(t.key) << " | " << md_cell(t.key) << " [" << (t.si_unit.empty() ? "SI" : t.si_unit)
     << "] | " << md_cell(t.value_column) << " |";
  for (const auto& e : t.extras) md << " " << e << " |";
  md << " steps | wall [s] | status |\n|---:|---|---:|---:|";
  for (std::size_t i = 0; i < t.extras.size(); ++i) md << "---:|";
  md << "---:|---:|---|\n";
  for (const auto& r : runs) {
    md << "| " << r.name << " | " << md_cell(variants[r.index].text) << " | "
       << (axis.by_index ? "" : fmt("%.6g", r.x)) << " | " << (r.ok ? fmt("%.6g", r.value) : "") << " |";
    for (const auto& e : t.extras) md << " " << (r.extras.count(e) ? fmt("%.6g", r.extras.at(e)) : "") << " |";
    md << " " << (r.steps >= 0 ? std::to_string(r.steps) : "") << " | " << fmt("%.1f", r.wall_s) << " | "
       << md_cell(r.status) << " |\n";
  }
  md << "\n" << sentence << ".\n";
  if (axis.by_index)
    md << "\nThe values of `" << t.key << "` are not numbers: the crossing and the plot place the runs by index.\n";
  return md.str();
}

json sweep_json(const std::vector<Run>& runs, const std::vector<Variant>& variants, const Table& t, const XAxis& axis,
                const Crossing& c, double threshold, const std::string& scenario, const std::string& command_line,
                const ValueName& v, const std::string& sentence) {
  json j{{"scenario", scenario},
         {"command_line", command_line},
         {"key", t.key},
         {"key_si_unit", t.si_unit},
         {"shown_unit", axis.by_index ? "" : axis.unit},
         {"by_index", axis.by_index},
         {"pass", v.pass},
         {"value", v.value},
         {"value_unit", t.value_unit},
         {"runs", json::array()}};
  for (const auto& r : runs) {
    json e{{"run", r.index},
           {"dir", r.dir.string()},
           {"log", r.log.string()},
           {t.key, variants[r.index].text},
           {t.key + "_si", axis.by_index || !std::isfinite(r.x) ? json(nullptr) : json(r.x)},
           {v.value, r.ok ? json(r.value) : json(nullptr)}};
    for (const auto& ex : t.extras) e[ex] = r.extras.count(ex) ? json(r.extras.at(ex)) : json(nullptr);
    e["steps"] = r.steps >= 0 ? json(r.steps) : json(nullptr);
    e["wall_s"] = std::isfinite(r.wall_s) ? json(r.wall_s) : json(nullptr);
    e["exit_code"] = r.exit_code;
    e["status"] = r.status;
    e["timings_s"] = r.timings;
    j["runs"].push_back(e);
  }
  j["crossing"] = {{"value", c.found ? json(c.x) : json(nullptr)},
                   {"between", c.found ? json::array({c.x_lo, c.x_hi}) : json(nullptr)},
                   {"threshold", threshold},
                   {"direction", c.found ? json(c.falling ? "falling" : "rising") : json(nullptr)},
                   {"text", sentence}};
  return j;
}

// VALUE against the key (markers and line), the threshold dashed, the crossing marked.
void write_plot(const fs::path& png, const std::vector<Run>& runs, const Crossing& c, const XAxis& axis,
                const Table& t, const std::string& value, double threshold, const std::string& scenario) {
  std::vector<const Run*> ok;
  for (const auto& r : runs)
    if (r.ok && std::isfinite(r.x)) ok.push_back(&r);
  std::stable_sort(ok.begin(), ok.end(), [](const Run* a, const Run* b) { return a->x < b->x; });
  if (ok.empty()) throw sdk::RuntimeError("no run gave a value to plot");
  auto shown = [&](double x) { return axis.by_index ? x : axis.shown(x); };
  core::PlotSpec plot;
  plot.title = value + " against " + t.key + ": " + fs::path(scenario).filename().string();
  plot.xlabel = axis.label(t.key);
  plot.ylabel = value + (t.value_unit.empty() || t.value_unit == "1" ? "" : " [" + t.value_unit + "]");
  core::LineSeries data;
  data.label = value;
  data.markers = true;
  for (const Run* r : ok) {
    data.x.push_back(shown(r->x));
    data.y.push_back(r->value);
  }
  core::LineSeries level;
  level.label = "threshold " + fmt("%.4g", threshold);
  level.linestyle = "--";
  level.color = "0.5";
  level.x = {data.x.front(), data.x.back()};
  level.y = {threshold, threshold};
  plot.series = {data, level};
  if (c.found) {
    // A dotted vertical line through the data's range (the write_line_plot marker alone is too
    // small to find), with a marker where it meets the threshold.
    const auto [lo, hi] = std::minmax_element(data.y.begin(), data.y.end());
    core::LineSeries drop;
    drop.label = "crossing at " + (axis.by_index ? "index " + fmt("%.4g", c.x) : axis.text(c.x));
    drop.linestyle = ":";
    drop.color = "tab:red";
    drop.x = {shown(c.x), shown(c.x)};
    drop.y = {std::min(*lo, threshold), std::max(*hi, threshold)};
    core::LineSeries mark;
    mark.markers = true;
    mark.color = "tab:red";
    mark.x = {shown(c.x)};
    mark.y = {threshold};
    plot.series.push_back(drop);
    plot.series.push_back(mark);
  }
  core::write_line_plot(png, plot);
}

// ---- the command ----------------------------------------------------------------------------

// run_00, run_01, ...: zero-padded to the widest index (at least two digits), so that the
// folders list in run order.
std::string run_name(std::size_t k, std::size_t count) {
  const std::size_t width = std::max<std::size_t>(2, std::to_string(count ? count - 1 : 0).size());
  const std::string digits = std::to_string(k);
  return "run_" + std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits;
}

// `ejecta run SCENARIO --out DIR --set ... --threads T --quiet`, argv[0] the binary.
std::vector<std::string> run_argv(const Args& a, const std::vector<std::string>& overrides, const fs::path& dir,
                                  int threads) {
  std::vector<std::string> argv{self_exe().string(), "run", a.scenario, "--out", dir.string()};
  for (const auto& o : overrides) {
    argv.push_back("--set");
    argv.push_back(o);
  }
  argv.insert(argv.end(), {"--threads", std::to_string(threads), "--quiet"});
  return argv;
}

int run_sweep(const Args& a) {
  if (a.varies.size() > 1)
    throw sdk::InputError("command line: --vary given " + std::to_string(a.varies.size()) +
                          " times: a sweep varies one key for now (grids over several keys are not supported "
                          "yet); keep one --vary and fix the others with --set KEY=VALUE");
  if (!std::isfinite(a.threshold)) throw sdk::InputError("command line: --threshold must be a finite number");
  const Vary vary = parse_vary(a.varies.front());
  const ValueName v = parse_value_name(a.value);
  for (const auto& s : a.sets)
    if (s.rfind(vary.key + "=", 0) == 0)
      sdk::log::warn("--set " + s + " is overridden by --vary " + vary.key + " in every run");
  const std::string command_line = command_line_text(a);
  const fs::path out_dir =
      a.out.empty() ? fs::path("output") / (fs::path(a.scenario).stem().string() + "-sweep") : fs::path(a.out);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = a.threads >= 0 ? a.threads : std::max(1, static_cast<int>(cores) / a.jobs);

  core::Registry registry;
  core::PluginLoader loader(registry);

  // 1. Does the scenario (with the first value) run the pass? If not, the sweep adds it.
  const std::size_t n = vary.values.size();
  auto run_dir = [&](std::size_t k) { return out_dir / run_name(k, n); };
  std::vector<std::string> extra;
  try {
    const core::Scenario s0 = core::load_scenario(a.scenario, core::ScenarioOptions{variant_overrides(a, vary, 0, {})}, loader);
    if (!has_pass(s0, v.pass)) {
      if (!loader.ensure("analysis", v.pass))
        throw sdk::InputError("command line: --value " + a.value + ": " +
                              core::unknown_name("analysis pass", v.pass, loader.known_names("analysis"),
                                                 "no analysis passes found on the plugin path"));
      extra.push_back("analysis." + v.pass + ".at=end");
    }
  } catch (const core::ScenarioError&) {
    // Reported below with the problems of every other value.
  }

  // 2. Every variant as its run will load it; every problem reported before anything runs.
  std::vector<Variant> variants;
  std::optional<core::Scenario> first;
  VariantProblems problems(a.scenario);
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<std::string> own = extra;
    own.push_back("output.directory=" + yaml_quoted(run_dir(k).string()));
    own.push_back("run.threads=" + std::to_string(threads));
    Variant var{vary.values[k], variant_overrides(a, vary, k, own), kNaN, {}};
    try {
      core::Scenario s = core::load_scenario(a.scenario, core::ScenarioOptions{var.overrides}, loader);
      if (const auto x = resolved_number(s.resolved_yaml, vary.key)) var.x_si = *x;
      var.scene_units = s.scene_units;
      if (!first) first = std::move(s);
    } catch (const core::ScenarioError& e) {
      problems.add(e);
    }
    variants.push_back(std::move(var));
  }
  problems.throw_if_any();
  check_value_name(*first, v, registry);
  const XAxis axis = choose_axis(variants, vary.key, *first, registry);
  if (axis.by_index && !a.quiet)
    sdk::log::warn("sweep: " + vary.key + " is not a number in every variant: the runs are placed by index");

  // 3. The runs. Their argv carries the sweep's overrides but not the folder or threads, which
  //    travel as the run command's own --out and --threads.
  fs::create_directories(out_dir);
  std::vector<Run> runs(n);
  std::vector<std::vector<std::string>> argvs;
  for (std::size_t k = 0; k < n; ++k) {
    Run& r = runs[k];
    r.index = k;
    r.name = run_name(k, n);
    r.text = variants[k].text;
    r.dir = run_dir(k);
    r.log = out_dir / (r.name + ".log");
    r.x = axis.by_index ? static_cast<double>(k) : variants[k].x_si;
    argvs.push_back(run_argv(a, variant_overrides(a, vary, k, extra), r.dir, threads));
  }
  bool any_failed = false;
  run_all(runs, argvs, a.jobs, v, [&](const Run& r, std::size_t finished) {
    any_failed = any_failed || !r.ok;
    if (a.quiet) return;
    const std::string head = "[" + std::to_string(finished) + "/" + std::to_string(n) + "] " + vary.key + " = " +
                             variants[r.index].text + ": ";
    const std::string what = r.ok ? v.value + " = " + value_text(r.value, r.value_unit) : r.status;
    std::cerr << head << what << " (" << seconds_text(std::isfinite(r.wall_s) ? r.wall_s : 0.0) << ")\n";
  });

  // 4. Tables first (the plot may fail for want of matplotlib).
  const Crossing c = find_crossing(runs, a.threshold);
  const std::string sentence = crossing_sentence(c, a.value, a.threshold, vary.key, axis, n);
  const Table t = table_of(runs, vary.key, v, axis);
  io::write_text_atomic(out_dir / "sweep.csv", csv_text(runs, variants, t, axis));
  io::write_text_atomic(out_dir / "sweep.md",
                        markdown_text(runs, variants, t, axis, a.scenario, command_line, a.value, sentence, out_dir));
  const json j = sweep_json(runs, variants, t, axis, c, a.threshold, a.scenario, command_line, v, sentence);
  io::write_text_atomic(out_dir / "sweep.json", j.dump(2) + "\n");
  std::string wrote = "wrote " + (out_dir / "sweep.csv").string() + ", sweep.md, sweep.json";
  if (!a.no_plot) {
    try {
      write_plot(out_dir / "sweep.png", runs, c, axis, t, a.value, a.threshold, a.scenario);
      wrote += ", sweep.png";
    } catch (const sdk::RuntimeError& e) {
      sdk::log::warn(std::string("no plot: ") + e.what());
    }
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << sentence << "\n" << wrote << "\n";
    const auto failed = std::count_if(runs.begin(), runs.end(), [](const Run& r) { return !r.ok; });
    if (failed) std::cout << failed << " of " << n << " runs failed: see sweep.md and the runs' logs\n";
  }
  return any_failed ? kRuntimeFailure : kOk;
}

}  // namespace

Subcommand add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a scenario over a list of values of one key and tabulate an analysis value, with its threshold crossing");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--vary", args->varies,
                  "KEY=V1,V2,...: the key to vary and its values, each passed as --set KEY=V (units allowed: "
                  "impact.speed=6km/s,9km/s,12km/s)")
      ->required()
      ->allow_extra_args(false);
  cmd->add_option("--value", args->value,
                  "PASS.VALUE: the analysis value to tabulate, from the last record of the pass (default " +
                      std::string(kDefaultValue) + ")");
  cmd->add_option("--threshold", args->threshold, "The level whose crossing is interpolated (default 0.5)");
  cmd->add_option("--out", args->out, "Output folder: DIR/run_NN/ and DIR/run_NN.log for each run, "
                                      "DIR/sweep.{csv,md,json,png} (default: output/<scenario name>-sweep)");
  cmd->add_option("--set", args->sets, "Override a scenario key in every run: --set run.end_time=2 t_grav (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--threads", args->threads, "OpenMP threads per run; 0: all cores (default: cores / jobs)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--jobs", args->jobs, "Runs at the same time (default 1)")->check(CLI::PositiveNumber);
  cmd->add_flag("--no-plot", args->no_plot, "Do not draw sweep.png");
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->add_flag("--json", args->json, "Print sweep.json at the end");
  return {cmd, [args]() -> int { return run_sweep(*args); }};
}

}  // namespace ejecta::cli
