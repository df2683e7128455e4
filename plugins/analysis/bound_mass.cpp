#include "bound_mass.hpp"

#include <cmath>
#include <limits>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/format.hpp"
#include "pass_common.hpp"

namespace ejecta::plugins::analysis {

namespace field = sdk::field;

const sdk::Declarations<BoundOptions>& BoundMass::declarations() {
  static const sdk::Declarations<BoundOptions> d = [] {
    sdk::Declarations<BoundOptions> d;
    d.choice("method", &BoundOptions::iterate, bound_methods,
             "seed: one pass in the frame of the lowest-potential particle (the seed's method); iterated: "
             "recompute the potential and the frame from the bound set until it stops changing");
    d.integer("max_iterations", &BoundOptions::max_iterations, "Largest number of recomputations of the iterated method")
        .min(1);
    d.include(potential_declarations());
    return d;
  }();
  return d;
}

BoundMass::BoundMass(const sdk::Parameters& p) : options_(declarations().read(p)) {}

void BoundMass::declare_fields(sdk::ParticleStore& store) { store.declare(bound_field); }

std::vector<std::string> BoundMass::value_names() const {
  return {"bound_mass",  "bound_fraction", "bound_fraction_of_target", "target_bound_fraction",
          "bound_count", "iterations",     "converged",                "seed_bound_fraction"};
}

std::string BoundMass::approximations() const {
  return std::string(options_.iterate ? "iterated" : "seed") + " method, potential by tree walk at theta = " +
         sdk::format_number(options_.theta) + (options_.theta == 0 ? " (direct sum)" : "");
}

sdk::AnalysisResult BoundMass::analyse(sdk::ParticleStore& store, const sdk::AnalysisContext& context) {
  const PassFields& f = fields_.get(store);  // resolved once per store layout
  const BoundSet s = find_bound(f, options_, context.step.tree);
  const auto flags = flag_.get(store, bound_field).values;
  for (std::size_t i = 0; i < s.bound.size(); ++i) flags[i] = s.bound[i];

  const auto m = f.m;
  double total = 0, target_bound = 0;
  const bool has_body = f.has_body && context.scene.target_body >= 0;
  const auto body = has_body ? f.body : std::span<const std::int64_t>{};
  for (std::size_t i = 0; i < m.size(); ++i) {
    total += m[i];
    if (has_body && s.bound[i] && body[i] == context.scene.target_body) target_bound += m[i];
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double m_target = context.scene.target_mass;
  sdk::AnalysisResult r;
  r.values = {
      {"bound_mass", s.mass, sdk::dim::mass},
      {"bound_fraction", total > 0 ? s.mass / total : nan, sdk::dim::none},
      {"bound_fraction_of_target", m_target > 0 ? s.mass / m_target : nan, sdk::dim::none},
      {"target_bound_fraction", m_target > 0 && has_body ? target_bound / m_target : nan, sdk::dim::none},
      {"bound_count", static_cast<double>(s.count), sdk::dim::none},
      {"iterations", static_cast<double>(s.iterations), sdk::dim::none},
      {"converged", s.converged ? 1.0 : 0.0, sdk::dim::none},
      {"seed_bound_fraction", total > 0 ? s.seed_mass / total : nan, sdk::dim::none},
  };
  if (!s.converged)
    r.warnings.push_back("the iterated bound set still changed after " + std::to_string(s.iterations) +
                         " recomputations (max_iterations): the last set is reported");
  return r;
}

}  // namespace ejecta::plugins::analysis
