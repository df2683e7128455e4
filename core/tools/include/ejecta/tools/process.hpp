#pragma once
// Child processes with their console output in a log file: the plotter's python3 (plot.cpp) and
// the runs of `ejecta sweep` (cli/sweep_runs.cpp). posix_spawn, no shell, so no quoting.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ejecta::core {

// Starts `program` with `argv` (argv[0] is what the child sees as its name), stdin from
// /dev/null, stdout and stderr into `log` (created or emptied). `envp`: the child's environment,
// nullptr for this process's; `search_path`: look `program` up on $PATH when it has no '/'.
// `own_group`: the child leads a process group of its own, so a signal from the terminal (Ctrl-C
// goes to the whole foreground group) reaches only this process, which passes it on once.
// Returns the child's pid, or -errno when it could not be started; the caller waits for it.
pid_t spawn_logged(const std::filesystem::path& program, const std::vector<std::string>& argv,
                   const std::filesystem::path& log, char* const* envp = nullptr, bool search_path = false,
                   bool own_group = false);

}  // namespace ejecta::core
