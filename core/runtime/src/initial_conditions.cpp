// The initial-conditions stage's first part (initial_conditions.hpp): materials, densities,
// hydrostatic structures, scene units and the impact geometry.
#include "ejecta/core/initial_conditions.hpp"

#include <cmath>
#include <stdexcept>

#include "ejecta/core/hydrostatic.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/radial_profile.hpp"
#include "ejecta/sdk/error.hpp"

namespace ejecta::core {

namespace {

[[noreturn]] void throw_located(ProblemList& problems, const Scenario& s) {
  problems.add_source(s.source.string(), s.source_text);
  throw ScenarioError(problems);
}

// The line of centres at contact: angle `angle` from the approach direction (+x, the impactor
// moving along -x) in the x-y plane, tilted out of it by `offset_angle`, so the impact
// parameter is d sin(angle) for a zero offset. Then, if asked, the centre-of-momentum frame.
void place_impact(Scenario& s) {
  const ImpactSpec& spec = *s.impact;
  BodySpec& t = s.bodies[spec.target];
  BodySpec& m = s.bodies[spec.impactor];
  const double d = t.radius + m.radius + spec.separation;
  const double a = spec.angle, o = spec.offset_angle;
  const Eigen::Vector3d direction(std::cos(a) * std::cos(o), std::sin(a) * std::cos(o), std::sin(o));
  t.position.setZero();
  t.velocity.setZero();
  m.position = d * direction;
  m.velocity = Eigen::Vector3d(-spec.speed, 0.0, 0.0);
  if (!spec.centre_of_momentum) return;
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), p_tot = Eigen::Vector3d::Zero();
  for (const auto& b : s.bodies) {
    mass += b.mass();
    com += b.mass() * b.position;
    p_tot += b.mass() * b.velocity;
  }
  if (mass > 0)
    for (auto& b : s.bodies) {
      b.position -= com / mass;
      b.velocity -= p_tot / mass;
    }
}

}  // namespace

std::vector<std::shared_ptr<sdk::Eos>> create_materials(const Scenario& s, PluginLoader& loader) {
  std::vector<std::shared_ptr<sdk::Eos>> eos;
  ProblemList problems;
  for (const auto& m : s.materials) {
    try {
      eos.push_back(loader.registry().create<sdk::Eos>(m.eos.name, m.eos.params));
    } catch (const sdk::InputError& err) {
      problems.add(m.where, "materials." + m.name + ": " + err.what());
      eos.push_back(nullptr);
    }
  }
  if (!problems.empty()) throw_located(problems, s);
  return eos;
}

Scenario resolve_bodies(const Scenario& first, const std::vector<std::shared_ptr<sdk::Eos>>& eos, PluginLoader& loader) {
  if (first.bodies_resolved) return first;
  ProblemList problems;
  BodyDensities densities;
  std::vector<std::shared_ptr<const HydrostaticProfile>> structures(first.bodies.size());
  std::vector<std::shared_ptr<const DensityProfile>> tables(first.bodies.size());
  for (std::size_t i = 0; i < first.bodies.size(); ++i) {
    const BodySpec& body = first.bodies[i];
    const sdk::Eos* material = body.material >= 0 ? eos.at(body.material).get() : nullptr;
    if (body.hydrostatic != HydrostaticMethod::none && material) {
      HydrostaticRequest req;
      req.radius = body.radius;
      req.eos = material;
      req.internal_energy = body.internal_energy;
      req.method = body.hydrostatic;
      try {
        auto st = std::make_shared<const HydrostaticProfile>(hydrostatic_profile(req));
        tables[i] = std::make_shared<const DensityProfile>(DensityProfile::tabulated(st->r, st->density, st->enclosed_mass));
        structures[i] = std::move(st);
      } catch (const std::runtime_error& err) {
        problems.add(body.hydrostatic_where, "bodies." + body.name + ".hydrostatic: " + err.what());
        continue;
      }
      // The mean density of the tabulated profile the nodes follow, so that mass = density x volume.
      densities[body.name] = tables[i]->mean_density();
    } else if (body.density_from_material && material) {
      densities[body.name] = material->reference_density();
    }
  }
  if (!problems.empty()) throw_located(problems, first);

  // The second reading: the same text and overrides, the densities known.
  Scenario s = load_scenario_text(first.source_text, first.source.string(), ScenarioOptions{first.overrides}, loader,
                                  &densities);
  s.source = first.source;
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    if (structures[i]) {
      s.bodies[i].table = tables[i];
      s.bodies[i].structure = structures[i];
    }
  if (s.impact) place_impact(s);
  s.bodies_resolved = true;
  return s;
}

Scenario resolve_bodies(const Scenario& scenario, PluginLoader& loader) {
  if (scenario.bodies_resolved) return scenario;
  return resolve_bodies(scenario, create_materials(scenario, loader), loader);
}

}  // namespace ejecta::core
