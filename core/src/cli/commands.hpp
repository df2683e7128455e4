#pragma once
// Subcommands that live in files of their own (core/src/cli/<name>_command.cpp) add themselves
// to the app here; main.cpp runs the one that was chosen.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace ejecta::cli {

struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns the exit code (0 ok, 1 runtime failure, 2 bad input)
};

// A YAML double-quoted scalar, so that paths with ':' or '#' stay strings in a --set override.
inline std::string yaml_quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// Each adds one subcommand to `app`. Keep this list in sync with main.cpp's.
std::vector<Subcommand> add_extra_subcommands(CLI::App& app);

}  // namespace ejecta::cli
