#pragma once
// The fields the analysis passes read and write, bound once per store layout (sdk::FieldCache):
// a pass that runs every step, or on one snapshot after another, looks a name up only when the
// store it is given has a new layout.
#include <cstddef>
#include <cstdint>
#include <span>

#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/particles.hpp"

namespace ejecta::plugins::analysis {

// What the passes read: the motion of every particle and, where the store has them (has_*),
// the smoothing length, the hydro state, the potential and the body index.
struct PassFields {
  std::size_t n = 0;
  sdk::ConstVec3Span x, v;
  std::span<const double> m;
  std::span<const double> h, rho, P, u, phi;
  std::span<const std::int64_t> body;
  bool has_h = false, has_rho = false, has_P = false, has_u = false, has_phi = false, has_body = false;

  void bind(const sdk::ParticleStore& store) {
    n = store.size();
    x = store.get(sdk::field::position);
    v = store.get(sdk::field::velocity);
    m = store.get(sdk::field::mass);
    auto optional = [&store](const auto& field, auto& values, bool& has) {
      has = store.has(field);
      if (has) values = store.get(field);
    };
    optional(sdk::field::smoothing_length, h, has_h);
    optional(sdk::field::density, rho, has_rho);
    optional(sdk::field::pressure, P, has_P);
    optional(sdk::field::internal_energy, u, has_u);
    optional(sdk::field::potential, phi, has_phi);
    optional(sdk::field::body, body, has_body);
  }
};

// The one field a pass writes (bound-mass's flag, clumps' rank), declared by the pass.
struct OutputField {
  std::span<std::int64_t> values;
  void bind(sdk::ParticleStore& store, const sdk::Field<std::int64_t>& field) { values = store.get(field); }
};

}  // namespace ejecta::plugins::analysis
