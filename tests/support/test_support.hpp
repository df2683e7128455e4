#pragma once
// Helpers shared by the test programs: run the CLI, make scratch folders, find source files.
#include <filesystem>
#include <string>
#include <vector>

#include "ejecta/sdk/parameters.hpp"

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
// Starts the CLI with `args` in the background (stdout and stderr to /dev/null) and returns its
// process id, for tests that signal or kill a run; the caller waits for it (waitpid).
int spawn_cli(const std::vector<std::string>& args);

// A CLI run shared by the tests that need the same one (ctest runs each test in a process of its
// own, and a whole scenario under ASan takes minutes). `args` run once into
// build/test-shared/NAME/out (the caller passes that folder, shared_run_dir(NAME), as --out);
// the first test to ask runs it, holding a lock, and later ones (including one waiting on the
// lock) reuse it while its key still matches: the arguments, the contents of every argument
// that is a file, and the size and time of the ejecta program, the core library and every
// plugin. A test must only read the shared folder.
struct SharedRun {
  CommandResult result;
  double wall_seconds = 0.0;  // of the run itself, whichever test made it
  bool reused = false;
};
std::filesystem::path shared_run_dir(const std::string& name);
SharedRun shared_cli_run(const std::string& name, const std::vector<std::string>& args);

// A fresh, empty folder under the build tree, named after the running test.
std::filesystem::path scratch_dir();
// A path inside the source tree ("scenarios/quickstart.yaml").
std::filesystem::path source_path(const std::string& relative);
std::string read_text(const std::filesystem::path& path);
std::string shell_quote(const std::string& s);

// What the scenario loader says of a component's parameters given as a YAML map ("{G: 0}"): ""
// when it accepts them, else its report (core::resolve_parameters, which locates each problem
// in `source`). Components do not re-check their declared ranges, so this is where a bad value
// is refused.
std::string loader_refusal(const sdk::ParameterSchema& schema, const std::string& yaml_map,
                           const std::string& source = "test", const std::string& path = "p");

}  // namespace ejecta::test
