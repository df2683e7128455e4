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

// Runs scenarios/verification/SCENARIO with --set overrides into scratch_dir()/OUT (OUT defaults
// to the problem's name), then its checker; returns the checker's JSON.
inline nlohmann::json run_and_verify(const std::string& scenario, const std::string& problem,
                                     const std::vector<std::string>& sets, int expected_exit = 0,
                                     const std::string& out_name = "") {  // expected_exit -1: either
  const std::filesystem::path out = scratch_dir() / (out_name.empty() ? problem : out_name);
  std::vector<std::string> args{"run", source_path("scenarios/verification/" + scenario).string(), "--out",
                                out.string(), "--overwrite"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const CommandResult run = run_cli(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return verify_json(problem, out, expected_exit);
}

// The Sod tube at n particles per unit length on the left; the cross-section scales with the
// spacing (16 left spacings) so that the kernels always fit the periodic box.
inline std::vector<std::string> sod_at(int n) {
  const double w = 16.0 / n;
  auto vec = [](double a, double b) {
    return "[" + std::to_string(a) + "," + std::to_string(b) + "," + std::to_string(b) + "]";
  };
  return {"bodies.left.nodes_across=" + std::to_string(n), "bodies.right.nodes_across=" + std::to_string(n / 2),
          "bodies.left.size=" + vec(1, w), "bodies.right.size=" + vec(1, w), "domain.lower=" + vec(-1, -w / 2),
          "domain.upper=" + vec(1, w / 2)};
}

}  // namespace ejecta::test
