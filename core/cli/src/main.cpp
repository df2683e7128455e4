// The `ejecta` command line: run, check, plugins, describe, docs.
// Exit codes: 0 ok, 1 runtime failure, 2 bad input.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "ejecta/core/limits.hpp"
#include "ejecta/tools/bombardment.hpp"
#include "ejecta/core/interrupt.hpp"
#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/core/io/output_folder.hpp"
#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/logging.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/restart_check.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/tools/reference_docs.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/scheduler.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/core/simulation.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/log.hpp"
#include "ejecta/sdk/sdk_build.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace ejecta;

namespace {

constexpr int kOk = 0, kRuntimeFailure = 1, kBadInput = 2;

struct ScenarioArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string out, restart;
  int threads = -1;
  bool json = false;
  bool overwrite = false;  // run: replace an earlier run's results in the output folder

  core::ScenarioOptions options() const {
    core::ScenarioOptions o;
    o.overrides = sets;  // every CLI flag becomes a key of the scenario, so resolved.yaml shows it
    if (!out.empty()) o.overrides.push_back("output.directory=" + cli::yaml_quoted(out));
    if (!restart.empty()) o.overrides.push_back("run.restart=" + cli::yaml_quoted(restart));
    if (threads >= 0) o.overrides.push_back("run.threads=" + std::to_string(threads));
    return o;
  }
};

void add_scenario_options(CLI::App* cmd, ScenarioArgs& a) {
  cmd->add_option("scenario", a.scenario, "Scenario YAML file")->required();
  cmd->add_option("--set", a.sets, "Override a scenario key: --set physics.gravity.theta=0.7 (repeatable)");
  cmd->add_option("--out", a.out, "Output folder (output.directory)");
  cmd->add_option("--restart", a.restart, "Continue from a checkpoint file (run.restart)");
  cmd->add_option("--threads", a.threads, "OpenMP threads (run.threads); 0: all cores")->check(CLI::Range(0, core::kMaxThreads));
}

int run_command(const ScenarioArgs& a, bool quiet, const std::string& command_line) {
  if (core::is_bombardment_file(a.scenario))
    throw sdk::InputError(a.scenario + ": a bombardment scenario (it has a `bombardment:` section): run it with `ejecta mc " +
                          a.scenario + "`");
  core::Registry registry;
  core::PluginLoader loader(registry);
  core::Scenario scenario = core::load_scenario(a.scenario, a.options(), loader);

  const int threads = static_cast<int>(scenario.run.integer("threads"));
  if (threads > 0) omp_set_num_threads(threads);
  const fs::path out = scenario.output.string("directory");
  std::optional<fs::path> restart;
  if (scenario.run.has("restart")) restart = scenario.run.string("restart");
  // Made before the output folder: a scene its components refuse leaves nothing behind. The
  // Simulation resolves the bodies (initial_conditions.hpp), so resolved.yaml comes from it.
  core::Simulation sim(std::move(scenario), loader);
  const std::string resolved = sim.scenario().resolved_yaml;
  // A restart continues this scene only: the checkpoint's resolved scenario is compared with
  // this one before the folder is touched (restart_check.hpp; exit 2 with the keys that differ).
  std::vector<core::ScenarioChange> restart_changes;
  if (restart) restart_changes = core::check_restart(*restart, sim.scenario());
  // One run per folder, and never over another run's results unless told (output_folder.hpp).
  const io::OutputFolder folder(out, restart ? io::OutputFolder::Earlier::continue_run
                                     : a.overwrite ? io::OutputFolder::Earlier::overwrite
                                                   : io::OutputFolder::Earlier::refuse);
  // A killed earlier run's half-written files, in the folder and its analysis/ (analysis_sink.cpp).
  auto stale = io::remove_stale_temporaries(out);
  for (auto& f : io::remove_stale_temporaries(out / "analysis")) stale.push_back(std::move(f));
  io::write_text_atomic(out / "resolved.yaml", resolved);
  core::log_to_file(out / "run.log");
  for (const auto& f : stale)
    sdk::log::info("removed " + f.filename().string() + ", a half-written file of a run that was killed");
  if (!folder.removed().empty())
    sdk::log::info("--overwrite: removed " + std::to_string(folder.removed().size()) + " files and folders of the earlier run in " +
                   out.string());
  const int used_threads = threads > 0 ? threads : omp_get_max_threads();
  sdk::log::info("ejecta " EJECTA_VERSION_STRING ": " + a.scenario + " -> " + out.string() + " (" +
                 std::to_string(used_threads) + (used_threads == 1 ? " thread)" : " threads)"));

  io::RunContext ctx{command_line, a.scenario, used_threads, !quiet && !a.json, {}, {}};
  if (restart) {
    ctx.restart_from = restart->string();
    for (const auto& c : restart_changes) {
      ctx.restart_changes.push_back({c.key, c.checkpoint, c.now});
      if (c.key != "run.restart" && c.key != "output.directory")
        sdk::log::info("restart: " + c.key + " changed from " + c.checkpoint + " to " + c.now);
    }
  }
  // SIGINT, SIGTERM, SIGHUP: stop at the end of the step with a checkpoint (interrupt.hpp).
  core::install_stop_handlers();
  io::Sinks sinks = io::attach_sinks(sim, ctx);
  core::Scheduler scheduler(sim);
  scheduler.set_run_context(ctx);  // settling runs (bodies.NAME.relax) write their output alike
  try {
    const core::RunResult r = scheduler.run(restart);
    if (r.signal != 0) {
      sdk::log::warn(r.reason + " at step " + std::to_string(r.last.step) + ", t = " + sdk::format_number(r.last.time) +
                     " s; the checkpoint of that step continues the run (--restart)");
      return 128 + r.signal;
    }
    char line[160];
    std::snprintf(line, sizeof line, "finished at step %lld, t = %.6g s (%s)", static_cast<long long>(r.last.step),
                  r.last.time, r.reason.c_str());
    sdk::log::info(line);  // also into run.log, so the log says how the run ended
    if (a.json)
      std::cout << json{{"status", "finished"}, {"steps", r.last.step}, {"time", r.last.time}, {"reason", r.reason},
                        {"output", out.string()}}.dump(2)
                << "\n";
  } catch (const core::RunInterrupted& e) {
    sdk::log::warn(e.what());
    return 128 + e.signal();
  } catch (const sdk::RuntimeError& e) {
    // Logged once (stderr and run.log); the manifest records the failure too.
    sdk::log::error(std::string("run failed: ") + e.what());
    sinks.manifest->record_failure(e.what());
    return kRuntimeFailure;
  }
  return kOk;
}

int check_command(const ScenarioArgs& a) {
  core::Registry registry;
  core::PluginLoader loader(registry);
  try {
    std::string resolved;
    if (core::is_bombardment_file(a.scenario)) {
      // `ejecta mc` scenarios: --out and --threads map to their own keys there.
      core::ScenarioOptions o;
      o.overrides = a.sets;
      if (!a.out.empty()) o.overrides.push_back("output.directory=" + cli::yaml_quoted(a.out));
      if (a.threads >= 0) o.overrides.push_back("bombardment.threads=" + std::to_string(a.threads));
      resolved = core::load_bombardment(a.scenario, o, loader).resolved_yaml;
    } else {
      // The initial-conditions stage too: materials, structures and the nodes' placement are
      // checked as a run would, and resolved.yaml has the scene units' values.
      core::Simulation sim(core::load_scenario(a.scenario, a.options(), loader), loader);
      resolved = sim.scenario().resolved_yaml;
    }
    if (a.json)
      std::cout << json{{"valid", true}, {"resolved", resolved}}.dump(2) << "\n";
    else
      std::cout << a.scenario << ": valid\n" << resolved;
  } catch (const core::ScenarioError& e) {
    if (!a.json) throw;
    json errs = json::array();
    for (const auto& p : e.problems())
      errs.push_back({{"file", p.where.file}, {"line", p.where.line}, {"column", p.where.column}, {"message", p.message}});
    std::cout << json{{"valid", false}, {"errors", errs}}.dump(2) << "\n";
    return kBadInput;
  } catch (const sdk::InputError& e) {
    if (!a.json) throw;
    std::cout << json{{"valid", false}, {"errors", json::array({{{"message", e.what()}}})}}.dump(2) << "\n";
    return kBadInput;
  }
  return kOk;
}

int plugins_command(bool as_json, const std::string& manifest_for) {
  if (!manifest_for.empty()) {
    core::PluginLoader::write_manifest(manifest_for);
    return kOk;
  }
  core::Registry registry;
  core::PluginLoader loader(registry);
  json libs = json::array();
  for (const auto& m : loader.discover()) {
    json lib{{"library", m.library.string()}};
    try {
      auto l = loader.load(m.library);
      lib["plugin"] = l->plugin_name;
      lib["version"] = l->plugin_version;
      json comps = json::array();
      for (const auto* e : registry.entries())
        if (e->library == l)
          comps.push_back({{"kind", e->info.kind}, {"name", e->info.name}, {"version", e->info.version}, {"doc", e->info.doc}});
      lib["components"] = comps;
    } catch (const sdk::InputError& e) {
      lib["refused"] = e.what();
    }
    libs.push_back(lib);
  }
  if (as_json) {
    std::cout << json{{"search_path", [&] {
                         json p = json::array();
                         for (const auto& d : loader.search_paths()) p.push_back(d.string());
                         return p;
                       }()},
                      {"libraries", libs}}.dump(2)
              << "\n";
    return kOk;
  }
  std::cout << "search path:\n";
  for (const auto& d : loader.search_paths()) std::cout << "  " << d.string() << "\n";
  for (const auto& lib : libs) {
    std::cout << "\n" << lib["library"].get<std::string>() << "\n";
    if (lib.contains("refused")) {
      std::cout << "  refused: " << lib["refused"].get<std::string>() << "\n";
      continue;
    }
    std::cout << "  plugin " << lib["plugin"].get<std::string>() << " " << lib["version"].get<std::string>() << "\n";
    if (lib["components"].empty()) std::cout << "  (no components)\n";
    for (const auto& c : lib["components"])
      std::printf("  %-28s %-8s %s\n", (c["kind"].get<std::string>() + "." + c["name"].get<std::string>()).c_str(),
                  c["version"].get<std::string>().c_str(), c["doc"].get<std::string>().c_str());
  }
  return kOk;
}

int describe_command(const std::string& kind, const std::string& name, bool as_json) {
  core::Registry registry;
  core::PluginLoader loader(registry);
  if (!loader.ensure(kind, name)) {
    // Nothing of that name was loaded, so the registry cannot list the others: the manifests can.
    throw sdk::InputError(core::unknown_name(kind, name, loader.known_names(kind),
                                             "no " + kind + " components found on the plugin path"));
  }
  const core::RegistryEntry& e = registry.require(kind, name);
  if (!as_json) {
    std::cout << core::describe_component(e);
    return kOk;
  }
  json params = json::array();
  for (const auto& s : e.info.schema.specs())
    params.push_back({{"name", s.name}, {"type", s.type_text()}, {"unit", s.dimension.si_unit()},
                      {"default", core::format_default(s)}, {"range", s.range_text()}, {"doc", s.doc}});
  json rules = json::array();
  for (const auto& r : e.info.schema.rules())
    rules.push_back({{"kind", sdk::to_string(r.kind)}, {"keys", r.involved()}, {"values", r.values},
                     {"note", r.note}, {"text", r.text()}});
  std::cout << json{{"kind", kind}, {"name", name}, {"version", e.info.version}, {"doc", e.info.doc},
                    {"parameters", params}, {"rules", rules}}.dump(2)
            << "\n";
  return kOk;
}

int docs_command(const std::string& output) {
  core::Registry registry;
  core::PluginLoader loader(registry);
  loader.load_all();
  const std::string md = core::reference_markdown(registry);
  if (output == "-") {
    std::cout << md;
  } else {
    io::write_text_atomic(output, md);
    std::cout << "wrote " << output << "\n";
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ejecta " EJECTA_VERSION_STRING ": gravity-regime SPH impact simulations"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ejecta " EJECTA_VERSION_STRING);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "debug, info, warn or error")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));

  ScenarioArgs run_args, check_args;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "Run a scenario");
  add_scenario_options(run, run_args);
  run->add_flag("--json", run_args.json, "Print a JSON summary at the end");
  run->add_flag("--quiet", quiet, "No progress lines");
  run->add_flag("--overwrite", run_args.overwrite,
                "Replace the results of an earlier run in the output folder (removes its snapshots, checkpoints, "
                "diagnostics, analysis/ and logs first; other files stay)");

  auto* check = app.add_subcommand("check", "Validate a scenario and print it with every default explicit");
  add_scenario_options(check, check_args);
  check->add_flag("--json", check_args.json, "Print the result as JSON");

  bool plugins_json = false;
  std::string manifest_for;
  auto* plugins = app.add_subcommand("plugins", "List the plugin libraries found and their components");
  plugins->add_flag("--json", plugins_json, "Print as JSON");
  plugins->add_option("--write-manifest", manifest_for, "Write LIBRARY.manifest.json for one plugin library (used by the build)");

  std::string kind, name;
  bool describe_json = false;
  auto* describe = app.add_subcommand("describe", "Show a component's parameters");
  describe->add_option("kind", kind, "Component kind (gravity, hydro, kernel, placer, timestep, eos, analysis, scaling, size-distribution)")->required();
  describe->add_option("name", name, "Component name")->required();
  describe->add_flag("--json", describe_json, "Print as JSON");

  std::string docs_output = "docs/reference.md";
  auto* docs = app.add_subcommand("docs", "Write the scenario reference generated from the parameter declarations");
  docs->add_option("--output", docs_output, "File to write ('-' for standard output)");

  const std::vector<cli::Subcommand> extra = cli::add_extra_subcommands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kOk : kBadInput;
  }
  core::configure_logging(log_level);
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  try {
    if (*run) return run_command(run_args, quiet, command_line);
    if (*check) return check_command(check_args);
    if (*plugins) return plugins_command(plugins_json, manifest_for);
    if (*describe) return describe_command(kind, name, describe_json);
    if (*docs) return docs_command(docs_output);
    for (const auto& sub : extra)
      if (*sub.app) return sub.run();
  } catch (const sdk::InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const sdk::RuntimeError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kRuntimeFailure;
  } catch (const YAML::Exception& e) {
    // A YAML input the loaders did not convert into a located problem: still the user's input.
    std::cerr << "error: cannot read the input: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kRuntimeFailure;
  }
  return kOk;
}
