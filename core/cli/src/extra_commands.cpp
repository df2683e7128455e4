// The list of subcommands defined in files of their own (see commands.hpp). To add one, write
// core/cli/src/<name>_command.cpp with a function `Subcommand add_<name>_command(CLI::App&)`,
// declare it below and append it to the list.
#include "commands.hpp"

namespace ejecta::cli {

Subcommand add_eos_command(CLI::App&);
Subcommand add_eos_conformance_command(CLI::App&);
Subcommand add_verify_command(CLI::App&);
Subcommand add_compare_placers_command(CLI::App&);
Subcommand add_sweep_command(CLI::App&);
Subcommand add_analyze_command(CLI::App&);
Subcommand add_mc_command(CLI::App&);
Subcommand add_scaling_command(CLI::App&);
Subcommand add_sizes_command(CLI::App&);

std::vector<Subcommand> add_extra_subcommands(CLI::App& app) {
  std::vector<Subcommand> list;
  list.push_back(add_eos_command(app));
  list.push_back(add_eos_conformance_command(app));
  list.push_back(add_verify_command(app));
  list.push_back(add_compare_placers_command(app));
  list.push_back(add_sweep_command(app));
  list.push_back(add_analyze_command(app));
  list.push_back(add_mc_command(app));
  list.push_back(add_scaling_command(app));
  list.push_back(add_sizes_command(app));
  return list;
}

}  // namespace ejecta::cli
