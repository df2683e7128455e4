// hydro.asph through the CLI: the quickstart impact, the Sod tube and the Sedov blast run a few
// steps with physics.hydro.solver: asph, and their snapshots carry the smoothing tensors
// (SmoothingTensors, N x 6) beside the volume-equivalent SmoothingLengths = det(H)^(-1/3).
// The long runs and their accuracy against sph are not tested here (docs/asph.md).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "csv.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {

struct Dataset {
  std::vector<hsize_t> dims;
  std::vector<double> values;
};

Dataset read_dataset(const fs::path& file, const std::string& name) {
  Dataset out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  if (f < 0) return out;
  const std::string path = "/PartType0/" + name;
  if (H5Lexists(f, "PartType0", H5P_DEFAULT) > 0 && H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0) {
    const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    const int rank = H5Sget_simple_extent_ndims(space);
    out.dims.resize(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space, out.dims.data(), nullptr);
    hsize_t count = 1;
    for (hsize_t v : out.dims) count *= v;
    out.values.resize(count);
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data());
    H5Sclose(space);
    H5Dclose(d);
  }
  H5Fclose(f);
  return out;
}

// Runs `scenario` with asph for `steps` steps and checks its first and last snapshots; returns
// the output folder.
fs::path run_with_asph(const std::string& scenario, const std::vector<std::string>& sets, int steps) {
  const fs::path out = scratch_dir() / "run";
  std::vector<std::string> args{"run", source_path(scenario).string(), "--quiet", "--threads", "1", "--out",
                                out.string(), "--set", "run.max_steps=" + std::to_string(steps)};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << show(r);
  if (r.exit_code != 0) return out;
  std::vector<fs::path> snaps;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().extension() == ".h5" && e.path().filename().string().starts_with("snapshot_")) snaps.push_back(e.path());
  EXPECT_FALSE(snaps.empty());
  if (snaps.empty()) return out;
  std::sort(snaps.begin(), snaps.end());
  for (const fs::path& snap : {snaps.front(), snaps.back()}) [&] {
    SCOPED_TRACE(snap.string());
    const Dataset H = read_dataset(snap, "SmoothingTensors");
    const Dataset h = read_dataset(snap, "SmoothingLengths");
    // For a viewer (ParaView's Tensor Glyph, colour by aspect): H^-1 and the shortest and
    // longest axes 1 / lambda_max, 1 / lambda_min.
    const Dataset E = read_dataset(snap, "SmoothingEllipsoids");
    const Dataset a_min = read_dataset(snap, "SmoothingShortestAxes");
    const Dataset a_max = read_dataset(snap, "SmoothingLongestAxes");
    ASSERT_EQ(E.dims, H.dims);
    ASSERT_EQ(a_min.dims, h.dims);
    ASSERT_EQ(a_max.dims, h.dims);
    ASSERT_EQ(H.dims.size(), 2u);
    ASSERT_EQ(h.dims.size(), 1u);
    EXPECT_EQ(H.dims[1], 6u);
    ASSERT_EQ(H.dims[0], h.dims[0]);
    ASSERT_GT(h.dims[0], 0u);
    for (std::size_t i = 0; i < h.dims[0]; ++i) {
      const double* c = H.values.data() + 6 * i;
      Eigen::Matrix3d M;
      M << c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5];
      ASSERT_TRUE(M.allFinite()) << i;
      const double det = M.determinant();
      ASSERT_GT(det, 0) << i;
      // h = det(H)^(-1/3): dimensionless, so whatever units the snapshot writes.
      EXPECT_NEAR(h.values[i] * std::cbrt(det), 1.0, 1e-9) << i;
      const double* e = E.values.data() + 6 * i;
      Eigen::Matrix3d Einv;
      Einv << e[0], e[1], e[2], e[1], e[3], e[4], e[2], e[4], e[5];
      EXPECT_LT((M * Einv - Eigen::Matrix3d::Identity()).norm(), 1e-9) << i;
      const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M).eigenvalues();
      EXPECT_NEAR(a_min.values[i] * l[2], 1.0, 1e-9) << i;
      EXPECT_NEAR(a_max.values[i] * l[0], 1.0, 1e-9) << i;
      EXPECT_LE(a_min.values[i], h.values[i] * (1 + 1e-12)) << i;
      EXPECT_GE(a_max.values[i], h.values[i] * (1 - 1e-12)) << i;
    }
  }();
  return out;
}

}  // namespace

TEST(Asph, QuickstartRunsWithTensorSmoothing) {
  run_with_asph("scenarios/quickstart.yaml", {"physics.hydro.solver=asph"}, 6);
}

TEST(Asph, SodRunsWithTensorSmoothing) {
  run_with_asph("scenarios/verification/sod.yaml", {"physics.hydro={solver: asph, density: summation}",
                                                    "bodies.left.nodes_across=48", "bodies.right.nodes_across=24"},
                6);
}

TEST(Asph, SedovRunsWithTensorSmoothing) {
  run_with_asph("scenarios/verification/sedov.yaml",
                {"physics.hydro.solver=asph", "bodies.gas.nodes_across=16", "physics.hydro.nodes_per_h=1.2"}, 6);
}

TEST(Asph, SeedDisruptionRunsWithTensorSmoothing) {
  // The seed's own case (its settling run too, shortened): the full sweeps are in
  // docs/tradeoffs.md, section 4.
  run_with_asph("scenarios/seed-disruption.yaml",
                {"physics.hydro.solver=asph", "bodies.target.nodes_across=8", "bodies.target.relax=0.05"}, 6);
}

TEST(Asph, QuickstartRunsWithIndividualTimesteps) {
  // computes_subsets(): sub-steps compute the active particles only.
  const fs::path out = run_with_asph("scenarios/quickstart.yaml",
                                     {"physics.hydro.solver=asph", "run.timesteps=individual"}, 40);
  const Csv csv = parse_csv(read_text(out / "diagnostics.csv"));
  ASSERT_GT(csv.rows.size(), 10u);
  double all = 0;  // every particle: the largest count (row 0, the initial state, reports 0)
  for (std::size_t k = 0; k < csv.rows.size(); ++k) all = std::max(all, csv.value(k, "active"));
  bool subset = false;
  for (std::size_t k = 1; k < csv.rows.size(); ++k) {
    const double a = csv.value(k, "active");
    subset = subset || (a > 0 && a < all);
    EXPECT_TRUE(std::isfinite(csv.value(k, "e_tot"))) << k;
  }
  EXPECT_TRUE(subset) << "no sub-step computed a subset";
}
