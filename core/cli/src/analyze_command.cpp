// `ejecta analyze SNAPSHOT --pass NAME [--pass NAME ...] [--set PASS.KEY=VALUE ...] [--json]
// [--out DIR] [--threads N]`: runs analysis passes (sdk/analysis.hpp) on one snapshot of a run,
// as they would have run in it. The snapshot's /Scene group gives the passes the run's scene
// (target body and mass, node spacing). A pass that measures change since t = 0 (conservation)
// is first shown the run's first snapshot, snapshot_0000.h5 beside this one. Prints each value
// with its unit, or with --json one object: the record of the single pass (keys as in
// <pass>.json: step, time, the values such as bound_mass, bound_fraction,
// bound_fraction_of_target, warnings), or {"snapshot", "time", "step", "passes": {NAME: record}}
// for several. --out DIR also writes <pass>.json, .csv and the tables there
// (io/analysis_output.hpp). The snapshot is only read. Exit 0, or 2 for bad input (an
// unreadable snapshot, an unknown pass or parameter).
#include <omp.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <utility>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "ejecta/core/limits.hpp"
#include "ejecta/core/io/analysis_output.hpp"
#include "ejecta/core/io/snapshot.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/octree.hpp"

namespace ejecta::cli {

namespace {

namespace fs = std::filesystem;
namespace field = sdk::field;
using json = nlohmann::ordered_json;

struct Args {
  std::string snapshot;
  std::vector<std::string> passes, sets;
  std::string out;
  bool json = false;
  int threads = -1;
};

// The snapshot's particles as a store holding the standard fields it has.
sdk::ParticleStore store_of(const core::verification::Snapshot& s) {
  sdk::ParticleStore store;
  const std::size_t n = s.size();
  store.declare(field::position);
  store.declare(field::velocity);
  store.declare(field::mass);
  const std::pair<const sdk::FieldSpec*, const std::vector<double>*> reals[] = {
      {&field::density, &s.density},         {&field::pressure, &s.pressure},
      {&field::internal_energy, &s.internal_energy}, {&field::sound_speed, &s.sound_speed},
      {&field::smoothing_length, &s.smoothing_length}, {&field::potential, &s.potential}};
  const std::pair<const sdk::FieldSpec*, const std::vector<std::int64_t>*> ints[] = {
      {&field::id, &s.id}, {&field::body, &s.body}, {&field::material, &s.material}};
  for (const auto& [spec, data] : reals)
    if (!data->empty()) store.declare(*spec);
  for (const auto& [spec, data] : ints)
    if (!data->empty()) store.declare(*spec);
  store.resize(n);
  if (s.velocity[0].empty() && n > 0)
    throw sdk::InputError("snapshot '" + s.path.string() + "' has no Velocities dataset");
  auto x = store.get(field::position);
  auto v = store.get(field::velocity);
  auto m = store.get(field::mass);
  for (std::size_t i = 0; i < n; ++i) {
    x.set(i, {s.position[0][i], s.position[1][i], s.position[2][i]});
    v.set(i, {s.velocity[0][i], s.velocity[1][i], s.velocity[2][i]});
    m[i] = s.mass[i];
  }
  for (const auto& [spec, data] : reals)
    if (!data->empty()) std::copy(data->begin(), data->end(), store.real(spec->name).begin());
  for (const auto& [spec, data] : ints)
    if (!data->empty()) std::copy(data->begin(), data->end(), store.integer(spec->name).begin());
  return store;
}

// The scene the run gave its passes (/Scene); for a snapshot without one, what the particles
// tell: the total mass, and the most massive body as the target.
sdk::SceneInfo scene_of(const core::verification::Snapshot& s) {
  if (s.has_scene) return s.scene;
  sdk::SceneInfo scene;
  std::map<std::int64_t, double> body_mass;
  for (std::size_t i = 0; i < s.size(); ++i) {
    scene.total_mass += s.mass[i];
    if (!s.body.empty()) body_mass[s.body[i]] += s.mass[i];
  }
  for (const auto& [b, m] : body_mass)
    if (m > scene.target_mass) {
      scene.target_mass = m;
      scene.target_body = static_cast<int>(b);
    }
  return scene;
}

// --set PASS.KEY=VALUE, grouped by pass as YAML map text.
std::map<std::string, std::string> settings_by_pass(const Args& a) {
  std::map<std::string, std::string> yaml;
  for (const auto& item : a.sets) {
    const auto eq = item.find('=');
    const auto dot = item.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
      throw sdk::InputError("command line: --set " + item +
                            ": error: expected PASS.KEY=VALUE, such as bound-mass.method=iterated");
    const std::string pass = item.substr(0, dot);
    if (std::find(a.passes.begin(), a.passes.end(), pass) == a.passes.end())
      throw sdk::InputError("command line: --set " + item + ": error: '" + pass + "' is not one of the passes given (" +
                            core::join(a.passes) + "); add --pass " + pass);
    yaml[pass] += item.substr(dot + 1, eq - dot - 1) + ": " + item.substr(eq + 1) + "\n";
  }
  return yaml;
}

int run(const Args& a) {
  if (a.threads > 0) omp_set_num_threads(a.threads);
  const fs::path path = a.snapshot;
  const core::verification::Snapshot snap = core::verification::read_snapshot(path);
  core::verification::check_particles(snap);  // finite, positive, not empty: or exit 2 naming the particle
  sdk::ParticleStore store = store_of(snap);
  const sdk::SceneInfo scene = scene_of(snap);
  const auto settings = settings_by_pass(a);

  core::Registry registry;
  core::PluginLoader loader(registry);
  struct Pass {
    std::string name;
    std::shared_ptr<sdk::Analysis> pass;
  };
  std::vector<Pass> passes;
  for (const auto& name : a.passes) {
    if (!loader.ensure("analysis", name))
      throw sdk::InputError("command line: --pass " + name + ": error: " +
                            core::unknown_name("analysis", name, loader.known_names("analysis"),
                                               "no analysis passes found on the plugin path"));
    const core::RegistryEntry& e = registry.require("analysis", name);
    const auto it = settings.find(name);
    sdk::Parameters params;
    try {
      params = core::resolve_parameters(e.info.schema, it == settings.end() ? "{}" : it->second, "--set", name);
    } catch (const core::ScenarioError& err) {
      // Name the options, not the YAML text they were gathered into.
      std::string msg;
      for (const auto& pr : err.problems()) msg += "command line: --set for pass " + name + ": error: " + pr.message + "\n";
      throw sdk::InputError(msg + "nothing was run.");
    }
    passes.push_back({name, registry.create<sdk::Analysis>(name, params)});
  }
  for (auto& p : passes) p.pass->declare_fields(store);
  for (auto& p : passes) p.pass->check_fields(store);
  for (auto& p : passes) p.pass->setup(store, scene);

  // The run's start, for passes that measure change since t = 0.
  const fs::path first = path.parent_path() / io::snapshot_file_name(0);
  std::error_code ec;
  const bool have_first = fs::is_regular_file(first, ec) && !fs::equivalent(first, path, ec);
  // One index for every pass, as in a run (StepInfo::tree).
  sdk::Octree index;
  index.build(std::as_const(store).get(sdk::field::position), 32);  // run.tree_leaf_size's default
  sdk::StepInfo step{snap.step, snap.time, 0.0, {}};
  step.tree = &index;
  if (have_first) {
    const core::verification::Snapshot start = core::verification::read_snapshot(first);
    const sdk::ParticleStore initial = store_of(start);
    for (auto& p : passes) p.pass->begin(initial, {{start.step, start.time, 0.0, {}}, scene});
  } else {
    for (auto& p : passes) p.pass->begin(store, {step, scene});
  }

  json all = json::object();
  for (auto& p : passes) {
    const sdk::AnalysisResult r = p.pass->analyse(store, {step, scene});
    std::string record;
    if (!a.out.empty()) {
      io::AnalysisOutput out(a.out, p.name);
      record = out.add(step, r);
    } else {
      record = io::analysis_record(step, r);
    }
    all[p.name] = json::parse(record);
    if (!a.json) {
      std::cout << "analysis." << p.name << " of " << path.string() << " (t = " << sdk::format_number(snap.time)
                << " s, step " << snap.step << ")\n";
      std::size_t width = 0;
      for (const auto& v : r.values) width = std::max(width, v.name.size());
      for (const auto& v : r.values) {
        std::printf("  %-*s  %s", static_cast<int>(width), v.name.c_str(), sdk::format_number(v.value).c_str());
        if (!v.dimension.dimensionless()) std::printf(" %s", v.dimension.si_unit().c_str());
        std::printf("\n");
      }
      for (const auto& t : r.tables) std::printf("  table %s: %zu rows\n", t.name.c_str(), t.rows.size());
      for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
      std::fflush(stdout);
    }
  }
  if (a.json) {
    if (passes.size() == 1) {
      json one = {{"snapshot", path.string()}, {"pass", passes[0].name}};
      for (const auto& [k, v] : all[passes[0].name].items()) one[k] = v;
      std::cout << one.dump(2) << "\n";
    } else {
      std::cout << json{{"snapshot", path.string()}, {"time", snap.time}, {"step", snap.step}, {"passes", all}}.dump(2)
                << "\n";
    }
  }
  if (!a.out.empty() && !a.json) std::cout << "wrote " << a.out << "/<pass>.json, .csv\n";
  return 0;
}

}  // namespace

Subcommand add_analyze_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("analyze", "Run analysis passes (bound-mass, clumps, ...) on a snapshot");
  cmd->add_option("snapshot", args->snapshot, "A snapshot_NNNN.h5 of a run")->required();
  cmd->add_option("--pass", args->passes, "Analysis pass to run (repeatable), such as bound-mass")->required();
  cmd->add_option("--set", args->sets, "A pass parameter: --set bound-mass.method=iterated (repeatable)");
  cmd->add_option("--out", args->out, "Also write <pass>.json, .csv and tables to this folder");
  cmd->add_flag("--json", args->json, "Print the results as JSON");
  cmd->add_option("--threads", args->threads, "OpenMP threads; 0 or unset: all cores")->check(CLI::Range(0, core::kMaxThreads));
  return {cmd, [args] { return run(*args); }};
}

}  // namespace ejecta::cli
