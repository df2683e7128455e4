// The runs of `ejecta sweep`: child processes, their resource usage, their outcomes, and the
// progress bar (sweep_runs.hpp).
#include "sweep_runs.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "ejecta/core/interrupt.hpp"
#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/tools/process.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/tools/verification/checks.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/log.hpp"


namespace ejecta::cli::sweep {

namespace {

using Clock = std::chrono::steady_clock;

std::string trim_line(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// Starts `argv` (argv[0] is the program) with stdin from /dev/null and stdout and stderr into
// `log`. Throws sdk::RuntimeError when the process cannot be started.
pid_t spawn_run(const fs::path& exe, const std::vector<std::string>& argv, const fs::path& log) {
  const pid_t pid = core::spawn_logged(exe, argv, log, nullptr, false, /*own_group=*/true);
  if (pid < 0)
    throw sdk::RuntimeError("cannot start " + exe.string() + " (log " + log.string() + "): " + std::strerror(-pid));
  return pid;
}

// Why a failed run stopped, from its log: the first error line (a run's "[error] run failed:
// ...", or the first of the loader's located "file:line:col: error: ..." lines, which end with a
// count), else the last line.
std::string failure_reason(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  std::string line, last, first_error;
  while (std::getline(in, line)) {
    const std::string t = trim_line(line);
    if (t.empty()) continue;
    last = t;
    if (first_error.empty() && (t.rfind("[error]", 0) == 0 || t.find("error: ") != std::string::npos)) first_error = t;
  }
  std::string why = first_error.empty() ? last : first_error;
  if (why.size() > 300) why = why.substr(0, 297) + "...";
  return why;
}

std::optional<json> read_json(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  json j = json::parse(ss.str(), nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

// The --verify check of a finished run, in process: its metrics, or why there are none.
void verify_run(Run& r, const OutcomeOptions& o) {
  try {
    const core::verification::CheckResult c = core::verification::run_check(o.verify_problem, r.dir, *o.loader);
    for (const auto& m : c.metrics) r.verify.emplace_back(m.name, m.value);
  } catch (const std::exception& e) {
    r.verify_status = std::string("verify ") + o.verify_problem + " failed: " + e.what();
  }
}

// VALUE from the last record of PASS.json; "" on success, else the failure.
std::string read_pass_value(Run& r, const OutcomeOptions& o) {
  const ValueName& v = o.value;
  const fs::path file = r.dir / "analysis" / (v.pass + ".json");
  const auto doc = read_json(file);
  if (!doc || !doc->is_object() || !doc->contains("records") || !(*doc)["records"].is_array() ||
      (*doc)["records"].empty())
    return "failed: no record of analysis pass '" + v.pass + "' in " + file.string() +
           (doc ? "" : " (missing or not JSON)") + " (log " + r.log.string() + ")";
  const json& last = (*doc)["records"].back();
  if (!last.is_object() || !last.contains(v.value)) {
    std::vector<std::string> names;
    if (last.is_object())
      for (const auto& [k, val] : last.items())
        if (val.is_number() || val.is_null()) names.push_back(k);
    return "failed: the last record in " + file.string() + " has no value '" + v.value + "' (it has: " +
           core::join(names) + ")";
  }
  if (!last[v.value].is_number())
    return "failed: " + v.pass + "." + v.value + " is null (not a finite number) in the last record of " +
           file.string();
  r.value = last[v.value].get<double>();
  if (doc->contains("units") && (*doc)["units"].is_object() && (*doc)["units"].contains(v.value) &&
      (*doc)["units"][v.value].is_string())
    r.value_unit = (*doc)["units"][v.value].get<std::string>();
  if (v.pass == "bound-mass")
    for (const auto& extra : o.bound_mass_extras)
      if (extra != v.value && last.contains(extra) && last[extra].is_number()) r.extras[extra] = last[extra].get<double>();
  return "";
}

}  // namespace

fs::path self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("/proc/self/exe") : p;
}

std::string value_text(double value, const std::string& unit) {
  return sdk::format_number(value, 4) + (unit.empty() || unit == "1" ? std::string() : " " + unit);
}

std::string seconds_text(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.1f s" : "%.0f s", s);
  return buf;
}

std::optional<double> energy_drift_of(const fs::path& diagnostics_csv) {
  std::ifstream in(diagnostics_csv, std::ios::binary);
  if (!in) return std::nullopt;
  std::string header, line, first, last;
  if (!std::getline(in, header)) return std::nullopt;
  while (std::getline(in, line)) {
    if (trim_line(line).empty()) continue;
    if (first.empty()) first = line;
    last = line;
  }
  if (first.empty()) return std::nullopt;
  const std::vector<std::string> names = split(trim_line(header), ',');
  auto column = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names.begin());
  };
  auto cell = [](const std::string& row, std::size_t c) -> std::optional<double> {
    const std::vector<std::string> cells = split(trim_line(row), ',');
    if (c >= cells.size()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(cells[c].c_str(), &end);
    if (end == cells[c].c_str()) return std::nullopt;
    return v;
  };
  double scale = 0.0;
  for (const char* name : {"e_kin", "e_int", "e_pot"}) {
    const auto c = column(name);
    if (!c) return std::nullopt;
    const auto v = cell(first, *c);
    if (!v) return std::nullopt;
    scale += std::abs(*v);
  }
  const auto c = column("e_tot");
  if (!c) return std::nullopt;
  const auto e0 = cell(first, *c), e1 = cell(last, *c);
  if (!e0 || !e1 || !(scale > 0.0) || !std::isfinite(scale)) return std::nullopt;
  return std::abs(*e1 - *e0) / scale;
}

void read_outcome(Run& r, const OutcomeOptions& o) {
  if (const auto m = read_json(r.dir / "manifest.json"); m && m->is_object()) {
    if (m->contains("steps") && (*m)["steps"].is_number_integer()) r.steps = (*m)["steps"].get<std::int64_t>();
    if (m->contains("timings_s")) r.timings = (*m)["timings_s"];
  }
  if (r.exit_code != 0) {
    if (const auto m = read_json(r.dir / "manifest.json");
        m && m->is_object() && m->value("status", std::string()) == "interrupted") {
      // Ended cleanly on a signal (interrupt.hpp): its last checkpoint continues it.
      const std::string why = m->contains("end") ? (*m)["end"].value("reason", std::string()) : std::string();
      r.status = "interrupted" + (why.empty() ? std::string() : ": " + why) + " (the same sweep with --resume " +
                 "continues it from its checkpoint in " + r.dir.string() + ")";
      return;
    }
    const std::string why = failure_reason(r.log);
    r.status = (r.exit_code > 128 ? "failed: killed by signal " + std::to_string(r.exit_code - 128)
                                  : "failed: exit " + std::to_string(r.exit_code)) +
               (why.empty() ? "" : ": " + why) + " (log " + r.log.string() + ")";
    return;
  }
  if (const auto d = energy_drift_of(r.dir / "diagnostics.csv")) r.energy_drift = *d;
  if (!o.verify_problem.empty()) verify_run(r, o);
  if (o.value.from_verify()) {
    if (!r.verify_status.empty()) {
      r.status = "failed: " + r.verify_status;
      return;
    }
    const auto it = std::find_if(r.verify.begin(), r.verify.end(),
                                 [&](const auto& m) { return m.first == o.value.value; });
    if (it == r.verify.end() || !std::isfinite(it->second)) {
      r.status = "failed: verify " + o.verify_problem + " gave no finite " + o.value.value;
      return;
    }
    r.value = it->second;
  } else if (std::string failure = read_pass_value(r, o); !failure.empty()) {
    r.status = std::move(failure);
    return;
  }
  r.ok = true;
  r.status = r.verify_status.empty() ? "ok" : "ok; " + r.verify_status;
  // --resume: where the result came from, and a cost that is incomplete.
  if (r.reused) r.status += " (finished by an earlier sweep)";
  else if (r.continued) r.status += " (continued from a checkpoint: " + std::to_string(r.piece_costs.size()) + " pieces)";
  if (r.unmeasured_pieces > 0)
    r.status += "; the cost of " + std::to_string(r.unmeasured_pieces) +
                " piece(s) whose sweep was killed is not in the times";
}

// ---- the progress bar -----------------------------------------------------------------------

ProgressBar::ProgressBar(bool enabled, std::size_t total)
    : enabled_(enabled), tty_(isatty(STDERR_FILENO) == 1), total_(total), start_(Clock::now()) {}

void ProgressBar::line(const std::string& text) {
  if (!enabled_) return;
  if (tty_ && drawn_) std::cerr << "\r\033[K";
  std::cerr << text << "\n";
  drawn_ = false;
}

void ProgressBar::draw(std::size_t done, std::size_t running) {
  if (!enabled_ || total_ == 0) return;
  done_ = done;
  running_ = running;
  const double f = double(done) / double(total_);
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  constexpr int width = 30;
  std::string bar(static_cast<std::size_t>(f * width), '#');
  bar.resize(width, '.');
  char text[200];
  const int n = std::snprintf(text, sizeof text, "sweep: [%s] %3.0f%% %zu/%zu runs", bar.c_str(), 100 * f, done,
                              total_);
  std::string s(text, static_cast<std::size_t>(std::max(0, n)));
  if (running) s += ", " + std::to_string(running) + " running";
  s += ", " + seconds_text(elapsed);
  if (done > 0 && done < total_) s += ", ETA " + seconds_text(elapsed * double(total_ - done) / double(done));
  if (tty_) {
    std::cerr << "\r\033[K" << s << std::flush;
    drawn_ = true;
  } else {
    std::cerr << s << "\n";
  }
}

void ProgressBar::finish() {
  if (enabled_ && tty_ && drawn_) std::cerr << "\n" << std::flush;
  drawn_ = false;
}

// ---- the runs -------------------------------------------------------------------------------

namespace {

// Files of an earlier sweep into the same folder must not pass for this run's results: the
// `stale` files, and every snapshot and checkpoint (a rerun that writes fewer snapshots would
// otherwise leave the old last one, which `--verify` reads, in place). Only files Ejecta names
// so are removed; anything else in the folder is the user's.
void clear_earlier_results(const fs::path& dir, const std::vector<fs::path>& stale) {
  std::error_code ec;
  for (const auto& f : stale) fs::remove(dir / f, ec);
  std::vector<fs::path> outputs;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    const bool ours = (name.rfind("snapshot_", 0) == 0 && (ext == ".h5" || ext == ".xmf")) ||
                      (name.rfind("checkpoint_", 0) == 0 && ext == ".h5") || name == "snapshots.xmf";
    if (ours) outputs.push_back(e.path());
  }
  for (const auto& f : outputs) fs::remove(f, ec);
}

// What makes a run this run, for --resume: its argv without the binary, the thread count and
// the console options (a run may continue with other threads).
json run_key(const std::vector<std::string>& argv) {
  json key = json::array();
  for (std::size_t i = 1; i < argv.size(); ++i) {
    if (argv[i] == "--threads") {
      ++i;
      continue;
    }
    if (argv[i] != "--quiet" && argv[i] != "--overwrite") key.push_back(argv[i]);
  }
  return key;
}

// The last checkpoint in a run's folder (checkpoint_NNNNNNNN.h5: the names sort by step).
std::optional<fs::path> last_checkpoint(const fs::path& dir) {
  std::optional<fs::path> last;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".h5" && e.is_regular_file(ec) &&
        (!last || name > last->filename().string()))
      last = e.path();
  }
  return last;
}

// The record of a run's pieces: written when a piece starts ("open") and when it ends, so that a
// sweep killed while the piece ran leaves the settings the folder holds.
void write_record(const Run& r, bool open) {
  json j;
  j["key"] = run_key(r.argv);
  j["pieces"] = r.piece_costs;
  j["unmeasured_pieces"] = r.unmeasured_pieces + (open ? 1 : 0);
  j["open"] = open;
  io::write_text_atomic(r.record, j.dump(1) + "\n");
}

enum class Resume { fresh, reuse, restart };

// --resume: what an earlier sweep left for run r. Sets r's earlier pieces and, for a restart,
// `checkpoint`.
Resume plan_resume(Run& r, fs::path& checkpoint) {
  r.piece_costs = json::array();
  r.unmeasured_pieces = 0;
  const auto record = read_json(r.record);
  if (!record || !record->is_object() || record->value("key", json()) != run_key(r.argv) ||
      !(*record)["pieces"].is_array())
    return Resume::fresh;
  const json pieces = (*record)["pieces"];
  const int unmeasured = record->value("unmeasured_pieces", 0);
  const bool open = record->value("open", false);
  const auto manifest = read_json(r.dir / "manifest.json");
  const std::string status =
      manifest && manifest->is_object() ? manifest->value("status", std::string()) : std::string();
  const bool last_ok = !pieces.empty() && pieces.back().value("exit_code", -1) == 0;
  if (status == "finished" && last_ok && !open) {
    r.piece_costs = pieces;
    r.unmeasured_pieces = unmeasured;
    return Resume::reuse;
  }
  if (status == "finished" || status == "failed") return Resume::fresh;  // ended, not to be continued
  if (const auto c = last_checkpoint(r.dir)) {
    checkpoint = *c;
    r.piece_costs = pieces;
    r.unmeasured_pieces = unmeasured;
    return Resume::restart;
  }
  return Resume::fresh;
}

// The run's cost so far: its earlier pieces (wall and CPU time add up, memory is the largest).
void add_earlier_pieces(Run& r) {
  double wall = 0, cpu = 0, rss = 0;
  for (const auto& p : r.piece_costs) {
    wall += p.value("wall_s", 0.0);
    cpu += p.value("cpu_s", 0.0);
    rss = std::max(rss, p.value("max_rss_mib", 0.0));
  }
  r.wall_s = (std::isfinite(r.wall_s) ? r.wall_s : 0.0) + wall;
  r.cpu_s = (std::isfinite(r.cpu_s) ? r.cpu_s : 0.0) + cpu;
  r.max_rss_mib = std::max(std::isfinite(r.max_rss_mib) ? r.max_rss_mib : 0.0, rss);
}

}  // namespace

void run_all(std::vector<Run>& runs, const std::vector<std::size_t>& order, int jobs,
             const std::vector<fs::path>& stale, ProgressBar& bar,
             const std::function<void(Run&, std::size_t)>& finished, bool resume) {
  const fs::path exe = self_exe();
  struct Running {
    pid_t pid;
    std::size_t run;
    Clock::time_point start;
  };
  std::vector<Running> running;
  std::size_t next = 0, done = 0;
  int passed_on = 0;  // the stop signal handed to the running runs (interrupt.hpp), once
  while (next < order.size() || !running.empty()) {
    // A stop signal: each running run gets it once (it ends at a step with a checkpoint), no
    // new run starts, and the sweep waits for the running ones, then writes what finished.
    if (const int sig = core::stop_signal(); sig != 0 && passed_on == 0) {
      passed_on = sig;
      for (const Running& c : running) ::kill(c.pid, sig);
      for (; next < order.size(); ++next) {
        Run& r = runs[order[next]];
        r.status = "not run: the sweep was interrupted by " + core::signal_name(sig);
        finished(r, ++done);
      }
    }
    while (static_cast<int>(running.size()) < jobs && next < order.size()) {
      Run& r = runs[order[next]];
      fs::path checkpoint;
      const Resume plan = resume ? plan_resume(r, checkpoint) : Resume::fresh;
      if (plan == Resume::reuse) {
        // Finished by an earlier sweep with these settings: read, not run.
        r.reused = true;
        r.exit_code = 0;
        add_earlier_pieces(r);
        finished(r, ++done);
        ++next;
        continue;
      }
      std::vector<std::string> argv = r.argv;
      if (plan == Resume::restart) {
        // Continue from the checkpoint: the folder's snapshots and diagnostics are the run's own.
        r.continued = true;
        std::replace(argv.begin(), argv.end(), std::string("--overwrite"), std::string("--restart"));
        argv.insert(std::find(argv.begin(), argv.end(), std::string("--restart")) + 1, checkpoint.string());
      } else {
        r.piece_costs = json::array();
        r.unmeasured_pieces = 0;
        clear_earlier_results(r.dir, stale);
      }
      try {
        if (!r.record.empty()) write_record(r, /*open=*/true);
        running.push_back({spawn_run(exe, argv, r.log), order[next], Clock::now()});
      } catch (const sdk::RuntimeError& e) {
        r.status = std::string("failed: ") + e.what();
        finished(r, ++done);
      }
      ++next;
    }
    if (running.empty()) continue;
    int status = 0;
    struct rusage usage {};
    // Any child: the runs are this process's only children while the sweep waits. Polled every
    // 50 ms (the bar ticks on a terminal, and a stop signal is seen while runs go on).
    const pid_t pid = ::wait4(-1, &status, WNOHANG, &usage);
    if (pid == 0) {
      if (bar.ticking()) bar.draw(done, running.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw sdk::RuntimeError(std::string("waiting for the runs: ") + std::strerror(errno));
    }
    const auto it = std::find_if(running.begin(), running.end(), [&](const Running& c) { return c.pid == pid; });
    if (it == running.end()) continue;
    Run& r = runs[it->run];
    r.wall_s = std::chrono::duration<double>(Clock::now() - it->start).count();
    r.cpu_s = double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec) + double(usage.ru_stime.tv_sec) +
              1e-6 * double(usage.ru_stime.tv_usec);
    r.max_rss_mib = double(usage.ru_maxrss) / 1024.0;  // Linux: KiB
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    running.erase(it);
    if (!r.record.empty()) {
      const json piece_cost{{"wall_s", r.wall_s}, {"cpu_s", r.cpu_s}, {"max_rss_mib", r.max_rss_mib},
                            {"exit_code", r.exit_code}};
      json earlier = r.piece_costs;
      add_earlier_pieces(r);
      earlier.push_back(piece_cost);
      r.piece_costs = std::move(earlier);
      try {
        write_record(r, /*open=*/false);
      } catch (const sdk::RuntimeError& e) {
        sdk::log::warn(std::string("sweep: ") + e.what());
      }
    }
    finished(r, ++done);
    bar.draw(done, running.size());
  }
  bar.finish();
}

}  // namespace ejecta::cli::sweep
