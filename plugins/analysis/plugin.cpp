// Entry point of libejecta-analysis: registers the analysis passes bound-mass (the seed's
// question: how much of the target stays bound), clumps, conservation and radial-profile.
#include <memory>

#include "bound_mass.hpp"
#include "clumps.hpp"
#include "conservation.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/plugin.hpp"
#include "radial_profile.hpp"

namespace {

template <class P>
void add(ejecta::sdk::Registrar& registrar, const char* doc) {
  registrar.add<ejecta::sdk::Analysis>(P::name, "1.0.0", doc, ejecta::sdk::schema_of<P>(),
                                       [](const ejecta::sdk::Parameters& p) { return std::make_unique<P>(p); });
}

void register_all(ejecta::sdk::Registrar& registrar) {
  using namespace ejecta::plugins::analysis;
  add<BoundMass>(registrar,
                 "Mass bound to the largest remnant: negative energy in the frame of the lowest-potential particle "
                 "(the seed's method), or iterated on the bound set");
  add<Clumps>(registrar, "Friends-of-friends clumps: largest and second-largest remnant, fragment mass distribution");
  add<Conservation>(registrar, "Drift of energy, linear and angular momentum since t = 0, with a warning threshold");
  add<RadialProfile>(registrar, "Density, pressure, internal energy and speed in radial shells about the bound remnant");
}

}  // namespace

EJECTA_PLUGIN("analysis", "1.0.0", register_all)
