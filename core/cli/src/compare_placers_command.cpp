// `ejecta compare-placers SCENARIO [--out DIR] [--body NAME] [--placers grid,shells,random,hcp]
//  [--gravity-times T] [--threads N] [--set KEY=VALUE ...] [--no-plot]`
//
// Builds one body of a scenario with each node placer in turn, runs it in this process exactly
// as `ejecta run` does (into DIR/<placer>/, so the runs stay for a look), and compares the
// placements (core/tools/include/ejecta/tools/placement_quality.hpp):
//   - on the first snapshot: nearest-neighbour spacing (mean, CV), neighbours within the kernel
//     support, the SPH summation density against the density the body was built with (bias and
//     scatter in the bulk r < 0.7 R and in the outermost smoothing length, and a radial profile);
//   - between the first and the last snapshot (after T gravity times, t_grav = (G rho)^-1/2 of the
//     body): v_rms / v_esc and the drift of the rms radius (settling()).
// Writes DIR/placers.md (the command line and the machine-independent numbers), placers.csv,
// placers.json (everything, for scripts) and placers.png (the radial density-error profiles;
// --no-plot skips it, a missing matplotlib only warns).
//
// The expected density: with SPH hydro integrating the continuity equation the first
// snapshot's Densities are the body's profile density (the simulation starts every node at
// rho(r) and continuity keeps it until the nodes move), so they are used as they are; otherwise
// (summation density, or no hydro) the body's profile density rho(|x - centre|) is evaluated for
// each node (the mean density for a uniform body). Smoothing lengths: the snapshot's
// SmoothingLengths, or h = eta (m / rho)^(1/3) with the kernel's eta when the scene has no hydro.
// The kernel is the scene's hydro kernel (the softening kernel without hydro; the cubic spline for
// Plummer softening).
//
// A scenario with several bodies is cut down to the chosen one (--body, default the most massive):
// the others and a top-level `impact:` section are dropped before loading. Body keys that belong
// to the original placer (and not to the one being tried) are dropped too, so that a body written
// for one placer can be built by another. An impactor whose node count comes from the impact
// block's node-mass match gets, alone, the count that match gives it in the full scenario.
//
// Exit codes: 0 ok; 1 a run failed (the others still run and are reported); 2 bad input (unknown
// placer or body, a scenario error, a box body): reported before anything runs or is written.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "ejecta/core/interrupt.hpp"
#include "ejecta/core/limits.hpp"
#include "table_text.hpp"
#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/logging.hpp"
#include "ejecta/tools/placement_quality.hpp"
#include "ejecta/tools/plot.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/initial_conditions.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/scheduler.hpp"
#include "ejecta/core/simulation.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/kernel.hpp"
#include "ejecta/sdk/log.hpp"
#include "ejecta/sdk/sdk_build.hpp"

namespace ejecta::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
namespace verification = core::verification;

constexpr int kOk = 0, kRuntimeFailure = 1;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The placers this library family ships, in the order a table lists them; others found on the
// plugin path follow alphabetically.
const std::vector<std::string> kPreferredOrder{"grid", "hcp", "shells", "random"};

struct Args {
  std::string scenario, out, body;
  std::vector<std::string> placers, sets;
  double gravity_times = 2.0;
  int threads = -1;
  bool no_plot = false;
};


std::string fmt_int(std::int64_t v) { return std::to_string(v); }

// The command line as typed, with the program named `ejecta` (no machine-specific path).
std::string command_line_text(const Args& a) {
  if (std::string typed = typed_command_line(); !typed.empty()) return typed;
  std::string line = "ejecta";
  // No /proc: rebuild it from the parsed options.
  line += " compare-placers " + shell_word(a.scenario);
  if (!a.out.empty()) line += " --out " + shell_word(a.out);
  if (!a.body.empty()) line += " --body " + shell_word(a.body);
  if (!a.placers.empty()) line += " --placers " + shell_word(core::join(a.placers, ","));
  line += " --gravity-times " + core::format_real(a.gravity_times);
  if (a.threads >= 0) line += " --threads " + std::to_string(a.threads);
  for (const auto& s : a.sets) line += " --set " + shell_word(s);
  if (a.no_plot) line += " --no-plot";
  return line;
}

// The placers to compare: as given (each must exist), or every placer on the plugin path.
std::vector<std::string> choose_placers(const Args& a, core::PluginLoader& loader) {
  std::vector<std::string> names;
  if (a.placers.empty()) {
    std::vector<std::string> known = loader.known_names("placer");
    for (const auto& p : kPreferredOrder)
      if (std::find(known.begin(), known.end(), p) != known.end()) names.push_back(p);
    std::sort(known.begin(), known.end());
    for (const auto& p : known)
      if (std::find(names.begin(), names.end(), p) == names.end()) names.push_back(p);
    if (names.empty()) throw sdk::InputError("compare-placers: no placer components found on the plugin path");
  } else {
    for (const auto& p : a.placers) {
      if (p.empty()) throw sdk::InputError("command line: --placers: an empty placer name (write --placers grid,random)");
      if (std::find(names.begin(), names.end(), p) == names.end()) names.push_back(p);
    }
  }
  // Every placer is checked before anything runs.
  for (const auto& p : names)
    if (!loader.ensure("placer", p))
      throw sdk::InputError("command line: --placers: " +
                            core::unknown_name("placer", p, loader.known_names("placer"),
                                               "no placer components found on the plugin path"));
  return names;
}

// The keys a body may hold with placer `placer`: the core's body keys and the placer's own.
std::set<std::string> body_keys_for(core::PluginLoader& loader, const std::string& placer) {
  std::set<std::string> keys{"placer"};
  for (const auto& sec : core::core_sections())
    if (sec.path == "bodies.NAME")
      for (const auto& s : sec.schema.specs()) keys.insert(s.name);
  if (const core::RegistryEntry* e = loader.registry().find("placer", placer))
    for (const auto& s : e->info.schema.specs()) keys.insert(s.name);
  return keys;
}

// The scenario text that builds `body` alone with `placer`, and whether it differs from the file.
struct VariantText {
  std::string text;
  bool rewritten = false;
};

VariantText variant_text(const std::string& original, const YAML::Node& root, const std::string& body,
                         const std::string& placer, core::PluginLoader& loader) {
  YAML::Node copy = YAML::Clone(root);
  bool changed = false;
  YAML::Node bodies = copy["bodies"];
  if (bodies.IsMap() && bodies.size() > 1) {
    std::vector<std::string> others;
    for (auto it = bodies.begin(); it != bodies.end(); ++it)
      if (it->first.as<std::string>() != body) others.push_back(it->first.as<std::string>());
    for (const auto& o : others) bodies.remove(o);
    changed = true;
  }
  if (copy["impact"].IsDefined()) {
    copy.remove("impact");
    changed = true;
  }
  YAML::Node b = copy["bodies"][body];
  if (b.IsMap()) {
    const std::set<std::string> allowed = body_keys_for(loader, placer);
    std::vector<std::string> drop;
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!allowed.count(it->first.as<std::string>())) drop.push_back(it->first.as<std::string>());
    for (const auto& k : drop) {
      b.remove(k);
      changed = true;
    }
  }
  if (!changed) return {original, false};
  YAML::Emitter em;
  em << copy;
  return {std::string(em.c_str()) + "\n", true};
}

struct Row {
  std::string placer;
  fs::path run_dir;
  std::string status = "ok";  // ok, or why the run failed
  bool measured = false;
  core::PlacementQuality quality;
  core::SettlingMetrics settle;
  bool settled_measured = false;
  bool interrupted = false;  // a signal ended its run: the placement is measured, the settling not
  std::int64_t steps = 0;
  double t_end = 0.0;  // time of the last snapshot [s]
  double wall_seconds = 0.0;
};

struct Context {
  std::string scenario, body, kernel, density_source, h_source, command_line;
  double radius = 0, mean_density = 0, mass = 0, t_grav = 0, gravity_times = 0;
  int threads = 0;
};

// The body's nodes of one snapshot (BodyIDs == index; all nodes when there is no BodyIDs).
struct BodyNodes {
  std::vector<double> x, y, z, vx, vy, vz, m, h, rho;
};

BodyNodes select_body(const verification::Snapshot& s, std::int64_t body) {
  BodyNodes b;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.body.empty() && s.body[i] != body) continue;
    b.x.push_back(s.position[0][i]);
    b.y.push_back(s.position[1][i]);
    b.z.push_back(s.position[2][i]);
    b.vx.push_back(s.velocity[0].empty() ? 0.0 : s.velocity[0][i]);
    b.vy.push_back(s.velocity[1].empty() ? 0.0 : s.velocity[1][i]);
    b.vz.push_back(s.velocity[2].empty() ? 0.0 : s.velocity[2][i]);
    b.m.push_back(s.mass[i]);
    if (!s.smoothing_length.empty()) b.h.push_back(s.smoothing_length[i]);
    if (!s.density.empty()) b.rho.push_back(s.density[i]);
  }
  return b;
}

core::BodyState state_of(const BodyNodes& b) {
  return {sdk::ConstVec3Span(b.x.data(), b.y.data(), b.z.data(), b.x.size()),
          sdk::ConstVec3Span(b.vx.data(), b.vy.data(), b.vz.data(), b.vx.size()), b.m};
}

json stats_json(const core::DensityErrorStats& s) {
  return {{"nodes", s.nodes}, {"bias", s.bias}, {"scatter", s.scatter}, {"min", s.min}, {"max", s.max}};
}

json row_json(const Row& r) {
  json j{{"placer", r.placer}, {"run_dir", r.run_dir.string()}, {"status", r.status},
         {"steps", r.steps},   {"t_end", r.t_end},             {"wall_seconds", r.wall_seconds}};
  if (r.measured) {
    const auto& q = r.quality;
    j["nodes"] = q.nodes;
    j["spacing_mean"] = q.spacing_mean;
    j["spacing_cv"] = q.spacing_cv;
    j["spacing_min"] = q.spacing_min;
    j["spacing_max"] = q.spacing_max;
    j["h_mean"] = q.h_mean;
    j["neighbours"] = {{"mean", q.neighbours_mean}, {"std", q.neighbours_std}, {"min", q.neighbours_min},
                       {"max", q.neighbours_max}};
    j["bulk"] = stats_json(q.bulk);
    j["surface"] = stats_json(q.surface);
    j["all"] = stats_json(q.all);
    json r_lo = json::array(), r_hi = json::array(), n = json::array(), rm = json::array(), e = json::array();
    for (const auto& b : q.profile) {
      r_lo.push_back(b.r_lo);
      r_hi.push_back(b.r_hi);
      n.push_back(b.nodes);
      rm.push_back(b.mean_radius);  // NaN (an empty bin) is written as null
      e.push_back(b.mean_error);
    }
    j["profile"] = {{"r_lo", r_lo}, {"r_hi", r_hi}, {"nodes", n}, {"mean_radius", rm}, {"mean_error", e}};
  }
  const auto& s = r.settle;
  const bool ok = r.settled_measured;
  j["settling"] = {{"v_rms", ok ? s.v_rms : kNaN},
                   {"v_esc", ok ? s.v_esc : kNaN},
                   {"v_rms_over_v_esc", ok ? s.v_rms_over_v_esc : kNaN},
                   {"rms_radius_initial", ok ? s.rms_radius_initial : kNaN},
                   {"rms_radius_final", ok ? s.rms_radius_final : kNaN},
                   {"radius_drift", ok ? s.radius_drift : kNaN},
                   {"r90_drift", ok ? s.r90_drift : kNaN}};
  return j;
}

// The table's cells, shared by stdout, Markdown and CSV.
struct Column {
  std::string title;
  std::function<std::string(const Row&)> cell;
  bool machine_dependent = false;
};

std::vector<Column> columns() {
  auto q = [](auto f) {
    return [f](const Row& r) { return r.measured ? f(r.quality) : std::string(); };
  };
  auto s = [](auto f) {
    return [f](const Row& r) { return r.settled_measured ? f(r.settle) : std::string(); };
  };
  using Q = core::PlacementQuality;
  using S = core::SettlingMetrics;
  return {
      {"placer", [](const Row& r) { return r.placer; }},
      {"nodes", q([](const Q& x) { return fmt_int(x.nodes); })},
      {"spacing mean [m]", q([](const Q& x) { return fmt("%.4g", x.spacing_mean); })},
      {"spacing CV", q([](const Q& x) { return fmt("%.3g", x.spacing_cv); })},
      {"neighbours mean", q([](const Q& x) { return fmt("%.2f", x.neighbours_mean); })},
      {"neighbours min", q([](const Q& x) { return fmt_int(x.neighbours_min); })},
      {"neighbours max", q([](const Q& x) { return fmt_int(x.neighbours_max); })},
      {"bulk bias", q([](const Q& x) { return fmt("%+.3e", x.bulk.bias); })},
      {"bulk scatter", q([](const Q& x) { return fmt("%.3e", x.bulk.scatter); })},
      {"surface bias", q([](const Q& x) { return fmt("%+.3e", x.surface.bias); })},
      {"surface scatter", q([](const Q& x) { return fmt("%.3e", x.surface.scatter); })},
      {"v_rms/v_esc", s([](const S& x) { return fmt("%.3e", x.v_rms_over_v_esc); })},
      {"radius drift", s([](const S& x) { return fmt("%+.3e", x.radius_drift); })},
      {"steps", [](const Row& r) { return fmt_int(r.steps); }},
      {"wall [s]", [](const Row& r) { return fmt("%.2f", r.wall_seconds); }, true},
  };
}

std::string text_table(const std::vector<Row>& rows) {
  const auto cols = columns();
  std::vector<std::size_t> width(cols.size());
  for (std::size_t c = 0; c < cols.size(); ++c) {
    width[c] = cols[c].title.size();
    for (const auto& r : rows) width[c] = std::max(width[c], cols[c].cell(r).size());
  }
  std::ostringstream out;
  for (std::size_t c = 0; c < cols.size(); ++c) {
    out << (c ? "  " : "");
    out << std::string(c ? width[c] - cols[c].title.size() : 0, ' ') << cols[c].title
        << std::string(c ? 0 : width[c] - cols[c].title.size(), ' ');
  }
  out << "\n";
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const std::string v = cols[c].cell(r);
      out << (c ? "  " : "") << std::string(c ? width[c] - v.size() : 0, ' ') << v
          << std::string(c ? 0 : width[c] - v.size(), ' ');
    }
    if (r.status != "ok") out << "  (" << r.status << ")";
    out << "\n";
  }
  return out.str();
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_table(const std::vector<Row>& rows) {
  // Full precision, SI, one header line; empty cells where a value was not measured.
  auto num = [](double v) { return std::isnan(v) ? std::string() : core::format_real(v); };
  std::ostringstream out;
  out << "placer,status,nodes,spacing_mean_m,spacing_cv,neighbours_mean,neighbours_min,neighbours_max,neighbours_std,"
         "h_mean_m,bulk_nodes,bulk_bias,bulk_scatter,surface_nodes,surface_bias,surface_scatter,v_rms_over_v_esc,"
         "radius_drift,r90_drift,steps,t_end_s,wall_s\n";
  for (const auto& r : rows) {
    const auto& q = r.quality;
    const auto& s = r.settle;
    const bool m = r.measured, st = r.settled_measured;
    out << csv_cell(r.placer) << "," << csv_cell(r.status) << "," << (m ? fmt_int(q.nodes) : "") << ","
        << (m ? num(q.spacing_mean) : "") << "," << (m ? num(q.spacing_cv) : "") << ","
        << (m ? num(q.neighbours_mean) : "") << "," << (m ? fmt_int(q.neighbours_min) : "") << ","
        << (m ? fmt_int(q.neighbours_max) : "") << "," << (m ? num(q.neighbours_std) : "") << ","
        << (m ? num(q.h_mean) : "") << "," << (m ? fmt_int(q.bulk.nodes) : "") << "," << (m ? num(q.bulk.bias) : "")
        << "," << (m ? num(q.bulk.scatter) : "") << "," << (m ? fmt_int(q.surface.nodes) : "") << ","
        << (m ? num(q.surface.bias) : "") << "," << (m ? num(q.surface.scatter) : "") << ","
        << (st ? num(s.v_rms_over_v_esc) : "") << "," << (st ? num(s.radius_drift) : "") << ","
        << (st ? num(s.r90_drift) : "") << "," << r.steps << "," << num(r.t_end) << "," << num(r.wall_seconds)
        << "\n";
  }
  return out.str();
}

std::string markdown(const Context& c, const std::vector<Row>& rows) {
  std::ostringstream md;
  md << "# Node placers compared: " << c.scenario << ", body `" << c.body << "`\n\n";
  md << "```\n" << c.command_line << "\n```\n\n";
  md << "Body: radius " << fmt("%.6g", c.radius / 1e3) << " km, mean density " << fmt("%.6g", c.mean_density)
     << " kg/m^3, mass " << fmt("%.6g", c.mass) << " kg; t_grav = (G rho)^-1/2 = " << fmt("%.6g", c.t_grav)
     << " s. Kernel `" << c.kernel << "`.\n";
  if (c.gravity_times > 0)
    md << "Each placement was run for " << fmt("%.6g", c.gravity_times) << " t_grav (the settling columns).\n\n";
  else
    md << "No evolution (--gravity-times 0): the settling columns are empty.\n\n";
  const auto cols = columns();
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (!cols[i].machine_dependent) keep.push_back(i);
  md << "|";
  for (auto i : keep) md << " " << cols[i].title << " |";
  md << "\n|";
  for (auto i : keep) md << (i == 0 ? "---|" : "---:|");
  md << "\n";
  for (const auto& r : rows) {
    md << "|";
    for (auto i : keep) {
      std::string v = cols[i].cell(r);
      if (i == 0 && r.status != "ok")
        v += r.interrupted ? " (interrupted)" : r.status.rfind("not run", 0) == 0 ? " (not run)" : " (failed)";
      md << " " << v << " |";
    }
    md << "\n";
  }
  md << "\n"
     << "- spacing: nearest-neighbour distance, mean and coefficient of variation (std / mean).\n"
     << "- neighbours: other nodes within the kernel support (support x h_i) of each node.\n"
     << "- bias / scatter: mean and rms about the mean of rho_sph / rho_expected - 1, with rho_sph = sum_j m_j "
        "W(r_ij, h_i) (self term included); bulk: r < 0.7 R; surface: R - r < h_i.\n"
     << "- expected density: " << c.density_source << "; smoothing lengths: " << c.h_source << ".\n"
     << "- v_rms/v_esc: rms speed about the centre-of-mass velocity at the end over sqrt(2 G M / R); radius drift: "
        "relative change of the mass-weighted rms radius about the centre of mass.\n"
     << "- Wall times (machine-dependent) are in placers.csv and placers.json.\n";
  for (const auto& r : rows)
    if (r.status != "ok") md << "- " << r.placer << ": " << r.status << "\n";
  return md.str();
}

}  // namespace

Subcommand add_compare_placers_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "compare-placers",
      "Build one body with each node placer, run it, and compare spacing, neighbours, SPH density error and settling");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--out", args->out, "Output folder: DIR/<placer>/ for each run, DIR/placers.{md,csv,json,png} "
                                      "(default: output/<scenario name>-placers)");
  cmd->add_option("--body", args->body, "The body to build (default: the most massive)");
  cmd->add_option("--placers", args->placers, "Comma-separated placer names (default: every placer found)")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--gravity-times", args->gravity_times,
                  "Run each placement for T t_grav = (G rho)^-1/2 of the body; 0: initial metrics only (default 2)")
      ->check(non_negative_real());
  cmd->add_option("--threads", args->threads, "OpenMP threads (run.threads); 0: all cores")->check(CLI::Range(0, core::kMaxThreads));
  cmd->add_option("--set", args->sets, "Override a scenario key: --set bodies.target.nodes_across=60 (repeatable)")
      ->allow_extra_args(false);
  cmd->add_flag("--no-plot", args->no_plot, "Do not draw placers.png");

  return {cmd, [args]() -> int {
            const Args& a = *args;
            if (!std::isfinite(a.gravity_times))
              throw sdk::InputError("command line: --gravity-times must be a finite number of gravity times");
            Context ctx;
            ctx.scenario = a.scenario;
            ctx.gravity_times = a.gravity_times;
            ctx.command_line = command_line_text(a);
            core::Registry registry;
            core::PluginLoader loader(registry);

            // 1. The scenario as written (with the user's --set), so that its own errors point
            //    at its own lines.
            core::ScenarioOptions user;
            user.overrides = a.sets;
            const core::Scenario full = core::resolve_bodies(core::load_scenario(a.scenario, user, loader), loader);
            if (full.bodies.empty()) throw sdk::InputError(a.scenario + ": no bodies");
            int body_index = full.reference_body >= 0 ? full.reference_body : 0;
            if (!a.body.empty()) {
              std::vector<std::string> names;
              body_index = -1;
              for (std::size_t i = 0; i < full.bodies.size(); ++i) {
                names.push_back(full.bodies[i].name);
                if (full.bodies[i].name == a.body) body_index = static_cast<int>(i);
              }
              if (body_index < 0)
                throw sdk::InputError("command line: --body: " + core::unknown_name("body", a.body, names) + " in " +
                                      a.scenario);
            }
            const std::string body_name = full.bodies[static_cast<std::size_t>(body_index)].name;
            if (full.bodies[static_cast<std::size_t>(body_index)].shape != sdk::BodyShape::sphere)
              throw sdk::InputError("compare-placers: body '" + body_name + "' of " + a.scenario +
                                    " is a box; placement quality is measured on spheres");

            // 2. The placers, each checked before anything runs.
            const std::vector<std::string> placers = choose_placers(a, loader);

            // 3. One scenario per placer: the body alone, built by that placer, into DIR/<placer>.
            const fs::path out_dir = a.out.empty() ? fs::path("output") / (fs::path(a.scenario).stem().string() + "-placers")
                                                   : fs::path(a.out);
            std::string original;
            {
              std::ifstream in(a.scenario, std::ios::binary);
              std::stringstream ss;
              ss << in.rdbuf();
              original = ss.str();
            }
            const YAML::Node root = YAML::Load(original);  // valid: load_scenario read it
            std::string name_chars = body_name;
            for (char& ch : name_chars)
              if (ch == '/' || ch == '\\') ch = '_';
            // An impactor that takes its resolution from the impact block's node-mass match has
            // neither nodes_across nor count of its own: alone, it gets the count the match gives
            // it in the full scene.
            std::vector<std::string> resolution;
            if (full.impact && full.impact->match_node_mass && full.impact->impactor == body_index) {
              core::Simulation whole(full, loader);  // places the bodies (and matches the node mass)
              const std::size_t n = whole.placements().at(static_cast<std::size_t>(body_index)).positions.size();
              resolution.push_back("bodies." + body_name + ".count=" + std::to_string(n));
              sdk::log::info("compare-placers: body " + body_name + " alone gets count " + std::to_string(n) +
                             ", its node-mass match in the full scenario");
            }
            std::vector<core::Scenario> scenarios;
            std::vector<std::string> display;
            for (const auto& p : placers) {
              const VariantText v = variant_text(original, root, body_name, p, loader);
              core::ScenarioOptions o;
              o.overrides = a.sets;
              o.overrides.insert(o.overrides.end(), resolution.begin(), resolution.end());
              o.overrides.push_back("bodies." + body_name + ".placer=" + yaml_quoted(p));
              o.overrides.push_back("output.directory=" + yaml_quoted((out_dir / p).string()));
              if (a.threads >= 0) o.overrides.push_back("run.threads=" + std::to_string(a.threads));
              if (a.gravity_times > 0)
                o.overrides.push_back("run.end_time=" + yaml_quoted(core::format_real(a.gravity_times) + " t_grav"));
              else
                o.overrides.push_back("run.max_steps=0");
              // A rewritten text keeps the file's folder (plugin_paths are relative to it) and
              // says in its name that it is not the file as written.
              const std::string name = v.rewritten ? a.scenario + " (body " + name_chars + " alone, placer " + p + ")"
                                                   : a.scenario;
              display.push_back(name);
              scenarios.push_back(core::resolve_bodies(core::load_scenario_text(v.text, name, o, loader), loader));
            }

            // The kernel the measurement uses: the scene's hydro kernel (else the softening kernel).
            const core::Scenario& s0 = scenarios.front();
            std::string kernel_name = s0.hydro ? s0.hydro_kernel : s0.softening_law();
            if (kernel_name.empty() || kernel_name == "plummer" || kernel_name == "auto") kernel_name = "cubic-spline";
            if (!loader.ensure("kernel", kernel_name))
              throw sdk::InputError(core::unknown_name("kernel", kernel_name, loader.known_names("kernel")));
            const sdk::KernelTable kernel = registry.create<sdk::Kernel>(kernel_name, sdk::Parameters{})->table();
            // run.threads as `ejecta run` reads it (the scenario's, or --threads).
            const int threads = static_cast<int>(s0.run.integer("threads"));
            const bool continuity =
                s0.hydro && s0.hydro->params.has("density") && s0.hydro->params.string("density") == "continuity";

            const core::BodySpec& spec0 = s0.bodies.front();
            ctx.body = body_name;
            ctx.kernel = kernel_name;
            ctx.radius = spec0.radius;
            ctx.mean_density = spec0.density;
            ctx.mass = spec0.mass();
            ctx.t_grav = 1.0 / std::sqrt(sdk::constants::G * spec0.density);
            ctx.density_source = continuity ? "the first snapshot's Densities (continuity density starts each node at the "
                                              "body's profile density)"
                                            : "the body's profile density at each node's radius (" +
                                                  std::string(core::profile_name(spec0.profile)) + ")";
            ctx.h_source = s0.hydro ? "the first snapshot's SmoothingLengths"
                                    : "eta (m / rho)^(1/3) with the kernel's eta = " + fmt("%.4g", kernel.eta());

            // Every simulation is made (its components check the scene) before any folder is written.
            // The placement happens here, so its time is part of each run's wall time. (The
            // scenarios are moved into the simulations: s0 and spec0 are not used after this.)
            std::vector<std::unique_ptr<core::Simulation>> sims;
            std::vector<std::string> resolved;
            std::vector<double> setup_seconds;
            for (auto& sc : scenarios) {
              const auto start = std::chrono::steady_clock::now();
              resolved.push_back(sc.resolved_yaml);
              sims.push_back(std::make_unique<core::Simulation>(std::move(sc), loader));
              setup_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            }

            if (threads > 0) omp_set_num_threads(threads);
            const int used_threads = threads > 0 ? threads : omp_get_max_threads();
            ctx.threads = used_threads;
            fs::create_directories(out_dir);
            // One log file for the whole comparison: the core's logger cannot drop a file sink
            // again, so per-run run.log files would each collect the later runs' lines too.
            core::log_to_file(out_dir / "compare-placers.log");
            sdk::log::info("ejecta " EJECTA_VERSION_STRING " compare-placers: " + a.scenario + ", body " + body_name +
                           ", placers " + core::join(placers) + " -> " + out_dir.string() + " (" +
                           std::to_string(used_threads) + (used_threads == 1 ? " thread)" : " threads)"));

            std::vector<Row> rows;
            bool any_failed = false;
            // SIGINT, SIGTERM, SIGHUP: the running placer's run ends at a step with a checkpoint
            // (interrupt.hpp), no other starts, and the tables hold what finished.
            core::install_stop_handlers();
            for (std::size_t k = 0; k < placers.size(); ++k) {
              Row row;
              row.placer = placers[k];
              row.run_dir = out_dir / placers[k];
              if (const int sig = core::stop_signal(); sig != 0) {
                row.status = "not run: interrupted by " + core::signal_name(sig);
                sims[k].reset();
                rows.push_back(std::move(row));
                continue;
              }
              core::Simulation& sim = *sims[k];
              const auto start = std::chrono::steady_clock::now();
              fs::create_directories(row.run_dir);
              io::write_text_atomic(row.run_dir / "resolved.yaml", resolved[k]);
              sdk::log::info("compare-placers: placer " + placers[k] + " -> " + row.run_dir.string());
              {
                io::RunContext rc{ctx.command_line, display[k], used_threads, false, {}, {}};
                io::Sinks sinks = io::attach_sinks(sim, rc);
                core::Scheduler scheduler(sim);
                scheduler.set_run_context(rc);  // settling runs (bodies.NAME.relax) write their output alike
                try {
                  const core::RunResult r = scheduler.run();
                  row.steps = r.last.step;
                  char line[200];
                  std::snprintf(line, sizeof line, "placer %s: %s at step %lld, t = %.6g s (%s)", placers[k].c_str(),
                                r.signal ? "interrupted" : "finished", static_cast<long long>(r.last.step), r.last.time,
                                r.reason.c_str());
                  sdk::log::info(line);
                  if (r.signal) {
                    row.status = r.reason + " at step " + std::to_string(r.last.step) +
                                 " (its checkpoint continues it; the settling is not measured)";
                    row.interrupted = true;
                  }
                } catch (const core::RunInterrupted& e) {
                  row.status = std::string(e.what()) + " (the settling is not measured)";
                  row.interrupted = true;
                } catch (const sdk::RuntimeError& e) {
                  sdk::log::error("placer " + placers[k] + ": run failed: " + e.what());
                  sinks.manifest->record_failure(e.what());
                  row.status = std::string("run failed: ") + e.what();
                  any_failed = true;
                }
              }
              row.wall_seconds =
                  setup_seconds[k] + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
              const core::BodySpec spec = sim.scenario().bodies.front();
              sims[k].reset();  // the particles are in the snapshots now

              // Metrics from the snapshots.
              try {
                const auto files = verification::snapshot_files(row.run_dir);
                const verification::Snapshot first = verification::read_snapshot(files.front());
                const BodyNodes b0 = select_body(first, 0);
                if (b0.m.empty()) throw sdk::RuntimeError(files.front().string() + ": no nodes of the body");
                core::PlacementNodes nodes;
                nodes.position = sdk::ConstVec3Span(b0.x.data(), b0.y.data(), b0.z.data(), b0.x.size());
                nodes.mass = b0.m;
                nodes.centre = spec.position;
                nodes.radius = spec.radius;
                if (!b0.h.empty()) nodes.smoothing_length = b0.h;
                std::vector<double> expected;
                if (continuity) {
                  verification::require_dataset(first, first.density, "Densities");
                  expected = b0.rho;
                } else {
                  const core::DensityProfile profile = spec.density_profile();
                  expected.resize(b0.m.size());
                  for (std::size_t i = 0; i < expected.size(); ++i) {
                    const Eigen::Vector3d d = Eigen::Vector3d(b0.x[i], b0.y[i], b0.z[i]) - spec.position;
                    expected[i] = profile.node_density(d.norm(), expected.size());
                  }
                }
                nodes.expected_density = expected;
                row.quality = core::measure_placement(nodes, kernel);
                row.measured = true;
                if (files.size() > 1 && a.gravity_times > 0 && !row.interrupted) {
                  const verification::Snapshot last = verification::read_snapshot(files.back());
                  const BodyNodes b1 = select_body(last, 0);
                  row.settle = core::settling(state_of(b0), state_of(b1), spec.radius);
                  row.settled_measured = true;
                  row.t_end = last.time;
                } else {
                  row.t_end = first.time;
                }
              } catch (const sdk::InputError& e) {
                // The run's own output is unreadable: a failure of this comparison, not bad input.
                row.status = row.status == "ok" ? std::string("not measured: ") + e.what() : row.status;
                any_failed = true;
              } catch (const sdk::RuntimeError& e) {
                row.status = row.status == "ok" ? std::string("not measured: ") + e.what() : row.status;
                any_failed = true;
              }
              rows.push_back(std::move(row));
            }

            // Tables first (the plot may fail for want of matplotlib).
            std::cout << "compare-placers: " << a.scenario << ", body " << body_name << " (radius " << fmt("%.6g", ctx.radius / 1e3)
                      << " km, kernel " << kernel_name << "), "
                      << (a.gravity_times > 0 ? core::format_real(a.gravity_times) + " t_grav each" : std::string("no evolution"))
                      << "\n"
                      << text_table(rows);
            std::cout.flush();
            io::write_text_atomic(out_dir / "placers.md", markdown(ctx, rows));
            io::write_text_atomic(out_dir / "placers.csv", csv_table(rows));
            json j{{"scenario", a.scenario},
                   {"body", body_name},
                   {"command_line", ctx.command_line},
                   {"kernel", kernel_name},
                   {"radius", ctx.radius},
                   {"mean_density", ctx.mean_density},
                   {"mass", ctx.mass},
                   {"t_grav", ctx.t_grav},
                   {"gravity_times", a.gravity_times},
                   {"threads", used_threads},
                   {"expected_density", ctx.density_source},
                   {"smoothing_lengths", ctx.h_source},
                   {"bulk_fraction", core::PlacementOptions{}.bulk_fraction},
                   {"placers", json::array()}};
            for (const auto& r : rows) j["placers"].push_back(row_json(r));
            io::write_text_atomic(out_dir / "placers.json", j.dump(2) + "\n");
            std::cout << "wrote " << (out_dir / "placers.md").string() << ", placers.csv, placers.json";

            if (!a.no_plot) {
              core::PlotSpec plot;
              plot.title = "SPH density error by radius: " + fs::path(a.scenario).filename().string() + ", body " + body_name;
              plot.xlabel = "r / R";
              plot.ylabel = "rho_sph / rho_expected - 1";
              for (const auto& r : rows) {
                if (!r.measured) continue;
                core::LineSeries line;
                line.label = r.placer;
                line.markers = true;
                // Each non-empty bin at the mean radius of its nodes (shells leave bins empty
                // between their layers; a gap there would break the line).
                for (const auto& b : r.quality.profile) {
                  if (b.nodes == 0) continue;
                  line.x.push_back(b.mean_radius);
                  line.y.push_back(b.mean_error);
                }
                plot.series.push_back(std::move(line));
              }
              try {
                if (!plot.series.empty()) {
                  core::write_line_plot(out_dir / "placers.png", plot);
                  std::cout << ", placers.png";
                }
              } catch (const sdk::RuntimeError& e) {
                std::cout << "\n";
                sdk::log::warn(std::string("no plot: ") + e.what());
              }
            }
            std::cout << "\n";
            if (const int sig = core::stop_signal(); sig != 0) {
              sdk::log::warn("compare-placers interrupted by " + core::signal_name(sig) +
                             ": the tables hold the placers that finished");
              return 128 + sig;
            }
            return any_failed ? kRuntimeFailure : kOk;
          }};
}

}  // namespace ejecta::cli
