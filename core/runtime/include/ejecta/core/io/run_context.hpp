#pragma once
// How a run was started, for its sinks (manifest, progress) and its settling runs.
#include <array>
#include <string>
#include <vector>

namespace ejecta::io {

struct RunContext {
  std::string command_line;  // how ejecta was invoked, for the manifest
  std::string scenario_path;
  int threads = 0;           // OpenMP threads in effect
  bool progress = true;      // print progress lines
  // A restart: the checkpoint, and each key it was allowed to change (restart_check.hpp) with
  // the checkpoint's value and this run's, for the manifest.
  std::string restart_from;
  std::vector<std::array<std::string, 3>> restart_changes;  // key, checkpoint, now
};

}  // namespace ejecta::io
