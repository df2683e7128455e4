// A scenario is data (scenario.hpp, initial_conditions.hpp): loading validates and resolves, and
// creates no component and solves nothing; the initial-conditions stage adds the materials'
// densities, the hydrostatic structures, the scene units and the impact geometry, with errors
// located in the file as the loader's are.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "ejecta/core/initial_conditions.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/constants.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
namespace core = ejecta::core;
using namespace ejecta::test;

namespace {

struct Loaded {
  core::Registry registry;
  core::PluginLoader loader{registry};
};

const fs::path kSeed = fs::path(EJECTA_SOURCE_DIR) / "scenarios" / "impact-ice-1000km.yaml";

}  // namespace

// The seed's impact at the seed's resolution (60 nodes across: ~160,000 target nodes): loading
// places no node and solves no structure. Its hydrostatic bodies have no structure and no density
// yet, t_grav is not known, resolved.yaml is not written; nothing was timed long enough to have
// placed 160,000 nodes.
TEST(ScenarioIsData, LoadingTheSeedResolutionScenarioPlacesAndSolvesNothing) {
  Loaded l;
  const auto start = std::chrono::steady_clock::now();
  const core::Scenario s = core::load_scenario(kSeed, {{"bodies.target.nodes_across=60"}}, l.loader);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(s.bodies.size(), 2u);
  EXPECT_FALSE(s.bodies_resolved);
  for (const auto& b : s.bodies) {
    EXPECT_EQ(b.structure, nullptr) << b.name;
    EXPECT_EQ(b.table, nullptr) << b.name;
    EXPECT_EQ(b.density, 0.0) << b.name << ": the density comes from the structure";
  }
  EXPECT_EQ(s.bodies[0].nodes_across, 60);
  EXPECT_TRUE(s.resolved_yaml.empty()) << "values in t_grav are placeholders until the bodies are resolved";
  EXPECT_LT(seconds, 2.0);
  // Loading names libraries (the plugin's schemas) but creates no component: the impactor sits
  // where the file leaves it, at the origin, until the impact block places it.
  EXPECT_EQ(s.bodies[1].position.norm(), 0.0);
}

// The stage resolves what loading left open, exactly as a run sees it: the structure's mean
// density, t_grav = (G rho)^-1/2 (seed A1) and the end time written in it, the impactor touching
// the target in the centre-of-momentum frame, resolved.yaml.
TEST(ScenarioIsData, TheInitialConditionsStageResolvesTheBodies) {
  Loaded l;
  const core::Scenario first = core::load_scenario(kSeed, {}, l.loader);
  const core::Scenario s = core::resolve_bodies(first, l.loader);
  ASSERT_TRUE(s.bodies_resolved);
  const core::BodySpec& target = s.bodies[0];
  ASSERT_NE(target.structure, nullptr);
  ASSERT_NE(target.table, nullptr);
  EXPECT_DOUBLE_EQ(target.density, target.table->mean_density());
  EXPECT_GT(target.density, 917.0) << "self-compressed ice is denser than rho0";
  const double t_grav = 1.0 / std::sqrt(ejecta::sdk::constants::G * target.density);
  EXPECT_DOUBLE_EQ(s.scene_units.at("t_grav").value, t_grav);
  EXPECT_DOUBLE_EQ(s.run.real("end_time"), 0.25 * t_grav);
  EXPECT_FALSE(s.resolved_yaml.empty());
  // Touching: the centres 1000 km + 200 km apart, the total momentum zero.
  const core::BodySpec& impactor = s.bodies[1];
  EXPECT_NEAR((impactor.position - target.position).norm(), 1.2e6, 1e-6);
  const Eigen::Vector3d p = target.mass() * target.velocity + impactor.mass() * impactor.velocity;
  EXPECT_LT(p.norm(), 1e-12 * impactor.mass() * 13e3);
  // Resolving again is a no-op.
  const core::Scenario again = core::resolve_bodies(s, l.loader);
  EXPECT_EQ(again.resolved_yaml, s.resolved_yaml);
}

// A value in t_grav is range-checked once t_grav is known, still located at its key.
TEST(ScenarioIsData, AValueInSceneUnitsIsCheckedWhenTheBodiesAreKnown) {
  Loaded l;
  const core::Scenario first = core::load_scenario(kSeed, {{"timestep.dt_max=-1 t_grav"}}, l.loader);
  try {
    (void)core::resolve_bodies(first, l.loader);
    FAIL() << "a negative dt_max was accepted";
  } catch (const core::ScenarioError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("timestep.dt_max"), std::string::npos) << text;
    EXPECT_NE(text.find("out of range"), std::string::npos) << text;
    EXPECT_NE(text.find("--set"), std::string::npos) << text;
  }
}

// An EOS that refuses its parameters is reported at the material, with file:line:column (from the
// stage: the loader creates no EOS).
TEST(ScenarioIsData, AnEosRefusalIsLocatedAtTheMaterial) {
  Loaded l;
  const std::string text = R"(schema_version: 1
materials:
  rock: {eos: tillotson}
bodies:
  moon: {material: rock, radius: 100 km, placer: grid, nodes_across: 4}
physics:
  hydro: {solver: sph}
run: {end_time: 1 s}
)";
  try {
    (void)core::create_materials(core::load_scenario_text(text, "rock.yaml", {}, l.loader), l.loader);
    FAIL() << "a Tillotson EOS without a preset or constants was accepted";
  } catch (const core::ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("rock.yaml:3:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("materials.rock"), std::string::npos) << msg;
  }
}
