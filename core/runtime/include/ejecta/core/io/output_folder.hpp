#pragma once
// The output folder of one run, held for the run's lifetime, so that two runs never mix their
// files (issue 22):
// - a lock: the file .ejecta.lock in the folder, held with flock(2) while the run lives (the
//   kernel releases it when the process ends, however it ends). A second run into the folder
//   is refused, naming the first one's process id.
// - earlier results: a folder that holds another run's output (manifest.json, diagnostics.csv,
//   snapshots or checkpoints) is refused unless the run continues it (--restart) or replaces it
//   (--overwrite: the earlier run's files are removed first; files Ejecta does not write, such
//   as a user's notes, are kept).
// Both refusals are sdk::InputError (exit 2), raised before anything in the folder changes.
#include <filesystem>
#include <string>
#include <vector>

namespace ejecta::io {

class OutputFolder {
 public:
  enum class Earlier { refuse, overwrite, continue_run };
  // Creates the folder if needed, takes the lock, then applies `earlier` to what it holds.
  OutputFolder(const std::filesystem::path& dir, Earlier earlier);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // What --overwrite removed (files and folders directly in the output folder).
  const std::vector<std::filesystem::path>& removed() const { return removed_; }

  // The names of the files and folders a run writes directly in its output folder.
  static bool written_by_a_run(const std::filesystem::path& name);

 private:
  int fd_ = -1;
  std::vector<std::filesystem::path> removed_;
};

}  // namespace ejecta::io
