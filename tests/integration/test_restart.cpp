// Exact restart: 2N steps in one go and N steps + restart + N steps give bitwise identical
// snapshots and the same diagnostics.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>
#include <map>

#include "snapshot_bytes.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {
std::vector<std::string> common_args(const fs::path& out) {
  return {"run", source_path("scenarios/verification/cold_collapse.yaml").string(), "--quiet", "--out", out.string(),
          "--set", "bodies.sphere.nodes_across=8", "--set", "output.snapshot_every=0.05 t_ff",
          "--set", "run.checkpoint_every=10"};
}

// The planar Tillotson shock at low resolution: a hydro run with evolved u (and rho), rates,
// smoothing lengths and signal speeds, in a domain periodic along y and z.
std::vector<std::string> hydro_args(const fs::path& out, const std::vector<std::string>& sets) {
  std::vector<std::string> args{"run", source_path("scenarios/verification/tillotson_shock.yaml").string(), "--quiet",
                                "--out", out.string(), "--set", "bodies.left.nodes_across=20", "--set",
                                "bodies.right.nodes_across=20", "--set", "output.snapshot_every=5e-7 s", "--set",
                                "run.checkpoint_every=10"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  return args;
}

// Runs 24 steps in one go into a/, and 10 steps + restart + 14 into b/, then compares every
// snapshot dataset byte for byte, diagnostics.csv and the time-series XDMF.
void expect_bitwise_restart(const std::function<std::vector<std::string>(const fs::path&)>& make_args) {
  const fs::path dir = scratch_dir(), a = dir / "a", b = dir / "b";
  auto args = make_args(a);
  args.insert(args.end(), {"--set", "run.max_steps=24"});
  auto ra = run_cli(args);
  ASSERT_EQ(ra.exit_code, 0) << ra.err;

  args = make_args(b);
  args.insert(args.end(), {"--set", "run.max_steps=10"});
  auto rb1 = run_cli(args);
  ASSERT_EQ(rb1.exit_code, 0) << rb1.err;
  const fs::path checkpoint = b / "checkpoint_00000010.h5";
  ASSERT_TRUE(fs::exists(checkpoint));
  args = make_args(b);
  args.insert(args.end(), {"--set", "run.max_steps=24", "--restart", checkpoint.string()});
  auto rb2 = run_cli(args);
  ASSERT_EQ(rb2.exit_code, 0) << rb2.err;

  std::vector<std::string> snaps;
  for (const auto& e : fs::directory_iterator(a))
    if (e.path().extension() == ".h5" && e.path().filename().string().starts_with("snapshot_"))
      snaps.push_back(e.path().filename().string());
  ASSERT_GE(snaps.size(), 3u);
  for (const auto& s : snaps) {
    ASSERT_TRUE(fs::exists(b / s)) << s;
    const auto da = particle_datasets(a / s), db = particle_datasets(b / s);
    ASSERT_FALSE(da.empty());
    ASSERT_EQ(da.size(), db.size()) << s;
    for (const auto& [name, bytes] : da) {
      ASSERT_TRUE(db.count(name)) << s << " " << name;
      EXPECT_TRUE(bytes == db.at(name)) << s << ": " << name << " differs after restart";
    }
  }
  EXPECT_EQ(read_text(a / "diagnostics.csv"), read_text(b / "diagnostics.csv"));
  EXPECT_EQ(read_text(a / "snapshots.xmf"), read_text(b / "snapshots.xmf"));
}
}  // namespace

TEST(Restart, TwoLegsAreBitwiseIdenticalToOneRun) { expect_bitwise_restart(common_args); }

TEST(Restart, OctreeGravityRestartsBitwise) {
  // The tree is rebuilt from the restored positions; the relative criterion reads last step's
  // accelerations from the checkpoint, so both criteria continue exactly.
  for (const char* criterion : {"geometric", "relative"}) {
    SCOPED_TRACE(criterion);
    expect_bitwise_restart([criterion](const fs::path& out) {
      auto args = common_args(out);
      args.insert(args.end(), {"--set", "physics.gravity.solver=octree", "--set",
                               std::string("physics.gravity.criterion=") + criterion});
      return args;
    });
  }
}

TEST(Restart, HydroWithContinuityDensityRestartsBitwise) {
  expect_bitwise_restart([](const fs::path& out) { return hydro_args(out, {}); });
}

TEST(Restart, HydroWithSummationBalsaraAndXsphRestartsBitwise) {
  expect_bitwise_restart([](const fs::path& out) {
    return hydro_args(out, {"physics.hydro.density=summation", "physics.hydro.balsara=true", "physics.hydro.xsph=0.5"});
  });
}

TEST(Restart, AsphRestartsBitwise) {
  // The smoothing tensors travel in the checkpoint as a declared field (with their rates); the
  // ideal-H update of a step is applied within it, so nothing else needs to be carried.
  expect_bitwise_restart([](const fs::path& out) {
    return hydro_args(out, {"physics.hydro.solver=asph", "physics.hydro.nodes_per_h=1.2"});
  });
}

TEST(Restart, RefusesAFileThatIsNotACheckpoint) {
  const fs::path dir = scratch_dir();
  auto args = common_args(dir / "out");
  const fs::path bogus = dir / "not-a-checkpoint.h5";
  { std::ofstream(bogus) << "hello"; }
  args.insert(args.end(), {"--restart", bogus.string()});
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not-a-checkpoint.h5"), std::string::npos) << r.err;
}

namespace {

// A 10-step cold collapse with a checkpoint at step 10, into dir/first; the checkpoint's path.
fs::path first_leg(const fs::path& dir) {
  auto args = common_args(dir / "first");
  args.insert(args.end(), {"--set", "run.max_steps=10"});
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir / "first" / "checkpoint_00000010.h5";
}

}  // namespace

TEST(Restart, RefusesACheckpointOfAnotherSceneListingTheKeysAndWritesNothing) {
  // Issue 22, item 2: the gravity-only collapse's checkpoint into the SPH quickstart, and into
  // the collapse itself with its resolution, its solver or its time-step criterion edited.
  const fs::path dir = scratch_dir();
  const fs::path checkpoint = first_leg(dir);
  ASSERT_TRUE(fs::exists(checkpoint));
  const auto other = run_cli({"run", source_path("scenarios/quickstart.yaml").string(), "--quiet", "--out",
                              (dir / "quickstart").string(), "--restart", checkpoint.string()});
  EXPECT_EQ(other.exit_code, 2) << other.err;
  EXPECT_NE(other.err.find("cannot restart from " + checkpoint.string() + ": it was written by a different scene"),
            std::string::npos)
      << other.err;
  EXPECT_NE(other.err.find("materials.ice.eos: (absent) -> tillotson"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("... and "), std::string::npos) << "a long list is cut, with its count";
  EXPECT_FALSE(fs::exists(dir / "quickstart")) << "a refused restart leaves no folder";
  for (const auto& [set, key] : std::vector<std::pair<std::string, std::string>>{
           {"bodies.sphere.nodes_across=9", "bodies.sphere.nodes_across: 8 -> 9"},
           {"physics.gravity.solver=direct", "physics.gravity.solver: octree -> direct"},
           {"timestep.acceleration.fraction=0.1", "timestep.acceleration.fraction: "}}) {
    auto args = common_args(dir / "edited");
    args.insert(args.end(), {"--set", set, "--restart", checkpoint.string()});
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.err;
    EXPECT_NE(r.err.find(key), std::string::npos) << set << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "edited" / "resolved.yaml")) << set;
  }
}

TEST(Restart, AllowedChangesAreRecordedInTheManifest) {
  const fs::path dir = scratch_dir();
  const fs::path checkpoint = first_leg(dir);
  auto args = common_args(dir / "first");
  args.insert(args.end(), {"--set", "run.max_steps=14", "--set", "output.snapshot_every=0.1 t_ff", "--restart",
                           checkpoint.string()});
  const auto r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string manifest = read_text(dir / "first" / "manifest.json");
  EXPECT_NE(manifest.find("\"from\": \"" + checkpoint.string() + "\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"key\": \"run.max_steps\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"checkpoint\": \"10\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"now\": \"14\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"key\": \"output.snapshot_every\""), std::string::npos) << manifest;
  EXPECT_NE(read_text(dir / "first" / "run.log").find("restart: run.max_steps changed from 10 to 14"),
            std::string::npos);
}

TEST(Restart, AnEditedCounterOrDiagnosticsRowInACheckpointIsRefused) {
  // The particle data is checksummed by HDF5 (Fletcher-32); the rest (the snapshot counter, the
  // diagnostics rows so far, the resolved scenario) by the checkpoint's own CRC-32.
  if (run_command("/usr/bin/python3 -c 'import h5py'").exit_code != 0) GTEST_SKIP() << "no h5py";
  const fs::path dir = scratch_dir();
  const fs::path checkpoint = first_leg(dir);
  for (const std::string edit :
       {"s = f['State/integers']; s.attrs['snapshot_index'] = s.attrs['snapshot_index'] + 1",
        "d = f['State/texts/diagnostics_rows']; b = bytearray(d[()]); i = b.rindex(b'1'); b[i:i+1] = b'2'; "
        "d[()] = bytes(b)"}) {
    const fs::path copy = dir / "edited.h5";
    fs::copy_file(checkpoint, copy, fs::copy_options::overwrite_existing);
    const auto py = run_command("/usr/bin/python3 -c " + shell_quote("import h5py\nf = h5py.File('" + copy.string() +
                                                                       "', 'r+')\n" + edit + "\nf.close()"));
    ASSERT_EQ(py.exit_code, 0) << py.err;
    auto args = common_args(dir / "first");
    args.insert(args.end(), {"--set", "run.max_steps=14", "--restart", copy.string()});
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << edit << "\n" << r.err;
    EXPECT_NE(r.err.find(copy.string() + " is a damaged Ejecta checkpoint: the checksum"), std::string::npos)
        << edit << "\n" << r.err;
  }
}
