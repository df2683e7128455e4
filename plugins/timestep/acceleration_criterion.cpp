#include "acceleration_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/units.hpp"
#include "particle_id.hpp"

namespace ejecta::plugins::timestep {
namespace {

constexpr const char* kLabel = "timestep.acceleration";


}  // namespace

const sdk::Declarations<AccelerationCriterionOptions>& AccelerationCriterion::declarations() {
  static const sdk::Declarations<AccelerationCriterionOptions> d = [] {
    using O = AccelerationCriterionOptions;
    sdk::Declarations<O> d;
    d.real("fraction", &O::fraction, sdk::dim::none,
           "Fraction f of the acceleration time sqrt(L / a_max) (seed A2) taken as the step")
        .positive()
        .max(10.0);
    d.real("length", &O::length, sdk::dim::length,
           "Length scale L of A2; when unset, the resolution length of the active physics "
           "(the gravitational softening or the smoothing length)")
        .positive()
        .finite();
    return d;
  }();
  return d;
}

AccelerationCriterion::AccelerationCriterion(const sdk::Parameters& parameters)
    : AccelerationCriterion(declarations().read(parameters)) {}

AccelerationCriterion::AccelerationCriterion(const AccelerationCriterionOptions& options)
    : options_(options) {}

void AccelerationFields::bind(const sdk::ParticleStore& store) { acceleration = store.get(sdk::field::acceleration); }

void AccelerationCriterion::declare_fields(sdk::ParticleStore& store) {
  // Declared here too, so that the field exists whoever else is active.
  store.declare(sdk::field::acceleration);
}

double AccelerationCriterion::vote(const sdk::ParticleStore& store,
                                   const sdk::TimestepContext& ctx) {
  const double L = options_.length ? *options_.length : ctx.length_scale;
  if (!(std::isfinite(L) && L > 0.0))
    throw sdk::RuntimeError(std::string(kLabel) +
                            ": no length scale L for sqrt(L / a_max): `length` is not set and the "
                            "active physics gives none (length_scale = " +
                            sdk::format_number(L) + " m); set timestep.acceleration.length");

  // Resolved once per store layout: no lookup per vote or particle.
  const sdk::ConstVec3Span a = fields_.get(store).acceleration;
  const auto n = static_cast<std::int64_t>(a.size());
  const double* __restrict ax = a.x;
  const double* __restrict ay = a.y;
  const double* __restrict az = a.z;

  // max |a|^2; a NaN never wins a max comparison, so it is counted separately.
  double a2_max = 0.0;
  std::int64_t non_finite = 0;
#pragma omp parallel for schedule(static) reduction(max : a2_max) reduction(+ : non_finite)
  for (std::int64_t i = 0; i < n; ++i) {
    const double a2 = ax[i] * ax[i] + ay[i] * ay[i] + az[i] * az[i];
    non_finite += std::isfinite(a2) ? 0 : 1;
    a2_max = a2 > a2_max ? a2 : a2_max;
  }

  double a_max = std::sqrt(a2_max);
  if (non_finite > 0) {
    // Off the hot path: name the first culprit, or recover |a| when only a^2 overflowed.
    a_max = 0.0;
    for (std::int64_t i = 0; i < n; ++i) {
      if (!(std::isfinite(ax[i]) && std::isfinite(ay[i]) && std::isfinite(az[i]))) {
        const double bad = std::sqrt(ax[i] * ax[i] + ay[i] * ay[i] + az[i] * az[i]);
        throw sdk::RuntimeError(std::string(kLabel) + ": a_max is not finite (" +
                                sdk::format_number(bad) + " m s^-2): particle " + std::to_string(i) +
                                particle_id(store, i) + " has acceleration (" + sdk::format_number(ax[i]) + ", " +
                                sdk::format_number(ay[i]) + ", " + sdk::format_number(az[i]) +
                                ") m s^-2; no time step can be derived from it");
      }
      const double mag = std::hypot(ax[i], ay[i], az[i]);
      a_max = mag > a_max ? mag : a_max;
    }
    if (!std::isfinite(a_max))
      throw sdk::RuntimeError(std::string(kLabel) + ": a_max = " + sdk::format_number(a_max) +
                              " m s^-2 is not finite; cannot give a time step");
  }
  last_a_max_ = a_max;
  last_length_ = L;

  // A body at rest (or in free fall with no forces yet) gives no constraint: +infinity, the
  // "no vote" of the SDK. Never 0: a zero step that nobody notices stalls the run.
  if (a_max == 0.0) return std::numeric_limits<double>::infinity();

  // A2: dt = f sqrt(L / a_max).
  const double dt = options_.fraction * std::sqrt(L / a_max);
  if (!(dt > 0.0))
    throw sdk::RuntimeError(std::string(kLabel) + ": time step underflows to " + sdk::format_number(dt) +
                            " s (a_max = " + sdk::format_number(a_max) + " m s^-2, L = " + sdk::format_number(L) +
                            " m)");
  return dt;
}

// Individual steps: A2 per particle, dt_i = f sqrt(L / |a_i|), with the same L as the global vote.
void AccelerationCriterion::vote_each(const sdk::ParticleStore& store, const sdk::TimestepContext& ctx,
                                      std::span<const std::uint32_t> active, std::span<double> dt) {
  const double L = options_.length ? *options_.length : ctx.length_scale;
  const sdk::ConstVec3Span a = fields_.get(store).acceleration;
  const double f = options_.fraction;
  const auto count = static_cast<std::int64_t>(active.empty() ? dt.size() : active.size());
  std::int64_t bad = !(std::isfinite(L) && L > 0.0) ? 1 : 0;
#pragma omp parallel for schedule(static) reduction(+ : bad)
  for (std::int64_t k = 0; k < count; ++k) {
    const std::size_t i = active.empty() ? static_cast<std::size_t>(k) : active[static_cast<std::size_t>(k)];
    const double a2 = a.x[i] * a.x[i] + a.y[i] * a.y[i] + a.z[i] * a.z[i];
    bad += std::isfinite(a2) ? 0 : 1;
    if (a2 > 0.0) dt[i] = std::min(dt[i], f * std::sqrt(L / std::sqrt(a2)));
  }
  if (bad > 0) vote(store, ctx);  // names the culprit (or the missing length scale) and throws
}

}  // namespace ejecta::plugins::timestep
