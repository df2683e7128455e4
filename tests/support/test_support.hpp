#pragma once
// Helpers shared by the test programs: run the CLI, make scratch folders, find source files.
#include <filesystem>
#include <string>
#include <vector>

namespace ejecta::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a shell command line; captures stdout and stderr separately.
CommandResult run_command(const std::string& command_line);
// Runs the `ejecta` CLI built in this tree with the given arguments (each shell-quoted).
CommandResult run_cli(const std::vector<std::string>& args);
// The same from the source tree's root with an empty $EJECTA_PLUGIN_PATH, after `env`
// (assignments such as "EJECTA_PLOT_PYTHON=/nonexistent"), as a user at the checkout would.
CommandResult run_cli_in_source(const std::vector<std::string>& args, const std::string& env = "");
// Exit code, stdout and stderr, for a failure message.
std::string show(const CommandResult& r);

// A fresh, empty folder under the build tree, named after the running test.
std::filesystem::path scratch_dir();
// A path inside the source tree ("scenarios/quickstart.yaml").
std::filesystem::path source_path(const std::string& relative);
std::string read_text(const std::filesystem::path& path);
std::string shell_quote(const std::string& s);

}  // namespace ejecta::test
