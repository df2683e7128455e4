#pragma once
// The runs of `ejecta sweep` (sweep_command.cpp): each one an `ejecta run` child process, started
// with posix_spawn (no shell), at most --jobs at a time, reaped with wait4() so that its own
// resource usage comes back with it (CPU time ru_utime + ru_stime, peak resident memory
// ru_maxrss; the child's children, if any, are included). A progress bar across the runs on
// stderr. When a run ends, its outcome is read: steps and timings from manifest.json, the
// tabulated value from the last record of analysis/PASS.json (or from the --verify check),
// the energy drift from diagnostics.csv, and the --verify check's metrics, in process
// (core/tools/include/ejecta/tools/verification/checks.hpp).
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ejecta::core {
class PluginLoader;
}

namespace ejecta::cli::sweep {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // sweep.json keeps the order its keys are written in

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What a sweep tabulates: VALUE of analysis pass PASS, or (pass "verify") a metric of the
// --verify check.
struct ValueName {
  std::string pass, value;
  bool from_verify() const { return pass == "verify"; }
  std::string text() const { return pass + "." + value; }
};

struct Run {
  std::size_t index = 0;           // grid point; the extra reference run: the grid's size
  std::string name;                // run_NN, or run_ref for the extra reference run
  std::vector<std::string> texts;  // each varied key's value as written
  std::vector<double> xs;          // each varied key's SI value in the resolved scenario (NaN: not a number)
  bool is_reference = false;       // the reference run: a grid point, or the extra run
  bool extra = false;              // the reference run when it is no grid point
  fs::path dir, log;
  std::vector<std::string> argv;   // argv[0] is this binary
  // --resume: the record of this run's pieces beside its log (run_NN.pieces.json), the pieces
  // an earlier sweep measured, and whether this sweep only read the run or continued it.
  fs::path record;
  json piece_costs = json::array();  // {wall_s, cpu_s, max_rss_mib, exit_code} of each earlier piece
  int unmeasured_pieces = 0;
  bool reused = false, continued = false;
  std::string status = "not run";
  bool ok = false;
  int exit_code = -1;
  double x = kNaN;                 // the first key's SI value, or its value's index when not a number
  double value = kNaN;
  std::string value_unit;          // from PASS.json's units
  std::map<std::string, double> extras;  // bound_fraction_of_target, bound_mass
  std::int64_t steps = -1;
  json timings = nullptr;          // the manifest's timings_s
  double wall_s = kNaN;            // the process's wall time, as the sweep measured it
  double cpu_s = kNaN;             // the process's user + system CPU time (wait4)
  double max_rss_mib = kNaN;       // the process's peak resident memory (wait4's ru_maxrss)
  double energy_drift = kNaN;      // |E_tot(end) - E_tot(0)| / (|E_kin(0)| + |E_int(0)| + |E_pot(0)|)
  std::vector<std::pair<std::string, double>> verify;  // the --verify check's metrics, in its order
  std::string verify_status;       // "": checked; else why not
  double reference_error = kNaN;   // |value - value of the reference run|
  double cost = kNaN, error = kNaN;  // the Pareto plot's axes
  bool pareto = false;             // on the Pareto front (the reference run never is)
};

// What is read when a run ends.
struct OutcomeOptions {
  ValueName value;
  std::string verify_problem;                   // "": no check
  core::PluginLoader* loader = nullptr;         // for the check (it loads the run's resolved.yaml)
  std::vector<std::string> bound_mass_extras;   // values of bound-mass tabulated beside the chosen one
};

// steps and timings from the manifest (a failed run writes one too), the energy drift, the
// check, then the value. Sets status and ok.
void read_outcome(Run& r, const OutcomeOptions& o);

// |E_tot(end) - E_tot(0)| / (|E_kin(0)| + |E_int(0)| + |E_pot(0)|) from a diagnostics.csv (the
// scale of analysis.conservation's energy_drift); nullopt when the file or its columns are
// missing, it has no row, or the scale is 0.
std::optional<double> energy_drift_of(const fs::path& diagnostics_csv);

// "0.63", "41 km/s".
std::string value_text(double value, const std::string& unit);
std::string seconds_text(double s);

// A progress bar across the runs on stderr, with the one line per finished run above it: on a
// terminal the bar is redrawn in place (and ticks while runs are going); otherwise (a log) it is
// printed once after each finished run's line.
class ProgressBar {
 public:
  ProgressBar(bool enabled, std::size_t total);
  bool ticking() const { return enabled_ && tty_; }
  void line(const std::string& text);           // a finished run's line, above the bar
  void draw(std::size_t done, std::size_t running);
  void finish();                                // leaves the last bar on its own line

 private:
  bool enabled_, tty_;
  std::size_t total_, done_ = 0, running_ = 0;
  std::chrono::steady_clock::time_point start_;
  bool drawn_ = false;
};

// Runs runs[order[0]], runs[order[1]], ..., at most `jobs` at a time. `finished(run, count)` is
// called as each one ends (its wall, CPU and memory set, the outcome not yet read). Before a
// run starts, the files `stale` (relative to its folder) and every snapshot and checkpoint in
// it are removed, so that an earlier sweep's results in the same folder cannot pass for this
// run's.
//
// With `resume`, each run is first matched with what an earlier sweep left in its folder, by its
// record (run_NN.pieces.json: the run's settings, its argv without the binary, --threads and
// --quiet, and each piece's wall and CPU time and memory). A run that finished with the same
// settings is not run again: its outcome is read and its cost is that of its pieces. One that
// was interrupted (a signal, or the sweep killed) continues from the last checkpoint in its
// folder (`--restart`), and its cost adds up the pieces; a piece whose sweep was killed before it
// ended is counted in `unmeasured_pieces`. Anything else starts afresh.
void run_all(std::vector<Run>& runs, const std::vector<std::size_t>& order, int jobs,
             const std::vector<fs::path>& stale, ProgressBar& bar,
             const std::function<void(Run&, std::size_t)>& finished, bool resume = false);

// The binary this process runs, so that each run is exactly this build.
fs::path self_exe();

}  // namespace ejecta::cli::sweep
