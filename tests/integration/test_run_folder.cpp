// One run per output folder, and runs that end cleanly on a signal (issue 22, items 1 and 3):
// a second run into a folder in use is refused; a folder holding an earlier run's results is
// refused unless --overwrite (which removes that run's files and keeps the user's) or --restart;
// SIGTERM ends a run at the end of a step with a checkpoint, the manifest's status
// "interrupted", the reason in run.log and exit 128 + 15, and the checkpoint continues it; a
// second signal ends it at once.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

#include "snapshot_bytes.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {

// A gravity-only collapse held to a step of 0.01 s: minutes of steps, a few ms each.
std::vector<std::string> long_run(const fs::path& out) {
  return {"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--quiet", "--threads", "1",
          "--out", out.string(), "--set", "bodies.sphere.nodes_across=10", "--set", "timestep.dt_max=0.01 s"};
}

std::vector<std::string> short_run(const fs::path& out, const std::string& steps) {
  return {"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--quiet", "--threads", "1",
          "--out", out.string(), "--set", "bodies.sphere.nodes_across=8", "--set", "run.max_steps=" + steps,
          "--set", "output.snapshot_every=0.01 t_ff"};
}

nlohmann::json manifest(const fs::path& dir) { return nlohmann::json::parse(read_text(dir / "manifest.json")); }

// Waits until `ready` holds (true) or the child ends or 60 s pass (false).
template <class F>
bool wait_for(pid_t pid, F ready) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (ready()) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// The run is in its time loop: the manifest (written whole, under its final name, at the start
// of the loop) says "running".
bool running(const fs::path& dir) {
  return fs::exists(dir / "manifest.json") && manifest(dir)["status"] == "running";
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

// The run's last snapshot (the names sort by index).
fs::path last(const fs::path& dir) {
  std::vector<fs::path> s;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().starts_with("snapshot_") && e.path().extension() == ".h5") s.push_back(e.path());
  std::sort(s.begin(), s.end());
  return s.back();
}

std::vector<fs::path> checkpoints(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().starts_with("checkpoint_")) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(RunFolder, ASecondRunIntoAFolderInUseIsRefused) {
  const fs::path dir = scratch_dir() / "out";
  const pid_t first = spawn_cli(long_run(dir));
  ASSERT_GT(first, 0);
  ASSERT_TRUE(wait_for(first, [&] { return running(dir); })) << "the first run did not get going";
  const std::string before = read_text(dir / "resolved.yaml");
  const CommandResult second = run_cli(short_run(dir, "2"));
  EXPECT_EQ(second.exit_code, 2) << show(second);
  EXPECT_NE(second.err.find("another ejecta run (process " + std::to_string(first) + ") is writing to this folder"),
            std::string::npos)
      << second.err;
  EXPECT_NE(second.err.find("--out"), std::string::npos) << "names the option";
  EXPECT_EQ(read_text(dir / "resolved.yaml"), before) << "the refused run changed the folder";

  // The kernel releases the lock when the holder dies, however it dies.
  ::kill(first, SIGKILL);
  wait_exit(first);
  const CommandResult third = run_cli([&] {
    auto a = short_run(dir, "2");
    a.push_back("--overwrite");
    return a;
  }());
  EXPECT_EQ(third.exit_code, 0) << show(third);
}

TEST(RunFolder, AnEarlierRunsResultsAreKeptUnlessOverwriteOrRestart) {
  const fs::path dir = scratch_dir() / "out";
  ASSERT_EQ(run_cli(short_run(dir, "12")).exit_code, 0);
  std::ofstream(dir / "notes.txt") << "the user's own file";
  const std::string first_manifest = read_text(dir / "manifest.json");
  ASSERT_TRUE(fs::exists(dir / "snapshot_0003.h5"));

  // Refused, and nothing changed.
  const CommandResult again = run_cli(short_run(dir, "2"));
  EXPECT_EQ(again.exit_code, 2) << show(again);
  EXPECT_NE(again.err.find("holds the results of an earlier run (manifest.json: status finished, step 12"),
            std::string::npos)
      << again.err;
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(read_text(dir / "manifest.json"), first_manifest);

  // --overwrite: the earlier run's files go (a later snapshot the new run does not write), the
  // user's stay.
  auto args = short_run(dir, "2");
  args.push_back("--overwrite");
  const CommandResult over = run_cli(args);
  ASSERT_EQ(over.exit_code, 0) << show(over);
  EXPECT_FALSE(fs::exists(dir / "snapshot_0003.h5")) << "an earlier run's snapshot was left beside the new ones";
  EXPECT_EQ(read_text(dir / "notes.txt"), "the user's own file");
  EXPECT_EQ(manifest(dir)["steps"], 2);
  EXPECT_NE(read_text(dir / "run.log").find("--overwrite: removed"), std::string::npos);
}

TEST(RunFolder, SigtermEndsTheRunAtAStepWithACheckpointThatContinuesIt) {
  const fs::path dir = scratch_dir() / "out";
  const pid_t pid = spawn_cli(long_run(dir));
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(pid, [&] { return running(dir); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // a few steps in
  ::kill(pid, SIGTERM);
  const int status = wait_exit(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by the signal itself, not at the end of a step";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const auto m = manifest(dir);
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_EQ(m["end"]["reason"], "interrupted by SIGTERM");
  const std::string log = read_text(dir / "run.log");
  EXPECT_NE(log.find("interrupted by SIGTERM at step"), std::string::npos) << log;
  const auto saved = checkpoints(dir);
  ASSERT_EQ(saved.size(), 1u) << "one checkpoint, of the step the run stopped at";
  const std::int64_t stopped = m["steps"];
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%08lld.h5", static_cast<long long>(stopped));
  EXPECT_EQ(saved.front().filename().string(), name);

  // It continues from there, to the state of a run that was never interrupted, bit for bit.
  const std::string until = "run.max_steps=" + std::to_string(stopped + 3);
  auto args = long_run(dir);
  args.insert(args.end(), {"--restart", saved.front().string(), "--set", until});
  const CommandResult more = run_cli(args);
  ASSERT_EQ(more.exit_code, 0) << show(more);
  EXPECT_EQ(manifest(dir)["status"], "finished");
  EXPECT_EQ(manifest(dir)["steps"], stopped + 3);
  const fs::path whole = dir.parent_path() / "whole";
  auto straight = long_run(whole);
  straight.insert(straight.end(), {"--set", until});
  ASSERT_EQ(run_cli(straight).exit_code, 0);
  EXPECT_EQ(last(dir).filename(), last(whole).filename());
  EXPECT_TRUE(particle_datasets(last(dir)) == particle_datasets(last(whole)))
      << "the continued run's last snapshot differs from the uninterrupted run's";
}

TEST(RunFolder, ASecondSignalEndsTheRunAtOnce) {
  // Both signals are pending when the run goes on again (SIGSTOP holds it): the first asks for a
  // stop at the end of the step, the second, before that, takes the default action.
  const fs::path dir = scratch_dir() / "out";
  const pid_t pid = spawn_cli(long_run(dir));
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(pid, [&] { return running(dir); }));
  ::kill(pid, SIGSTOP);
  ::kill(pid, SIGINT);
  ::kill(pid, SIGTERM);
  ::kill(pid, SIGCONT);
  const int status = wait_exit(pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit code " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  EXPECT_TRUE(WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGINT) << WTERMSIG(status);
}

TEST(RunFolder, ASweepPassesASignalOnToItsRunsAndTabulatesWhatFinished) {
  const fs::path out = scratch_dir() / "sweep";
  const pid_t pid = spawn_cli({"sweep", source_path("scenarios/quickstart.yaml").string(), "--vary",
                               "impact.speed=3km/s,4km/s,5km/s", "--jobs", "1", "--threads", "1", "--no-plot",
                               "--quiet", "--out", out.string(), "--set", "run.end_time=50 t_grav"});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(pid, [&] { return running(out / "run_00"); })) << "the first run did not get going";
  ::kill(pid, SIGTERM);  // to the sweep alone: it passes it on
  const int status = wait_exit(pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_EQ(manifest(out / "run_00")["status"], "interrupted") << "the running run ended at a step";
  EXPECT_EQ(checkpoints(out / "run_00").size(), 1u);
  EXPECT_FALSE(fs::exists(out / "run_01" / "manifest.json")) << "no run starts after the signal";
  const std::string table = read_text(out / "sweep.md");
  EXPECT_NE(table.find("interrupted: interrupted by SIGTERM"), std::string::npos) << table;
  EXPECT_NE(table.find("not run: the sweep was interrupted by SIGTERM"), std::string::npos) << table;
}

TEST(RunFolder, ASweepResumedContinuesItsInterruptedRunAndReadsItsFinishedOnes) {
  // `ejecta sweep --resume` (sweep_runs.hpp): a sweep stopped by a signal is run again with the
  // same options; the interrupted run continues from the checkpoint its signal wrote and ends
  // with the bytes of a run that never stopped, the one not yet run runs, and a third pass
  // runs nothing and tabulates the same values.
  const fs::path out = scratch_dir() / "sweep";
  const std::vector<std::string> sweep{"sweep", source_path("scenarios/verification/cold_collapse.yaml").string(),
                                       "--vary", "bodies.sphere.nodes_across=8,9", "--jobs", "1", "--threads", "1",
                                       "--no-plot", "--quiet", "--out", out.string(), "--set",
                                       "timestep.dt_max=0.01 s", "--set", "run.max_steps=2000", "--resume"};
  const pid_t pid = spawn_cli(sweep);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(pid, [&] { return running(out / "run_00"); })) << "the first run did not get going";
  ::kill(pid, SIGTERM);
  const int status = wait_exit(pid);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  ASSERT_EQ(manifest(out / "run_00")["status"], "interrupted");
  const int stopped = manifest(out / "run_00")["steps"];
  ASSERT_LT(stopped, 2000) << "the signal came after the run's end";
  EXPECT_NE(read_text(out / "sweep.md").find("the same sweep with --resume continues it"), std::string::npos);

  const CommandResult second = run_cli(sweep);
  ASSERT_EQ(second.exit_code, 0) << show(second);
  const auto table = nlohmann::json::parse(read_text(out / "sweep.json"));
  ASSERT_EQ(table["runs"].size(), 2u);
  EXPECT_NE(table["runs"][0]["status"].get<std::string>().find("continued from a checkpoint: 2 pieces"),
            std::string::npos) << table["runs"][0]["status"];
  EXPECT_EQ(table["runs"][1]["status"], "ok");
  EXPECT_EQ(manifest(out / "run_00")["steps"], 2000);
  const auto pieces = nlohmann::json::parse(read_text(out / "run_00.pieces.json"));
  ASSERT_EQ(pieces["pieces"].size(), 2u);
  EXPECT_EQ(pieces["pieces"][0]["exit_code"], 128 + SIGTERM);
  EXPECT_NEAR(table["runs"][0]["cpu_s"].get<double>(),
              pieces["pieces"][0]["cpu_s"].get<double>() + pieces["pieces"][1]["cpu_s"].get<double>(), 1e-9)
      << "a continued run's cost is the sum of its pieces";

  // The continued run ends where one that never stopped ends, to the byte.
  const fs::path whole = out.parent_path() / "whole";
  const CommandResult straight = run_cli(
      {"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--quiet", "--threads", "1", "--out",
       whole.string(), "--set", "bodies.sphere.nodes_across=8", "--set", "timestep.dt_max=0.01 s", "--set",
       "run.max_steps=2000", "--set", "analysis.bound-mass.at=end"});  // the sweep adds the pass it tabulates
  ASSERT_EQ(straight.exit_code, 0) << show(straight);
  EXPECT_EQ(last(out / "run_00").filename(), last(whole).filename());
  EXPECT_TRUE(particle_datasets(last(out / "run_00")) == particle_datasets(last(whole)))
      << "the continued run's last snapshot differs from the uninterrupted run's";

  // Everything finished: a third pass reads both runs and starts none.
  const auto log_time = fs::last_write_time(out / "run_01" / "run.log");
  const CommandResult third = run_cli(sweep);
  ASSERT_EQ(third.exit_code, 0) << show(third);
  const auto again = nlohmann::json::parse(read_text(out / "sweep.json"));
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NE(again["runs"][k]["status"].get<std::string>().find("finished by an earlier sweep"), std::string::npos)
        << again["runs"][k]["status"];
    EXPECT_EQ(again["runs"][k]["bound_fraction"], table["runs"][k]["bound_fraction"]);
    EXPECT_EQ(again["runs"][k]["cpu_s"], table["runs"][k]["cpu_s"]);
  }
  EXPECT_EQ(fs::last_write_time(out / "run_01" / "run.log"), log_time) << "a finished run was run again";

  // Other settings are another run: it starts afresh.
  std::vector<std::string> other = sweep;
  other[other.size() - 2] = "run.max_steps=1000";  // and no checkpoint
  const CommandResult fourth = run_cli(other);
  ASSERT_EQ(fourth.exit_code, 0) << show(fourth);
  EXPECT_EQ(manifest(out / "run_00")["steps"], 1000);
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "sweep.json"))["runs"][0]["status"], "ok");
}
