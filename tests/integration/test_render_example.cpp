// docs/examples/render_snapshot.py, the example that draws an impact from snapshots (h5py +
// matplotlib): run on a real run's snapshots, it writes a PNG, one panel or a time series; bad
// input (an unknown field, a missing file, a file that is not a snapshot) exits 2 with a
// message. Skipped where /usr/bin/python3 cannot import h5py and matplotlib.
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {

bool has_python_modules() {
  return run_command("/usr/bin/python3 -c 'import h5py, matplotlib, numpy'").exit_code == 0;
}

CommandResult render(const std::vector<std::string>& args) {
  std::string line = "/usr/bin/python3 " + shell_quote(source_path("docs/examples/render_snapshot.py").string());
  for (const auto& a : args) line += " " + shell_quote(a);
  return run_command(line);
}

bool is_png(const fs::path& p) {
  const std::string head = read_text(p).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

}  // namespace

TEST(RenderExample, DrawsASnapshotAndATimeSeriesOfTheQuickstart) {
  if (!has_python_modules()) GTEST_SKIP() << "python3 with h5py and matplotlib is not available";
  // The quickstart at a tenth of its cost: 10 nodes across the target (744 + 20 nodes), to
  // 0.1 t_grav (about 120 steps, under a second): snapshots at t = 0 and at the end.
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "quickstart";
  const auto run = run_cli({"run", source_path("scenarios/quickstart.yaml").string(), "--out", out.string(), "--quiet",
                            "--threads", "1", "--set", "bodies.target.nodes_across=10", "--set",
                            "run.end_time=0.1 t_grav"});
  ASSERT_EQ(run.exit_code, 0) << show(run);
  const fs::path first = out / "snapshot_0000.h5", last = out / "snapshot_0001.h5";
  ASSERT_TRUE(fs::exists(first) && fs::exists(last)) << show(run);

  const fs::path one = dir / "impact.png";
  const auto r1 = render({last.string(), "-o", one.string()});
  ASSERT_EQ(r1.exit_code, 0) << show(r1);
  ASSERT_TRUE(fs::exists(one));
  EXPECT_GT(fs::file_size(one), 5000u);
  EXPECT_TRUE(is_png(one));
  EXPECT_NE(r1.out.find("1 panel(s), field density"), std::string::npos) << r1.out;

  // A time series (a row of panels) coloured by another field, in a thicker slab.
  const fs::path series = dir / "series.png";
  const auto r2 = render({"--time-series", first.string(), last.string(), "-o", series.string(), "--field",
                          "velocity", "--slab", "0.2"});
  ASSERT_EQ(r2.exit_code, 0) << show(r2);
  EXPECT_GT(fs::file_size(series), fs::file_size(one) / 2);
  EXPECT_TRUE(is_png(series));
  EXPECT_NE(r2.out.find("2 panel(s), field velocity"), std::string::npos) << r2.out;
}

TEST(RenderExample, RefusesAnUnknownFieldAndFilesThatAreNotSnapshots) {
  if (!has_python_modules()) GTEST_SKIP() << "python3 with h5py and matplotlib is not available";
  const fs::path dir = scratch_dir();
  const fs::path not_hdf5 = dir / "snapshot_0000.h5";
  std::ofstream(not_hdf5) << "not an HDF5 file\n";

  const auto field = render({not_hdf5.string(), "--field", "temperature", "-o", (dir / "a.png").string()});
  EXPECT_EQ(field.exit_code, 2) << show(field);
  EXPECT_NE(field.err.find("unknown field 'temperature'"), std::string::npos) << field.err;
  EXPECT_NE(field.err.find("known: density, material, body, internal-energy, velocity"), std::string::npos)
      << field.err;

  const auto missing = render({(dir / "snapshot_9999.h5").string()});
  EXPECT_EQ(missing.exit_code, 2) << show(missing);
  EXPECT_NE(missing.err.find("no such snapshot"), std::string::npos) << missing.err;

  const auto garbage = render({not_hdf5.string(), "-o", (dir / "b.png").string()});
  EXPECT_EQ(garbage.exit_code, 2) << show(garbage);
  EXPECT_NE(garbage.err.find("not an HDF5 file"), std::string::npos) << garbage.err;
  EXPECT_FALSE(fs::exists(dir / "a.png") || fs::exists(dir / "b.png"));
}
