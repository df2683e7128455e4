#pragma once
// Subcommands that live in files of their own (core/cli/src/<name>_command.cpp) add themselves
// to the app here; main.cpp runs the one that was chosen.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace ejecta::cli {

struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns the exit code (0 ok, 1 runtime failure, 2 bad input)
};

// Range checks that say what they mean (CLI11's PositiveNumber prints the range up to
// DBL_MAX in 300 digits): a whole number from `lo` to INT64_MAX, parsed exactly (a count or a
// seed past the type is refused, not clamped), and a finite real >= 0.
inline CLI::Validator whole_number_from(long long lo) {
  return CLI::Validator(
      [lo](std::string& text) -> std::string {
        long long v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (ec == std::errc::result_out_of_range) return "'" + text + "' is past the largest whole number, 9223372036854775807";
        if (ec != std::errc() || ptr != end) return "'" + text + "' is not a whole number";
        if (v < lo) return "must be at least " + std::to_string(lo) + ", got " + text;
        return {};
      },
      "INT>=" + std::to_string(lo));
}
inline CLI::Validator non_negative_real() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
        if (!(v >= 0) || !std::isfinite(v)) return "must be a finite number >= 0, got " + text;
        return {};
      },
      "REAL>=0");
}

// A YAML double-quoted scalar, so that paths with ':' or '#' stay strings in a --set override.
inline std::string yaml_quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// `s` cut at each `sep`; a trailing separator gives a last, empty part ("a," -> "a", "").
inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, sep);) parts.push_back(p);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

// A word as a POSIX shell reads it back: bare when it is safe, single-quoted otherwise.
inline std::string shell_word(const std::string& s) {
  if (!s.empty() &&
      s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%") == std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The command line as typed (from /proc/self/cmdline), the program named `ejecta` so that no
// machine-specific path is recorded; "" where /proc is not there (callers rebuild it).
inline std::string typed_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> argv;
  for (std::string arg; std::getline(in, arg, '\0');) argv.push_back(arg);
  if (argv.size() < 2) return {};
  std::string line = "ejecta";
  for (std::size_t i = 1; i < argv.size(); ++i) line += " " + shell_word(argv[i]);
  return line;
}

// Each adds one subcommand to `app`. Keep this list in sync with main.cpp's.
std::vector<Subcommand> add_extra_subcommands(CLI::App& app);

}  // namespace ejecta::cli
