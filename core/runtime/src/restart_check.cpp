// What a restart may change (restart_check.hpp).
#include "ejecta/core/restart_check.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "ejecta/core/io/checkpoint.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::core {

namespace {

using Leaves = std::vector<std::pair<std::string, std::string>>;  // in document order

void flatten(const YAML::Node& node, const std::string& key, Leaves& out) {
  if (node.IsMap()) {
    if (node.size() == 0) out.emplace_back(key, "{}");
    for (const auto& kv : node) flatten(kv.second, key.empty() ? kv.first.Scalar() : key + "." + kv.first.Scalar(), out);
  } else if (node.IsSequence()) {
    if (node.size() == 0) out.emplace_back(key, "[]");
    for (std::size_t i = 0; i < node.size(); ++i) flatten(node[i], key + "[" + std::to_string(i) + "]", out);
  } else if (node.IsNull()) {
    out.emplace_back(key, "~");
  } else {
    out.emplace_back(key, node.Scalar());
  }
}

Leaves leaves_of(const std::string& yaml, const char* what) {
  Leaves out;
  try {
    flatten(YAML::Load(yaml), "", out);
  } catch (const YAML::Exception& e) {
    throw sdk::InputError(std::string("cannot read the resolved scenario of ") + what + ": " + e.what());
  }
  return out;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::vector<ScenarioChange> scenario_changes(const std::string& checkpoint_yaml, const std::string& now_yaml) {
  const Leaves before = leaves_of(checkpoint_yaml, "the checkpoint"), after = leaves_of(now_yaml, "this run");
  std::map<std::string, std::string> old_values(before.begin(), before.end());
  std::set<std::string> seen;
  std::vector<ScenarioChange> changes;
  for (const auto& [key, value] : after) {
    seen.insert(key);
    const auto it = old_values.find(key);
    if (it == old_values.end()) changes.push_back({key, "(absent)", value});
    else if (it->second != value) changes.push_back({key, it->second, value});
  }
  for (const auto& [key, value] : before)
    if (!seen.count(key)) changes.push_back({key, value, "(absent)"});
  return changes;
}

bool may_change_on_restart(const std::string& key) {
  static const std::set<std::string> run_keys{"run.end_time", "run.max_steps", "run.threads", "run.restart",
                                              "run.checkpoint_every"};
  if (run_keys.count(key) || starts_with(key, "output.")) return true;
  if (starts_with(key, "analysis.")) {
    const auto dot = key.find('.', 9);
    if (dot == std::string::npos) return false;  // a pass added or removed as a whole
    static const std::set<std::string> cadence{"at", "every_time", "every_steps", "stop_when_steady",
                                               "steady_tolerance", "steady_over"};
    return cadence.count(key.substr(dot + 1)) > 0;
  }
  return false;
}

std::vector<ScenarioChange> check_restart(const std::filesystem::path& checkpoint, const Scenario& scenario) {
  const io::CheckpointState state = io::read_checkpoint_state(checkpoint);
  const auto it = state.texts.find("resolved_yaml");
  if (it == state.texts.end() || it->second.empty())
    throw sdk::InputError("cannot restart from " + checkpoint.string() +
                          ": it does not record the scenario that wrote it, so nothing says it is this scene");
  // A pass whose cadence differs is fine, one that appears or vanishes is not: the checkpoint's
  // pass states are restored by position. may_change_on_restart cannot see that from one key.
  auto passes = [](const std::string& yaml, const char* what) {
    std::set<std::string> out;
    for (const auto& [key, value] : leaves_of(yaml, what))
      if (starts_with(key, "analysis.")) out.insert(key.substr(9, key.find('.', 9) - 9));
    return out;
  };
  const std::set<std::string> before = passes(it->second, "the checkpoint"),
                              after = passes(scenario.resolved_yaml, "this run");
  auto pass_on_both_sides = [&](const std::string& key) {
    if (!starts_with(key, "analysis.")) return true;
    const std::string pass = key.substr(9, key.find('.', 9) - 9);
    return before.count(pass) && after.count(pass);
  };
  std::vector<ScenarioChange> allowed, refused;
  for (auto& c : scenario_changes(it->second, scenario.resolved_yaml))
    (may_change_on_restart(c.key) && pass_on_both_sides(c.key) ? allowed : refused).push_back(std::move(c));
  if (!refused.empty()) {
    std::string text = "cannot restart from " + checkpoint.string() + ": it was written by a different scene; " +
                       std::to_string(refused.size()) + (refused.size() == 1 ? " key differs" : " keys differ") +
                       " (checkpoint -> this run):";
    constexpr std::size_t shown = 20;
    for (std::size_t i = 0; i < std::min(shown, refused.size()); ++i)
      text += "\n  " + refused[i].key + ": " + refused[i].checkpoint + " -> " + refused[i].now;
    if (refused.size() > shown) text += "\n  ... and " + std::to_string(refused.size() - shown) + " more";
    text += "\nA continuation may change only the end (run.end_time, run.max_steps), run.threads, "
            "run.checkpoint_every, output.* and the analysis passes' cadence. Start a new run for another scene "
            "(without --restart), or restart with the checkpoint's own settings: its resolved.yaml.";
    throw sdk::InputError(text);
  }
  return allowed;
}

}  // namespace ejecta::core
