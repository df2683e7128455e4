// Entry point of libejecta-placers: registers the node placers placer.grid, placer.hcp,
// placer.shells and placer.random (the seed's four methods, section A).
#include <memory>

#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/plugin.hpp"
#include "grid_placer.hpp"
#include "hcp_placer.hpp"
#include "random_placer.hpp"
#include "shells_placer.hpp"

namespace {

template <class P>
void add(ejecta::sdk::Registrar& registrar, const char* doc) {
  registrar.add<ejecta::sdk::Placer>(P::name, "1.0.0", doc, ejecta::sdk::schema_of<P>(),
                                     [](const ejecta::sdk::Parameters& p) { return std::make_unique<P>(p); });
}

void register_all(ejecta::sdk::Registrar& registrar) {
  using namespace ejecta::plugins::placers;
  add<GridPlacer>(registrar, "Simple cubic lattice trimmed to the sphere, centred on its centre of mass");
  add<HcpPlacer>(registrar,
                 "Hexagonal close packing (ABAB) trimmed to the sphere: 12 neighbours at the spacing, the seed's choice");
  add<ShellsPlacer>(registrar,
                    "Concentric spherical shells one spacing apart, golden-spiral nodes, each shell randomly rotated");
  add<RandomPlacer>(registrar, "Uniform random positions (seeded, reproducible), exactly the requested count");
}

}  // namespace

EJECTA_PLUGIN("placers", "1.0.0", register_all)
