#include "radial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/fields.hpp"
#include "pass_common.hpp"

namespace ejecta::plugins::analysis {

namespace field = sdk::field;

const sdk::Declarations<RadialProfileOptions>& RadialProfile::declarations() {
  static const sdk::Declarations<RadialProfileOptions> d = [] {
    using O = RadialProfileOptions;
    sdk::Declarations<BoundOptions> remnant;
    remnant.choice("method", &BoundOptions::iterate, bound_methods,
                   "How the bound remnant is found (as analysis.bound-mass.method)");
    remnant.include(potential_declarations());
    sdk::Declarations<O> d;
    d.integer("bins", &O::bins, "Number of equal-width radial shells").min(1);
    d.real("max_radius", &O::max_radius, sdk::dim::length, "Outer radius of the last shell; unset: the farthest bound particle")
        .no_default()
        .positive();
    d.choice("particles", &O::bound_only, {{"bound", true}, {"all", false}},
             "Bin the bound particles only, or every particle within max_radius");
    d.include(&O::remnant, remnant);
    return d;
  }();
  return d;
}

RadialProfile::RadialProfile(const sdk::Parameters& p) : options_(declarations().read(p)) {}

std::vector<std::string> RadialProfile::value_names() const {
  return {"remnant_mass", "half_mass_radius", "central_density", "max_radius"};
}

sdk::AnalysisResult RadialProfile::analyse(sdk::ParticleStore& store, const sdk::AnalysisContext& context) {
  const PassFields& pf = fields_.get(store);  // resolved once per store layout
  const BoundSet s = find_bound(pf, options_.remnant, context.step.tree);
  const std::size_t n = pf.n;
  const auto x = pf.x;
  const auto v = pf.v;
  const auto m = pf.m;
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = (x[i] - s.centre).norm();

  double r_max = options_.max_radius;
  if (r_max <= 0)
    for (std::size_t i = 0; i < n; ++i)
      if (s.bound[i]) r_max = std::max(r_max, r[i]);
  if (r_max <= 0) r_max = 1.0;  // nothing bound: one empty-looking profile rather than no file
  // The half-mass radius of the bound set.
  std::vector<std::pair<double, double>> by_r;
  for (std::size_t i = 0; i < n; ++i)
    if (s.bound[i]) by_r.emplace_back(r[i], m[i]);
  std::sort(by_r.begin(), by_r.end());
  double half = 0, acc = 0;
  for (const auto& [ri, mi] : by_r) {
    acc += mi;
    if (acc >= 0.5 * s.mass) {
      half = ri;
      break;
    }
  }

  // The fields to average: those the store has.
  struct Column {
    const char* name;
    sdk::Dimension dim;
    std::span<const double> data;
  };
  std::vector<Column> fields;
  struct Candidate {
    const sdk::FieldSpec& spec;
    bool present;
    std::span<const double> data;
  };
  const Candidate candidates[] = {
      {field::density, pf.has_rho, pf.rho}, {field::pressure, pf.has_P, pf.P}, {field::internal_energy, pf.has_u, pf.u}};
  for (const Candidate& c : candidates)
    if (c.present) fields.push_back({c.spec.name.c_str(), c.spec.dimension, c.data});

  const auto nb = static_cast<std::size_t>(options_.bins);
  const std::size_t nf = fields.size();
  std::vector<double> count(nb, 0), mass(nb, 0), speed(nb, 0), radial(nb, 0), sums(nb * nf, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if ((options_.bound_only && !s.bound[i]) || r[i] >= r_max) continue;
    const auto b = std::min(nb - 1, static_cast<std::size_t>(r[i] / r_max * static_cast<double>(nb)));
    const Eigen::Vector3d dv = v[i] - s.velocity;
    count[b] += 1;
    mass[b] += m[i];
    speed[b] += m[i] * dv.norm();
    if (r[i] > 0) radial[b] += m[i] * dv.dot(x[i] - s.centre) / r[i];
    for (std::size_t f = 0; f < nf; ++f) sums[b * nf + f] += m[i] * fields[f].data[i];
  }

  sdk::AnalysisTable t{"profile", {"r_inner", "r_outer", "count", "mass", "shell_density"},
                       {sdk::dim::length, sdk::dim::length, sdk::dim::none, sdk::dim::mass, sdk::dim::density}, {}};
  for (const auto& f : fields) {
    t.columns.push_back(f.name);
    t.dimensions.push_back(f.dim);
  }
  t.columns.insert(t.columns.end(), {"speed", "radial_velocity"});
  t.dimensions.insert(t.dimensions.end(), {sdk::dim::speed, sdk::dim::speed});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double dr = r_max / static_cast<double>(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const double r0 = dr * static_cast<double>(b), r1 = dr * static_cast<double>(b + 1);
    const double volume = 4.0 / 3.0 * sdk::constants::pi * (r1 * r1 * r1 - r0 * r0 * r0);
    const double inv = mass[b] > 0 ? 1.0 / mass[b] : nan;
    std::vector<double> row{r0, r1, count[b], mass[b], mass[b] / volume};
    for (std::size_t f = 0; f < nf; ++f) row.push_back(sums[b * nf + f] * inv);
    row.push_back(speed[b] * inv);
    row.push_back(radial[b] * inv);
    t.rows.push_back(std::move(row));
  }
  const double central = !fields.empty() && fields[0].name == field::density.name ? t.rows[0][5] : t.rows[0][4];
  sdk::AnalysisResult res;
  res.values = {{"remnant_mass", s.mass, sdk::dim::mass},
                {"half_mass_radius", half, sdk::dim::length},
                {"central_density", central, sdk::dim::density},
                {"max_radius", r_max, sdk::dim::length}};
  res.tables.push_back(std::move(t));
  return res;
}

}  // namespace ejecta::plugins::analysis
