#include "courant_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <span>
#include <string>

#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/units.hpp"
#include "particle_id.hpp"

namespace ejecta::plugins::timestep {
namespace {

constexpr const char* kLabel = "timestep.courant";


// A signal speed that can neither vote nor abstain: NaN, infinite or negative.
bool bad_signal_speed(double v) { return !(std::isfinite(v) && v >= 0.0); }
// A voting particle (v_sig > 0) needs a finite, positive smoothing length.
bool bad_smoothing_length(double h) { return !(std::isfinite(h) && h > 0.0); }

}  // namespace

const sdk::Declarations<CourantCriterionOptions>& CourantCriterion::declarations() {
  static const sdk::Declarations<CourantCriterionOptions> d = [] {
    sdk::Declarations<CourantCriterionOptions> d;
    d.real("factor", &CourantCriterionOptions::factor, sdk::dim::none,
           "Courant number C of dt = C min_i h_i / v_sig,i, with v_sig,i the largest pairwise signal "
           "speed over the neighbours (Monaghan 1997, includes the viscosity) and h_i the smoothing "
           "length, or an anisotropic kernel's shortest axis (hydro.asph); particles with "
           "v_sig = 0 do not vote")
        .positive()
        .max(1.0);
    return d;
  }();
  return d;
}

CourantCriterion::CourantCriterion(const sdk::Parameters& parameters)
    : CourantCriterion(declarations().read(parameters)) {}

CourantCriterion::CourantCriterion(const CourantCriterionOptions& options) : options_(options) {}

void CourantCriterion::declare_fields(sdk::ParticleStore& /*store*/) {
  // Nothing: the hydro solver declares smoothing_length and signal_speed (see setup).
}

void CourantFields::bind(const sdk::ParticleStore& store) {
  shortest_axis = store.has(sdk::field::shortest_smoothing_axis);
  smoothing_length = store.get(shortest_axis ? sdk::field::shortest_smoothing_axis : sdk::field::smoothing_length);
  signal_speed = store.get(sdk::field::signal_speed);
}

void CourantCriterion::check_fields(const sdk::ParticleStore& store) const {
  if (!store.has(sdk::field::smoothing_length) || !store.has(sdk::field::signal_speed))
    throw sdk::InputError(std::string(kLabel) +
                          ": needs a hydro solver (physics.hydro): the signal speed comes from it");
}

void CourantCriterion::setup(sdk::ParticleStore& store, const sdk::SceneInfo& /*scene*/) { check_fields(store); }

double CourantCriterion::vote(const sdk::ParticleStore& store,
                              const sdk::TimestepContext& /*ctx*/) {
  // Resolved once per store layout: no lookup per vote or particle.
  const CourantFields& f = fields_.get(store);
  const std::span<const double> h_span = f.smoothing_length;
  const std::span<const double> v_span = f.signal_speed;
  const auto n = static_cast<std::int64_t>(v_span.size());
  const double* __restrict h = h_span.data();
  const double* __restrict v_sig = v_span.data();

  // min h / v_sig over the particles with v_sig > 0; a NaN never wins a min comparison, so bad
  // values are counted separately and named below, off the hot path.
  constexpr double inf = std::numeric_limits<double>::infinity();
  double t_min = inf;
  std::int64_t bad = 0;
#pragma omp parallel for schedule(static) reduction(min : t_min) reduction(+ : bad)
  for (std::int64_t i = 0; i < n; ++i) {
    const double vi = v_sig[i];
    const bool votes = vi > 0.0;
    bad += (bad_signal_speed(vi) || (votes && bad_smoothing_length(h[i]))) ? 1 : 0;
    const double t = votes ? h[i] / vi : inf;
    t_min = t < t_min ? t : t_min;
  }

  if (bad > 0) {
    const std::string length = f.shortest_axis ? "shortest kernel axis" : "smoothing length";
    for (std::int64_t i = 0; i < n; ++i) {
      const double vi = v_sig[i];
      std::string what;
      if (bad_signal_speed(vi))
        what = "signal speed " + sdk::format_number(vi) + " m s^-1 (" + length + " " + sdk::format_number(h[i]) + " m)";
      else if (vi > 0.0 && bad_smoothing_length(h[i]))
        what = length + " " + sdk::format_number(h[i]) + " m (signal speed " + sdk::format_number(vi) + " m s^-1)";
      else
        continue;
      throw sdk::RuntimeError(std::string(kLabel) + ": particle " + std::to_string(i) +
                              particle_id(store, i) + " has " + what +
                              "; no Courant step h / v_sig can be derived from it");
    }
  }
  last_crossing_time_ = t_min;

  // Nobody voted (no particle has a neighbour moving or sounding): +infinity, the "no vote".
  if (t_min == inf) return inf;

  const double dt = options_.factor * t_min;
  if (!(dt > 0.0))
    throw sdk::RuntimeError(std::string(kLabel) + ": time step underflows to " + sdk::format_number(dt) +
                            " s (min h / v_sig = " + sdk::format_number(t_min) + " s)");
  return dt;
}

// Individual steps: dt_i = C h_i / v_sig,i for each active particle with v_sig > 0.
void CourantCriterion::vote_each(const sdk::ParticleStore& store, const sdk::TimestepContext& ctx,
                                 std::span<const std::uint32_t> active, std::span<double> dt) {
  const CourantFields& f = fields_.get(store);
  const double* __restrict h = f.smoothing_length.data();
  const double* __restrict v_sig = f.signal_speed.data();
  const double C = options_.factor;
  const auto count = static_cast<std::int64_t>(active.empty() ? dt.size() : active.size());
  std::int64_t bad = 0;
#pragma omp parallel for schedule(static) reduction(+ : bad)
  for (std::int64_t k = 0; k < count; ++k) {
    const std::size_t i = active.empty() ? static_cast<std::size_t>(k) : active[static_cast<std::size_t>(k)];
    const double vi = v_sig[i];
    const bool votes = vi > 0.0;
    bad += (bad_signal_speed(vi) || (votes && bad_smoothing_length(h[i]))) ? 1 : 0;
    if (votes) dt[i] = std::min(dt[i], C * h[i] / vi);
  }
  if (bad > 0) vote(store, ctx);  // names the first bad particle and throws
}

}  // namespace ejecta::plugins::timestep
