// libFuzzer target: the HDF5 snapshot reader (`ejecta analyze`, `ejecta verify`) on arbitrary
// bytes. Every input must end in a snapshot or in an sdk::InputError naming the file; anything
// else is a bug. The checkpoint reader (restart) gets the same bytes. Seeds:
// tests/fuzz/corpus/snapshot/ (a small real snapshot and checkpoint, and cut copies).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "ejecta/core/io/checkpoint.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/particles.hpp"

namespace {

// The readers take a path: one scratch file per process, rewritten for each input.
const std::filesystem::path& scratch() {
  static const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("ejecta-fuzz-snapshot-" + std::to_string(::getpid()) + ".h5");
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(scratch(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)ejecta::core::verification::read_snapshot(scratch());
  } catch (const ejecta::sdk::InputError&) {
  }
  try {
    ejecta::sdk::ParticleStore store;
    (void)ejecta::io::read_checkpoint(scratch(), store);
  } catch (const ejecta::sdk::InputError&) {
  }
  return 0;
}
