#pragma once
// Reading a finished run's output folder for verification: its snapshots (SWIFT layout, written by
// core/runtime/src/io/snapshot.cpp) and diagnostics.csv (core/runtime/src/io/diagnostics_sink.cpp). Every problem
// (missing folder or file, unreadable HDF5, a dataset of the wrong shape, a malformed CSV) throws
// sdk::InputError naming the path: to `ejecta verify` the run folder is its input.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ejecta/sdk/component.hpp"

namespace ejecta::core::verification {

// One snapshot's particles (the PartType0 group when it exists, PartType1 otherwise).
// Positions are the stored Coordinates minus the Header attribute Shift, i.e. simulation
// coordinates. A dataset absent from the file leaves its vector empty.
struct Snapshot {
  std::filesystem::path path;
  double time = 0.0;  // Header attribute Time [s]
  std::size_t size() const { return mass.size(); }
  std::array<std::vector<double>, 3> position, velocity;  // Coordinates - Shift, Velocities
  std::vector<double> mass;                               // Masses (always present)
  std::vector<double> density, pressure, internal_energy, sound_speed, smoothing_length;
  std::vector<double> potential;  // Potentials [J/kg] (runs with gravity)
  std::vector<std::int64_t> id, body, material;  // ParticleIDs, BodyIDs, MaterialIDs
  std::vector<std::int64_t> bound;                // BoundFlags (analysis bound-mass)
  // The run's scene (/Scene; has_scene false for snapshots written before it existed).
  bool has_scene = false;
  sdk::SceneInfo scene;
  std::int64_t step = 0;  // Header attribute Step
};

// The run's snapshot_NNNN.h5 files ordered by NNNN. Throws sdk::InputError when the folder does
// not exist or holds none.
std::vector<std::filesystem::path> snapshot_files(const std::filesystem::path& run_dir);

Snapshot read_snapshot(const std::filesystem::path& file);

// Throws sdk::InputError, naming the file and the first offending particle (index and id), for a
// snapshot with no particles, a non-finite position or velocity, or a mass that is not positive
// and finite: input an analysis would turn into nonsense (a NaN "clump", a nan fraction).
void check_particles(const Snapshot& s);

// Throws sdk::InputError naming `what` (a dataset such as "Densities") and the file when the
// vector is empty (the snapshot lacks that dataset).
void require_dataset(const Snapshot& s, const std::vector<double>& data, const std::string& what);

// diagnostics.csv: the header's column names and every row as numbers (the `limited_by` column and
// other text cells are NaN).
struct Diagnostics {
  std::filesystem::path path;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // The values of one column; sdk::InputError naming the file when there is no such column.
  std::vector<double> column(const std::string& name) const;
};
Diagnostics read_diagnostics(const std::filesystem::path& file);

}  // namespace ejecta::core::verification
