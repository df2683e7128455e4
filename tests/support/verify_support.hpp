#pragma once
// Helpers for tests that run `ejecta verify PROBLEM RUN_DIR --json` and read its metrics.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace ejecta::test {

// The checker's JSON; expects exit code `expected_exit` (-1: either 0 or 1).
inline nlohmann::json verify_json(const std::string& problem, const std::filesystem::path& out,
                                  int expected_exit = 0, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"verify", problem, out.string(), "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const CommandResult check = run_cli(args);
  if (expected_exit >= 0) EXPECT_EQ(check.exit_code, expected_exit) << check.out << check.err;
  const auto start = check.out.find('{');
  if (start == std::string::npos) {
    ADD_FAILURE() << "no JSON from ejecta verify: " << check.out << check.err;
    return {};
  }
  return nlohmann::json::parse(check.out.substr(start));
}

// The value of the named metric (a test failure if it is missing).
inline double metric(const nlohmann::json& j, const std::string& name) {
  for (const auto& m : j.at("metrics"))
    if (m.at("name") == name) return m.at("value").get<double>();
  ADD_FAILURE() << "no metric " << name << " in " << j.dump();
  return 0;
}

}  // namespace ejecta::test
