#pragma once
// Checkpoints: every field of the store, bit for bit, and the scheduler's state, in one HDF5
// file (written atomically). A run restarted from a checkpoint continues exactly.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "ejecta/sdk/particles.hpp"

namespace ejecta::io {

struct CheckpointState {
  std::int64_t step = 0;
  double time = 0.0;
  std::map<std::string, double> reals;            // scheduler state (next output times, ...)
  std::map<std::string, std::int64_t> integers;   // counters (snapshot index, ...)
  std::map<std::string, std::string> texts;       // resolved scenario, diagnostics so far, ...
};

void write_checkpoint(const std::filesystem::path& path, const sdk::ParticleStore& store,
                      const CheckpointState& state);

// Declares every field found in the file (specs must agree with fields already declared),
// resizes the store and fills it; returns the scheduler state. Throws sdk::InputError for a
// file that is not an Ejecta checkpoint.
CheckpointState read_checkpoint(const std::filesystem::path& path, sdk::ParticleStore& store);

// The scheduler state alone (the resolved scenario among its texts), with every check
// read_checkpoint makes of the header, the field descriptions and the checksum; the particle
// data is not read. For comparing a checkpoint with the scenario that asks to continue it.
CheckpointState read_checkpoint_state(const std::filesystem::path& path);

}  // namespace ejecta::io
