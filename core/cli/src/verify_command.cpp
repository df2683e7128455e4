// `ejecta verify PROBLEM RUN_DIR [--json] [--tolerance NAME=VALUE ...]`: compares a finished run
// with an independent reference solution (core/tools/include/ejecta/tools/verification/checks.hpp) and
// prints each metric with its threshold. Exit 0: every metric passed; 1: one failed; 2: bad input
// (unknown problem or setting, missing folder, resolved.yaml or snapshot, a run that is not the
// problem's setup).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/tools/verification/checks.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"

namespace ejecta::cli {

namespace {

namespace verification = core::verification;

verification::Tolerances parse_tolerances(const std::vector<std::string>& items) {
  verification::Tolerances t;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw sdk::InputError("command line: --tolerance " + item +
                            ": expected NAME=VALUE, such as density_l1=0.02 (SI value)");
    const std::string name = item.substr(0, eq), text = item.substr(eq + 1);
    const auto v = core::parse_plain_number(text);
    if (!v) throw sdk::InputError("command line: --tolerance " + item + ": '" + text + "' is not a number (SI value)");
    t[name] = *v;
  }
  return t;
}

void print_table(const verification::CheckResult& r) {
  std::cout << "verify " << r.name << ": " << r.run_dir.string();
  if (!r.snapshot.empty())
    std::cout << " (" << r.snapshot.filename().string() << ", t = " << sdk::format_number(r.time) << " s)";
  std::cout << "\n";
  std::size_t width = 6;
  for (const auto& m : r.metrics) width = std::max(width, m.name.size());
  std::printf("  %-*s  %-13s  %-13s  %s\n", static_cast<int>(width), "metric", "value", "threshold", "result");
  std::vector<std::string> failed;
  std::size_t checked = 0;
  for (const auto& m : r.metrics) {
    const char* result = m.informational() ? "info" : m.passed ? "pass" : "FAIL";
    std::printf("  %-*s  %-13s  %-13s  %s\n", static_cast<int>(width), m.name.c_str(), sdk::format_number(m.value).c_str(),
                sdk::format_number(m.threshold).c_str(), result);
    if (!m.informational()) ++checked;
    if (!m.passed) failed.push_back(m.name);
  }
  std::fflush(stdout);
  if (failed.empty())
    std::cout << r.name << ": passed (" << checked << " of " << checked << " thresholds met)\n";
  else
    std::cout << r.name << ": FAILED (" << core::join(failed) << ")\n";
}

nlohmann::json to_json(const verification::CheckResult& r) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const auto& m : r.metrics)
    metrics.push_back({{"name", m.name},
                       {"value", m.value},  // NaN is written as null
                       {"threshold", m.informational() ? nlohmann::json(nullptr) : nlohmann::json(m.threshold)},
                       {"passed", m.passed},
                       {"informational", m.informational()}});
  return {{"problem", r.name},   {"run_dir", r.run_dir.string()}, {"snapshot", r.snapshot.string()},
          {"time", r.time},      {"passed", r.passed()},          {"metrics", metrics}};
}

}  // namespace

Subcommand add_verify_command(CLI::App& app) {
  struct Args {
    std::string problem, run_dir;
    std::vector<std::string> tolerances;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Compare a finished run with a reference solution: " + core::join(verification::verification_problem_names()));
  cmd->add_option("problem", args->problem, "Verification problem: " + core::join(verification::verification_problem_names()))
      ->required();
  cmd->add_option("run_dir", args->run_dir, "The run's output folder (holds resolved.yaml, snapshots, diagnostics.csv)")
      ->required();
  cmd->add_option("--tolerance", args->tolerances,
                  "Override a threshold or parameter: --tolerance density_l1=0.02 (repeatable; SI values)")
      ->allow_extra_args(false);
  cmd->add_flag("--json", args->json, "Print the result as JSON");
  std::string footer = "Settings (--tolerance NAME=VALUE):";
  for (const auto& p : verification::verification_problems()) {
    footer += "\n  " + p.name + ": " + p.doc;
    for (const auto& s : p.settings)
      footer += "\n    " + s.name + " = " + sdk::format_number(s.default_value) + "  " + s.doc;
  }
  cmd->footer(footer);
  return {cmd, [args]() -> int {
            const verification::Tolerances t = parse_tolerances(args->tolerances);
            core::Registry registry;
            core::PluginLoader loader(registry);
            const verification::CheckResult r = verification::run_check(args->problem, args->run_dir, loader, t);
            if (args->json)
              std::cout << to_json(r).dump(2) << "\n";
            else
              print_table(r);
            return r.passed() ? 0 : 1;
          }};
}

}  // namespace ejecta::cli
