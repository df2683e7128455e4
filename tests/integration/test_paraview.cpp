// ParaView reads a run (DESIGN: "read by ParaView" means pvpython opens the XDMF file and sees
// the arrays): pvpython opens the time series snapshots.xmf of a real run, finds one time step
// per snapshot at the snapshots' times, every particle, and the datasets of the particle group
// as point arrays; and a single snapshot's .xmf too. Skipped where pvpython is not installed
// (Debian: paraview python3-paraview; .ci/run installs them).
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

TEST(ParaView, PvpythonOpensTheTimeSeriesAndSeesEveryArray) {
  if (run_command("command -v pvpython").exit_code != 0) GTEST_SKIP() << "pvpython (ParaView) is not installed";
  // The quickstart at a tenth of its cost: 10 nodes across the target, to 0.1 t_grav, with
  // three snapshots (t = 0, 0.05 and 0.1 t_grav).
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "quickstart";
  const auto run = run_cli({"run", source_path("scenarios/quickstart.yaml").string(), "--out", out.string(), "--quiet",
                            "--threads", "1", "--set", "bodies.target.nodes_across=10", "--set",
                            "run.end_time=0.1 t_grav", "--set", "output.snapshot_every=0.05 t_grav"});
  ASSERT_EQ(run.exit_code, 0) << show(run);
  ASSERT_TRUE(fs::exists(out / "snapshot_0002.h5")) << show(run);

  const fs::path script = dir / "read.py";
  std::ofstream(script) << R"(import sys
from paraview.simple import XDMFReader
r = XDMFReader(FileNames=[sys.argv[1]])
r.UpdatePipeline()
tv = r.TimestepValues
times = list(tv) if hasattr(tv, "__len__") else ([tv] if tv is not None else [])
print("steps", len(times))
print("points", r.GetDataInformation().GetNumberOfPoints())
print("arrays", " ".join(sorted(r.PointData.keys())))
)";
  // The number of particles: the manifest's.
  const std::string manifest = read_text(out / "manifest.json");
  const auto series = run_command("pvpython " + shell_quote(script.string()) + " " +
                                  shell_quote((out / "snapshots.xmf").string()) + " 2>&1");
  ASSERT_EQ(series.exit_code, 0) << show(series);
  EXPECT_NE(series.out.find("steps 3\n"), std::string::npos) << series.out;
  for (const char* array : {"Densities", "InternalEnergies", "Masses", "ParticleIDs", "Potentials", "Pressures",
                            "SmoothingLengths", "Velocities"})
    EXPECT_NE(series.out.find(array), std::string::npos) << array << " in\n" << series.out;
  // Every particle is a point: the manifest's count.
  const auto at = manifest.find("\"particles\": ");
  ASSERT_NE(at, std::string::npos) << manifest;
  const std::string count = manifest.substr(at + 13, manifest.find_first_of(",\n}", at + 13) - at - 13);
  EXPECT_NE(series.out.find("points " + count + "\n"), std::string::npos) << "manifest particles " << count << "\n"
                                                                          << series.out;

  const auto one = run_command("pvpython " + shell_quote(script.string()) + " " +
                               shell_quote((out / "snapshot_0001.xmf").string()) + " 2>&1");
  ASSERT_EQ(one.exit_code, 0) << show(one);
  EXPECT_NE(one.out.find("points " + count + "\n"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("Velocities"), std::string::npos) << one.out;
}

TEST(ParaView, TensorGlyphsDrawTheAsphKernels) {
  // hydro.asph writes H^-1 (SmoothingEllipsoids, Tensor6 in the XDMF): ParaView reads it as a
  // 3x3 tensor, and its Tensor Glyph filter with Scale Factor 2 x support (a unit-diameter
  // sphere scaled by the eigenvalues) draws each kernel's support ellipsoid (docs/asph.md). The
  // glyphs then reach past the particles by at most support x the longest axis.
  if (run_command("command -v pvpython").exit_code != 0) GTEST_SKIP() << "pvpython (ParaView) is not installed";
  const fs::path dir = scratch_dir();
  const fs::path out = dir / "asph";
  const auto run = run_cli({"run", source_path("scenarios/quickstart.yaml").string(), "--out", out.string(), "--quiet",
                            "--threads", "1", "--set", "physics.hydro.solver=asph", "--set",
                            "bodies.target.nodes_across=8", "--set", "run.max_steps=2"});
  ASSERT_EQ(run.exit_code, 0) << show(run);
  const fs::path script = dir / "glyphs.py";
  std::ofstream(script) << R"(import sys
from paraview.simple import XDMFReader, TensorGlyph
r = XDMFReader(FileNames=[sys.argv[1]])
r.UpdatePipeline()
for name in ("SmoothingEllipsoids", "SmoothingTensors", "SmoothingShortestAxes", "SmoothingLongestAxes"):
    print(name, r.PointData[name].GetNumberOfComponents())
longest = r.PointData["SmoothingLongestAxes"].GetRange()[1]
g = TensorGlyph(Input=r, GlyphType="Sphere", ScaleFactor=4.0)  # the cubic spline: support 2 h
g.Tensors = ["POINTS", "SmoothingEllipsoids"]
g.UpdatePipeline()
p, q = r.GetDataInformation().GetBounds(), g.GetDataInformation().GetBounds()
print("points", r.GetDataInformation().GetNumberOfPoints(), "glyph_points", g.GetDataInformation().GetNumberOfPoints())
print("reach", max(max(p[2 * k] - q[2 * k], q[2 * k + 1] - p[2 * k + 1]) for k in range(3)) / (2 * longest))
)";
  const auto r = run_command("pvpython " + shell_quote(script.string()) + " " +
                             shell_quote((out / "snapshot_0000.xmf").string()) + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_NE(r.out.find("SmoothingEllipsoids 9\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SmoothingTensors 9\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SmoothingShortestAxes 1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SmoothingLongestAxes 1\n"), std::string::npos) << r.out;
  const auto at = r.out.find("reach ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double reach = std::stod(r.out.substr(at + 6));
  // The outermost kernels reach out by support x their axis along the bounding box's normal:
  // more than half the longest axis's reach, not more than all of it (plus the sphere's facets).
  EXPECT_GT(reach, 0.5) << r.out;
  EXPECT_LT(reach, 1.01) << r.out;
}
