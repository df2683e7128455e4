// "Model only what a scene requires" (DESIGN): a scene names its components, and nothing else is
// loaded, allocated or computed. A Sod tube (pure hydro) loads no gravity library and allocates no
// potential or gravity field; a cold collapse (gravity only) loads no EOS and allocates no
// hydro field. The run manifest lists the libraries loaded and the fields allocated, and these
// tests read it; each also checks the positive side, so an empty list cannot pass.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;

namespace {

struct Loaded {
  std::set<std::string> plugins, fields, kinds;
};

Loaded run_and_read(const std::string& scenario, std::vector<std::string> extra) {
  const fs::path out = scratch_dir() / "run";
  std::vector<std::string> args{"run", source_path(scenario).string(), "--out", out.string(), "--quiet", "--threads", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << show(r);
  const auto manifest = nlohmann::json::parse(read_text(out / "manifest.json"));
  Loaded l;
  for (const auto& lib : manifest.at("libraries")) l.plugins.insert(lib.at("plugin").get<std::string>());
  for (const auto& f : manifest.at("fields")) l.fields.insert(f.at("name").get<std::string>());
  for (const auto& c : manifest.at("components")) l.kinds.insert(c.at("kind").get<std::string>());
  return l;
}

std::string joined(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
  return out;
}

}  // namespace

TEST(SceneRequirements, PureHydroLoadsNoGravityAndAllocatesNoPotential) {
  // Sod's tube, 20 steps: SPH with the ideal gas in a periodic box, no self-gravity.
  const Loaded l = run_and_read("scenarios/verification/sod.yaml", {"--set", "run.max_steps=20", "--set",
                                 "bodies.left.nodes_across=30", "--set", "bodies.right.nodes_across=15"});
  EXPECT_TRUE(l.plugins.count("hydro-sph") && l.plugins.count("eos-ideal-gas")) << joined(l.plugins);
  EXPECT_TRUE(l.fields.count("density") && l.fields.count("pressure")) << joined(l.fields);
  for (const auto& p : l.plugins) EXPECT_EQ(p.find("gravity"), std::string::npos) << "loaded " << p;
  for (const char* f : {"potential", "gravity_acceleration"}) EXPECT_FALSE(l.fields.count(f)) << "allocated " << f;
  EXPECT_FALSE(l.kinds.count("gravity"));
  // Nor libraries it names nothing from: placers, kernels and the timestep criteria it uses are
  // there, the Tillotson EOS, the analysis passes and the scaling laws are not.
  for (const char* p : {"eos-tillotson", "analysis", "scaling"}) EXPECT_FALSE(l.plugins.count(p)) << "loaded " << p;
}

TEST(SceneRequirements, GravityOnlyLoadsNoEosAndAllocatesNoHydroField) {
  // The cold collapse (N-body, octree), 10 steps.
  const Loaded l = run_and_read("scenarios/verification/cold_collapse.yaml",
                                {"--set", "run.max_steps=10", "--set", "bodies.sphere.nodes_across=8"});
  EXPECT_TRUE(l.plugins.count("gravity-octree")) << joined(l.plugins);
  EXPECT_TRUE(l.fields.count("potential") && l.fields.count("gravity_acceleration")) << joined(l.fields);
  for (const auto& p : l.plugins) {
    EXPECT_NE(p.rfind("eos-", 0), 0u) << "loaded " << p;
    EXPECT_NE(p, "hydro-sph");
  }
  for (const char* f : {"density", "pressure", "sound_speed", "internal_energy", "smoothing_length", "signal_speed"})
    EXPECT_FALSE(l.fields.count(f)) << "allocated " << f;
  EXPECT_FALSE(l.kinds.count("eos"));
  EXPECT_FALSE(l.kinds.count("hydro"));
}
