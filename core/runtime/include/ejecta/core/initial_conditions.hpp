#pragma once
// The initial-conditions stage: what a scenario's bodies are made of and where they start. The
// scenario loader only validates and resolves (scenario.hpp); this stage, which the Simulation
// runs before it creates any other component, adds what follows from the materials:
//   1. create_materials: one EOS per material (a refusal of its constructor is located at the
//      material's map);
//   2. resolve_bodies: a body without `density` takes its material's reference density; a
//      hydrostatic body's structure is solved (hydrostatic.hpp: seed A3 inverted through the
//      EOS, or the exact structure) and its mean density is the structure's (a failure is
//      located at the body's `hydrostatic` key); the scenario is read again with these
//      densities, so that the scene units t_grav and t_ff, every value written in them, and
//      resolved.yaml are final; then the impact block places its two bodies (touching, then the
//      centre-of-momentum frame).
// The Simulation then places the nodes (placers, the impactor's node-mass match, the radial
// remap to the profile) and settles the bodies that ask for it (settling.hpp).
#include <memory>
#include <vector>

#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/eos.hpp"

namespace ejecta::core {

class PluginLoader;

// One EOS instance per material, in the scenario's order. Throws ScenarioError (located at the
// material) when an EOS refuses its parameters.
std::vector<std::shared_ptr<sdk::Eos>> create_materials(const Scenario& scenario, PluginLoader& loader);

// The scenario with its bodies resolved (Scenario::bodies_resolved): densities, structures,
// scene units, resolved.yaml, the impact's positions and velocities. `eos` from
// create_materials. Throws ScenarioError (located) when a structure cannot be built.
Scenario resolve_bodies(const Scenario& scenario, const std::vector<std::shared_ptr<sdk::Eos>>& eos,
                        PluginLoader& loader);

// Both steps, for tools that read a scenario's bodies without running it (verification checks,
// placement comparisons).
Scenario resolve_bodies(const Scenario& scenario, PluginLoader& loader);

}  // namespace ejecta::core
