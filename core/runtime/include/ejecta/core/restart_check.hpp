#pragma once
// What a restart may change (issue 22, item 2). A checkpoint carries the resolved scenario of
// the run that wrote it (io/checkpoint.hpp, the text "resolved_yaml"); `--restart` compares it,
// leaf by leaf, with the resolved scenario asking to continue it. The end of the run, the
// threads, the output, the checkpoint cadence and the analysis passes' cadence may change;
// anything else (a body, a material, a solver, a kernel, the time-step criteria, the speed of the
// impact) would continue one scene's particles as another's, and is refused with every
// differing key and both values.
#include <filesystem>
#include <string>
#include <vector>

namespace ejecta::core {

struct Scenario;

struct ScenarioChange {
  std::string key;                 // "bodies.target.nodes_across", "physics.hydro.solver"
  std::string checkpoint, now;     // the values as YAML text; "(absent)" where a side lacks the key
};

// Every leaf (scalar, null, or element of a sequence as KEY[i]) that differs between two
// resolved scenarios, in the order of `now_yaml` (keys only in the checkpoint's last).
std::vector<ScenarioChange> scenario_changes(const std::string& checkpoint_yaml, const std::string& now_yaml);

// Whether a continuation may change `key`: run.end_time, run.max_steps, run.threads,
// run.restart, run.checkpoint_every, anything under output., and under analysis.PASS. the
// cadence (at, every_time, every_steps) and the steady stop (stop_when_steady, steady_tolerance,
// steady_over) of a pass both sides have.
bool may_change_on_restart(const std::string& key);

// Reads the checkpoint's state (io::read_checkpoint_state: its header and checksum checked) and
// compares its resolved scenario with `scenario`'s. Throws sdk::InputError naming every key that
// may not change, with both values, and how to go on; returns the changes that may be made (for
// the manifest). A checkpoint without a resolved scenario (none is written without one) is
// refused too.
std::vector<ScenarioChange> check_restart(const std::filesystem::path& checkpoint, const Scenario& scenario);

}  // namespace ejecta::core
