#pragma once
// How a run was started, for its sinks (manifest, progress) and its settling runs.
#include <string>

namespace ejecta::io {

struct RunContext {
  std::string command_line;  // how ejecta was invoked, for the manifest
  std::string scenario_path;
  int threads = 0;           // OpenMP threads in effect
  bool progress = true;      // print progress lines
};

}  // namespace ejecta::io
