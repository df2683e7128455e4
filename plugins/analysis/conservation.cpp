#include "conservation.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "ejecta/sdk/format.hpp"

namespace ejecta::plugins::analysis {

Totals totals_of(const PassFields& f) {
  Totals t;
  const std::size_t n = f.n;
  if (n == 0) return t;
  const auto x = f.x;
  const auto v = f.v;
  const auto m = f.m;
  const bool has_u = f.has_u;
  const bool has_phi = f.has_phi;
  const auto u = f.u;
  const auto phi = f.phi;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = x[i], vi = v[i];
    t.kinetic += 0.5 * m[i] * vi.squaredNorm();
    if (has_u) t.internal += m[i] * u[i];
    if (has_phi) t.potential += 0.5 * m[i] * phi[i];
    t.momentum += m[i] * vi;
    const Eigen::Vector3d li = m[i] * xi.cross(vi);
    t.angular_momentum += li;
    t.momentum_scale += m[i] * vi.norm();
    t.angular_momentum_scale += li.norm();
  }
  return t;
}

const sdk::Declarations<ConservationOptions>& Conservation::declarations() {
  static const sdk::Declarations<ConservationOptions> d = [] {
    sdk::Declarations<ConservationOptions> d;
    d.real("warn_above", &ConservationOptions::warn_above, sdk::dim::none,
           "Log a warning when any of the three drifts exceeds this")
        .positive();
    return d;
  }();
  return d;
}

void Conservation::begin(const sdk::ParticleStore& store, const sdk::AnalysisContext& /*context*/) {
  reference_ = totals_of(fields_.get(store));
  have_reference_ = true;
}

std::vector<std::string> Conservation::value_names() const {
  return {"e_kin", "e_int", "e_pot", "e_tot", "energy_drift", "momentum_drift", "angular_momentum_drift"};
}

sdk::AnalysisResult Conservation::analyse(sdk::ParticleStore& store, const sdk::AnalysisContext& context) {
  const Totals now = totals_of(fields_.get(store));
  if (!have_reference_) begin(store, context);  // no t = 0 state was offered: drifts from now
  const Totals& r = reference_;
  const double e_scale = std::abs(r.kinetic) + std::abs(r.internal) + std::abs(r.potential);
  auto ratio = [](double change, double scale) { return scale > 0 ? change / scale : 0.0; };
  const double de = ratio(now.energy() - r.energy(), e_scale);
  const double dp = ratio((now.momentum - r.momentum).norm(), r.momentum_scale > 0 ? r.momentum_scale : now.momentum_scale);
  const double dl = ratio((now.angular_momentum - r.angular_momentum).norm(),
                          r.angular_momentum_scale > 0 ? r.angular_momentum_scale : now.angular_momentum_scale);
  sdk::AnalysisResult res;
  res.values = {{"e_kin", now.kinetic, sdk::dim::energy},
                {"e_int", now.internal, sdk::dim::energy},
                {"e_pot", now.potential, sdk::dim::energy},
                {"e_tot", now.energy(), sdk::dim::energy},
                {"energy_drift", de, sdk::dim::none},
                {"momentum_drift", dp, sdk::dim::none},
                {"angular_momentum_drift", dl, sdk::dim::none}};
  const std::pair<const char*, double> drifts[] = {{"energy", de}, {"momentum", dp}, {"angular momentum", dl}};
  for (const auto& [what, d] : drifts)
    if (std::abs(d) > warn_above_)
      res.warnings.push_back(std::string(what) + " drift " + sdk::format_number(d) + " since t = 0 exceeds warn_above = " +
                             sdk::format_number(warn_above_) + " at t = " + sdk::format_number(context.step.time) + " s");
  return res;
}

sdk::AnalysisState Conservation::save() const {
  if (!have_reference_) return {};
  const Totals& r = reference_;
  return {{"kinetic", r.kinetic}, {"internal", r.internal}, {"potential", r.potential},
          {"px", r.momentum.x()}, {"py", r.momentum.y()}, {"pz", r.momentum.z()},
          {"lx", r.angular_momentum.x()}, {"ly", r.angular_momentum.y()}, {"lz", r.angular_momentum.z()},
          {"p_scale", r.momentum_scale}, {"l_scale", r.angular_momentum_scale}};
}

void Conservation::restore(const sdk::AnalysisState& s) {
  if (s.empty()) return;
  auto get = [&](const char* k) { auto it = s.find(k); return it == s.end() ? 0.0 : it->second; };
  reference_.kinetic = get("kinetic");
  reference_.internal = get("internal");
  reference_.potential = get("potential");
  reference_.momentum = {get("px"), get("py"), get("pz")};
  reference_.angular_momentum = {get("lx"), get("ly"), get("lz")};
  reference_.momentum_scale = get("p_scale");
  reference_.angular_momentum_scale = get("l_scale");
  have_reference_ = true;
}

}  // namespace ejecta::plugins::analysis
