// Entry point of libejecta-gravity-octree: registers gravity.octree.
#include <memory>

#include "ejecta/sdk/plugin.hpp"
#include "octree_gravity.hpp"

namespace {

void register_all(ejecta::sdk::Registrar& registrar) {
  using ejecta::plugins::gravity_octree::OctreeGravity;
  registrar.add<ejecta::sdk::Gravity>(
      OctreeGravity::name, "1.0.0",
      "Barnes-Hut tree, O(N log N): monopole + quadrupole nodes, opening angle theta (or a relative "
      "criterion), grouped walks, kernel softening",
      OctreeGravity::declarations().schema(), [](const ejecta::sdk::Parameters& p) {
        return std::make_unique<OctreeGravity>(p);
      },
      &OctreeGravity::check_scene);
}

}  // namespace

EJECTA_PLUGIN("gravity-octree", "1.0.0", register_all)
