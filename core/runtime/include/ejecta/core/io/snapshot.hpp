#pragma once
// HDF5 snapshots laid out like SWIFT/GADGET snapshots, with an XDMF sidecar for ParaView and a
// time-series XDMF for the whole run. Only fields that exist in the store are written.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ejecta/sdk/component.hpp"
#include "ejecta/sdk/particles.hpp"

namespace ejecta::io {

struct SnapshotInfo {
  double time = 0.0;            // [s]
  std::int64_t step = 0;
  std::int64_t index = 0;       // NNNN in snapshot_NNNN.h5
  std::string code_version;     // "ejecta 0.1.0 (git abc123)"
  std::string scenario_yaml;    // resolved.yaml text, stored for provenance
  double box_size = 0.0;        // [m]: side of a cube holding every particle (yt wants one)
  // Added to positions when they are written, so that Coordinates lie in [0, box_size]^3 as
  // SWIFT/GADGET readers (yt) assume; recorded as the Header attribute "Shift" [m].
  double shift[3] = {0.0, 0.0, 0.0};
  // The run's scene facts (target body and mass, spacing, ...), written to the group /Scene so
  // that `ejecta analyze` tells passes what the run told them.
  sdk::SceneInfo scene;
};

// The file name of snapshot number `index` in a run folder: "snapshot_0007.h5" (four digits at
// least). Whatever writes snapshots or names one (the sink, the guard's message, `ejecta
// analyze`) spells it through this function.
std::string snapshot_file_name(std::int64_t index);

// The snapshot group that holds the store's particles, chosen by what they are, as SWIFT does:
// "PartType0" (SPH gas) when the store has the field "smoothing_length", otherwise "PartType1"
// (collisionless, N-body). Its trailing digit is the particle type, the slot of the Header's
// NumPart_* arrays that counts them. Readers of snapshots (tests, analysis) should name the group
// through this function rather than spell it.
std::string particle_group(const sdk::ParticleStore& store);

// Writes `h5_path` (atomically) and its XDMF sidecar (same stem, .xmf).
// Layout: /Header (GADGET attributes: NumPart_ThisFile, NumPart_Total, NumPart_Total_HighWord,
// MassTable, Time, Redshift, BoxSize, Shift, NumFilesPerSnapshot, Dimension, Flag_*), /Units,
// /RuntimePars, /Policy, /Parameters, /Code, /Scene (attributes Spacing, TotalMass, MeanDensity,
// Radius, EndTime, TargetBody, TargetMass; SI), and /<particle_group(store)>/<output_name> for every
// field of the store that has an output name. Each dataset carries SWIFT-style unit attributes.
// Coordinates are the positions plus info.shift. The output names "SmoothingLength", "Density",
// "InternalEnergy" and "Potential" are reserved for hard links that yt 4.1 reads (see
// snapshot.cpp); a field with one of them is refused.
void write_snapshot(const std::filesystem::path& h5_path, const sdk::ParticleStore& store,
                    const SnapshotInfo& info);

struct SnapshotRecord {
  std::filesystem::path h5_path;  // relative to the time-series file's folder
  double time = 0.0;
};

// The run's time-series XDMF (a temporal collection of every snapshot written so far), so
// ParaView plays the run as an animation. `store` supplies which fields exist and the group
// (particle_group) they are in.
void write_time_series_xdmf(const std::filesystem::path& xmf_path,
                            const std::vector<SnapshotRecord>& snapshots,
                            const sdk::ParticleStore& store);

// The same file after `snapshots.back()` was added to a series whose file already holds every
// earlier one: the new grid is written in place over the closing tags (which it then repeats),
// so a run's snapshots cost O(1) each instead of O(snapshots) (a run with a snapshot every step
// used to slow to seconds per snapshot after a few thousand). Falls back to
// write_time_series_xdmf when the file is missing or does not end with the closing tags this
// writer leaves (an older or damaged file). The result is byte for byte the whole file's.
// A crash in the middle of the append can leave the file unfinished; a restart rewrites it
// whole from the checkpoint's records.
void append_time_series_xdmf(const std::filesystem::path& xmf_path,
                             const std::vector<SnapshotRecord>& snapshots,
                             const sdk::ParticleStore& store);

}  // namespace ejecta::io
