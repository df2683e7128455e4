#pragma once
// What the criteria share for their error messages.
#include <cstdint>
#include <string>

#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/particles.hpp"

namespace ejecta::plugins::timestep {

// " (id 42)" when the store carries particle ids, for an error message (off the hot path: it
// looks the field up).
inline std::string particle_id(const sdk::ParticleStore& store, std::int64_t i) {
  if (!store.has(sdk::field::id)) return {};
  return " (id " + std::to_string(store.get(sdk::field::id)[static_cast<std::size_t>(i)]) + ")";
}

}  // namespace ejecta::plugins::timestep
