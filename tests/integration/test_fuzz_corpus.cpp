// The fuzzing corpus (tests/fuzz/corpus/) through the CLI, in every build: each malformed
// scenario is refused by `ejecta check` with a located error (exit 2) or accepted (exit 0), each
// damaged snapshot or checkpoint by `ejecta analyze` / `ejecta run --restart` with a message
// naming the file, never a crash. The libFuzzer targets themselves need clang (the fuzz preset,
// tests/fuzz/README.md); this keeps their findings fixed in the GCC and sanitizer builds too.
#include <gtest/gtest.h>

#include <algorithm>

#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {
std::vector<fs::path> corpus(const std::string& target) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(source_path("tests/fuzz/corpus/" + target)))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(FuzzCorpus, EveryMalformedScenarioIsRefusedWithALocatedError) {
  const auto files = corpus("scenario");
  ASSERT_GE(files.size(), 5u);
  for (const auto& f : files) {
    const auto r = run_cli({"check", f.string()});
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << f << "\n" << show(r);
    if (r.exit_code == 2) {
      EXPECT_NE(r.err.find(f.string() + ":"), std::string::npos) << "no file:line:column in\n" << r.err;
      EXPECT_NE(r.err.find("nothing was run."), std::string::npos) << r.err;
    }
  }
}

TEST(FuzzCorpus, EveryDamagedSnapshotAndCheckpointIsRefusedNamingTheFile) {
  const auto files = corpus("snapshot");
  ASSERT_GE(files.size(), 4u);
  for (const auto& f : files) {
    const std::string name = f.filename().string();
    // cut short, a flipped bit, or an input a fuzzer found (named *fuzzed*, kept once fixed)
    const bool damaged = name.find("cut") != std::string::npos || name.find("flipped") != std::string::npos ||
                         name.find("fuzzed") != std::string::npos;
    const auto a = run_cli({"analyze", f.string(), "--pass", "bound-mass", "--json"});
    if (damaged) {
      EXPECT_EQ(a.exit_code, 2) << f << "\n" << show(a);
      EXPECT_NE(a.err.find(f.string()), std::string::npos) << a.err;
    } else {
      EXPECT_TRUE(a.exit_code == 0 || a.exit_code == 2) << f << "\n" << show(a);  // a checkpoint is not a snapshot
    }
    // The refusal is the last word: no HDF5 trace at exit (hdf5_util.cpp) after it.
    EXPECT_EQ(a.err.find("closing library"), std::string::npos) << f << "\n" << a.err;
    if (name.rfind("checkpoint", 0) == 0 && damaged) {
      const fs::path out = scratch_dir() / name;
      const auto r = run_cli({"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--quiet",
                              "--out", out.string(), "--set", "bodies.sphere.nodes_across=4", "--restart", f.string()});
      EXPECT_EQ(r.exit_code, 2) << f << "\n" << show(r);
      EXPECT_NE(r.err.find(f.string()), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("closing library"), std::string::npos) << f << "\n" << r.err;
      // (The corpus's checkpoints were written by an earlier schema, so --restart now refuses them
      // as another scene before their particle data is read; IoCheckpoint.ADamagedChunkSizeIsCaught
      // reads the fuzzed chunk size itself.)
    }
  }
}
