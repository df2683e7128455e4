// `ejecta mc SCENARIO`: the bombardment Monte Carlo (core/tools/include/ejecta/tools/bombardment.hpp).
// Every flag becomes a scenario key (--runs is bombardment.runs), so resolved.yaml shows what
// ran. Exit codes: 0 ok, 1 runtime failure, 2 bad input.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "ejecta/core/limits.hpp"
#include "ejecta/tools/bombardment.hpp"
#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

struct McArgs {
  std::string scenario, out;
  std::vector<std::string> sets;
  std::int64_t runs = -1, seed = -1;
  int threads = -1;
  bool json = false, quiet = false, no_plots = false;
};

// A progress bar on stderr: redrawn in place on a terminal, one line per tenth otherwise (logs).
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}
  void operator()(std::int64_t done, std::int64_t total) {
    if (!enabled_ || total <= 0) return;
    const double f = double(done) / double(total);
    const int tenth = static_cast<int>(f * 10);
    if (!tty_ && tenth == last_tenth_) return;
    last_tenth_ = tenth;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double eta = f > 0 ? elapsed * (1 - f) / f : 0.0;
    constexpr int width = 30;
    std::string bar(static_cast<std::size_t>(f * width), '#');
    bar.resize(width, '.');
    char line[160];
    std::snprintf(line, sizeof line, "mc: [%s] %3.0f%% %lld/%lld runs, %.1f s, ETA %.1f s", bar.c_str(), 100 * f,
                  static_cast<long long>(done), static_cast<long long>(total), elapsed, eta);
    std::cerr << (tty_ ? "\r" : "") << line << (tty_ && done < total ? "" : "\n") << std::flush;
  }

 private:
  bool enabled_, tty_;
  Clock::time_point start_;
  int last_tenth_ = -1;
};

int run_mc(const McArgs& a) {
  core::ScenarioOptions options;
  options.overrides = a.sets;
  if (!a.out.empty()) options.overrides.push_back("output.directory=" + yaml_quoted(a.out));
  if (a.runs >= 0) options.overrides.push_back("bombardment.runs=" + std::to_string(a.runs));
  if (a.seed >= 0) options.overrides.push_back("bombardment.seed=" + std::to_string(a.seed));
  if (a.threads >= 0) options.overrides.push_back("bombardment.threads=" + std::to_string(a.threads));
  if (a.no_plots) options.overrides.push_back("output.plots=false");

  core::Registry registry;
  core::PluginLoader loader(registry);
  if (core::scenario_kind(a.scenario) == core::ScenarioKind::simulation)
    throw sdk::InputError(a.scenario + ": not a bombardment scenario (it has no `bombardment:` section); run a "
                          "simulation scenario with `ejecta run " + a.scenario + "`");
  const core::BombardmentScenario s = core::load_bombardment(a.scenario, options, loader);
  const core::BombardmentComponents c = core::make_bombardment_components(s, loader);
  core::check_bombardment_memory(s, c);  // before anything is written
  fs::create_directories(s.output);
  io::write_text_atomic(s.output / "resolved.yaml", s.resolved_yaml);

  if (!a.quiet && !a.json) {
    std::cout << "ejecta mc: " << a.scenario << " -> " << s.output.string() << "\n"
              << "  " << s.targets.size() << " target(s) x " << s.runs << " runs, outcome " << s.outcome.name
              << ", impactors " << s.size_distribution.name << " (r_min " << c.sizes->r_min() / 1e3 << " km)\n";
    for (const auto& t : s.targets)
      std::cout << "  " << t.name << ": R = " << t.radius / 1e3 << " km, " << t.mean_impactors
                << " impactors per run on average (" << t.impactors_from << "), speed " << t.speed.describe("km/s", 1e3)
                << "\n";
    std::cout << std::flush;
  }
  ProgressBar bar(!a.quiet && !a.json);
  const core::BombardmentResult r = core::run_bombardment(s, c, std::ref(bar));
  std::string command = typed_command_line();
  if (command.empty()) command = "ejecta mc " + shell_word(a.scenario);
  const auto files = core::write_bombardment_outputs(s, c, r, command);

  if (a.json) {
    std::ifstream in(s.output / "mc.json");
    std::cout << in.rdbuf();
    return 0;
  }
  if (!a.quiet) {
    std::cout << core::bombardment_markdown(s, r);
    char line[120];
    std::snprintf(line, sizeof line, "%.2f s on %d thread(s)\n", r.wall_seconds, r.threads);
    std::cout << line;
    for (const auto& f : files) std::cout << "wrote " << f.string() << "\n";
  }
  return 0;
}

}  // namespace

Subcommand add_mc_command(CLI::App& app) {
  auto args = std::make_shared<McArgs>();
  CLI::App* cmd = app.add_subcommand(
      "mc", "Bombardment Monte Carlo: the fraction of runs with an impact above k Q* per target (seed Fig. S1)");
  cmd->add_option("scenario", args->scenario, "Bombardment scenario YAML (scenarios/lhb-saturn.yaml)")->required();
  cmd->add_option("--set", args->sets, "Override a scenario key: --set outcome.mu_bar=0.36 (repeatable)");
  cmd->add_option("--out", args->out, "Output folder (output.directory)");
  cmd->add_option("--runs", args->runs, "Monte Carlo runs per target (bombardment.runs)")->check(whole_number_from(1));
  cmd->add_option("--seed", args->seed, "Random seed (bombardment.seed)")->check(whole_number_from(0));
  cmd->add_option("--threads", args->threads, "OpenMP threads (bombardment.threads); 0: all cores")
      ->check(CLI::Range(0, core::kMaxThreads));
  cmd->add_flag("--no-plots", args->no_plots, "No PNG figures (output.plots: false)");
  cmd->add_flag("--json", args->json, "Print mc.json instead of the table");
  cmd->add_flag("--quiet", args->quiet, "No progress bar or table");
  return {cmd, [args] { return run_mc(*args); }};
}

}  // namespace ejecta::cli
