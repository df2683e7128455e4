// `ejecta eos-conformance DATA.yaml [--json]`: runs an EOS (in tree or out) through a conformance
// data file (core/tools/include/ejecta/tools/eos_conformance.hpp) and prints each check with pass/fail
// and the worst value found. Exit 0: every check passed; 1: a check failed; 2: bad input (the
// data file, the EOS name or its parameters).
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "ejecta/tools/eos_conformance.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"

namespace ejecta::cli {

Subcommand add_eos_conformance_command(CLI::App& app) {
  struct Args {
    std::string data;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "eos-conformance",
      "Check an EOS against a conformance data file: reference states, P(rho0, 0) = 0, c_s^2 > 0, "
      "continuity at regime switches, monotone P in the compressed regime");
  cmd->add_option("data", args->data, "Conformance data file (a plugin's conformance.yaml, e.g. plugins/eos-ideal-gas/conformance.yaml)")->required();
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  return {cmd, [args]() -> int {
            core::Registry registry;
            core::PluginLoader loader(registry);
            const core::ConformanceReport report = core::run_eos_conformance(args->data, loader);
            std::size_t passed = 0;
            for (const auto& c : report.checks) passed += c.passed ? 1 : 0;
            if (args->json) {
              nlohmann::json checks = nlohmann::json::array();
              for (const auto& c : report.checks)
                checks.push_back({{"name", c.name}, {"passed", c.passed}, {"worst", c.worst}, {"detail", c.detail}});
              std::cout << nlohmann::json{{"data_file", report.data_file.string()},
                                          {"eos", report.eos},
                                          {"ok", report.ok},
                                          {"passed", passed},
                                          {"total", report.checks.size()},
                                          {"checks", checks}}
                               .dump(2)
                        << "\n";
            } else {
              std::cout << "eos-conformance " << report.data_file.string() << " (eos." << report.eos << ")\n";
              for (const auto& line : report.lines) std::cout << line << "\n";
              std::cout << passed << " of " << report.checks.size() << " checks passed\n";
            }
            return report.ok ? 0 : 1;
          }};
}

}  // namespace ejecta::cli
