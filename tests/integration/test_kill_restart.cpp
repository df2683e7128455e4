// A run killed with SIGKILL at any moment leaves every file under its final name complete, and
// restarts from its last checkpoint to the same end as a run never killed (issue 8/8). The run
// is killed several times at different moments (just after a checkpoint appeared, and a few
// milliseconds later, while snapshots, diagnostics and checkpoints are being written); after each
// kill every snapshot and checkpoint under its final name must read back (HDF5 metadata and the
// data's Fletcher32 checksums), every JSON file must parse and diagnostics.csv must have whole
// rows; then the run restarts from its newest checkpoint. The last restart runs to the end, and
// its final snapshot is bitwise the uninterrupted run's.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "ejecta/core/io/checkpoint.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "ejecta/sdk/particles.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {

std::vector<std::string> run_args(const fs::path& out) {
  return {"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--quiet", "--threads", "1",
          "--out", out.string(), "--set", "bodies.sphere.nodes_across=8", "--set",
          "output.snapshot_every=0.02 t_ff", "--set", "run.checkpoint_every=5", "--set", "run.checkpoint_keep=2"};
}

std::vector<fs::path> files_like(const fs::path& dir, const std::string& prefix, const std::string& ext) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && e.path().extension() == ext) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every file under its final name is whole: HDF5 files read back, JSON parses, CSV rows are whole.
void expect_complete(const fs::path& dir, const std::string& when) {
  for (const auto& s : files_like(dir, "snapshot_", ".h5"))
    EXPECT_NO_THROW(ejecta::core::verification::read_snapshot(s)) << when << ": " << s;
  for (const auto& c : files_like(dir, "checkpoint_", ".h5")) {
    ejecta::sdk::ParticleStore store;
    EXPECT_NO_THROW(ejecta::io::read_checkpoint(c, store)) << when << ": " << c;
  }
  for (const auto& j : files_like(dir, "", ".json"))
    EXPECT_NO_THROW((void)nlohmann::json::parse(read_text(j))) << when << ": " << j;
  if (fs::exists(dir / "diagnostics.csv")) {
    std::istringstream in(read_text(dir / "diagnostics.csv"));
    std::string header, line;
    ASSERT_TRUE(std::getline(in, header)) << when;
    const auto columns = std::count(header.begin(), header.end(), ',');
    for (int row = 1; std::getline(in, line); ++row)
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << when << ": diagnostics row " << row;
  }
  const std::string text = read_text(dir / "snapshots.xmf");
  EXPECT_NE(text.find("</Xdmf>"), std::string::npos) << when << ": snapshots.xmf is cut short";
}

std::vector<unsigned char> coordinates(const fs::path& snapshot) {
  std::vector<unsigned char> out;
  const hid_t f = H5Fopen(snapshot.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  const hid_t d = H5Dopen2(f, "/PartType1/Coordinates", H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  out.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)) * sizeof(double));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

}  // namespace

TEST(KillRestart, KilledAtAnyMomentEveryFileIsWholeAndTheRunRestartsToTheSameEnd) {
  const fs::path dir = scratch_dir();
  const fs::path reference = dir / "reference", killed = dir / "killed";
  const auto ref = run_cli(run_args(reference));
  ASSERT_EQ(ref.exit_code, 0) << show(ref);
  const auto ref_snapshots = files_like(reference, "snapshot_", ".h5");
  ASSERT_GE(ref_snapshots.size(), 10u);

  // Kill it five times, each a different number of milliseconds after a new checkpoint appeared.
  std::vector<std::string> args = run_args(killed);
  int kills = 0;
  pid_t last_killed = -1;
  for (int delay_ms : {0, 2, 5, 9, 14}) {
    const auto before = files_like(killed, "checkpoint_", ".h5");
    const pid_t pid = spawn_cli(args);
    ASSERT_GT(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    bool exited = false;
    int status = 0;
    while (files_like(killed, "checkpoint_", ".h5") == before && std::chrono::steady_clock::now() < deadline) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (exited) break;  // finished before this kill: nothing left to interrupt
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    last_killed = pid;
    if (!WIFSIGNALED(status)) break;  // it had finished
    ++kills;
    expect_complete(killed, "after kill " + std::to_string(kills) + " (" + std::to_string(delay_ms) + " ms)");
    const auto checkpoints = files_like(killed, "checkpoint_", ".h5");
    ASSERT_FALSE(checkpoints.empty());
    args = run_args(killed);
    args.insert(args.end(), {"--restart", checkpoints.back().string()});
  }
  EXPECT_GE(kills, 3) << "the run finished before it could be killed often enough";

  // What a kill in the middle of a write leaves, whether or not these kills happened to: the
  // killed process's temporaries, in the folder and in analysis/. The restart removes them.
  ASSERT_GT(last_killed, 0);
  const std::string suffix = ".tmp." + std::to_string(last_killed);
  fs::create_directories(killed / "analysis");
  std::ofstream(killed / ("snapshot_0099.h5" + suffix)) << "half a snapshot";
  std::ofstream(killed / "analysis" / ("bound-mass.json" + suffix)) << "{\"half";

  // The last restart runs to the end, with the uninterrupted run's final state.
  const auto last = run_cli(args);
  ASSERT_EQ(last.exit_code, 0) << show(last);
  expect_complete(killed, "at the end");
  // The restarted run removed the dead process's temporaries, and said so in its log.
  for (const auto& e : fs::recursive_directory_iterator(killed))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "left behind: " << e.path();
  const std::string log = read_text(killed / "run.log");
  EXPECT_NE(log.find("removed snapshot_0099.h5" + suffix), std::string::npos) << log;
  EXPECT_NE(log.find("removed bound-mass.json" + suffix), std::string::npos) << log;
  const auto snapshots = files_like(killed, "snapshot_", ".h5");
  ASSERT_EQ(snapshots.size(), ref_snapshots.size());
  EXPECT_EQ(coordinates(snapshots.back()), coordinates(ref_snapshots.back()))
      << "the final snapshot differs from the uninterrupted run's";
  const auto manifest = nlohmann::json::parse(read_text(killed / "manifest.json"));
  EXPECT_EQ(manifest["status"], "finished");
}
