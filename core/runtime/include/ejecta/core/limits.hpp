#pragma once
// Limits checked before any work (issue 22).
#include <cstdint>
#include <optional>
#include <string>

namespace ejecta::core {

// The most OpenMP threads a run or tool accepts (run.threads, bombardment.threads, --threads):
// far above any machine this targets, far below the counts that crash the OpenMP runtime.
inline constexpr int kMaxThreads = 1024;

// What a run holds per node at the least: its fields (about 40 doubles with hydro) and its
// share of the octree, before any neighbour list. An estimate meant to refuse only what
// cannot fit: a scene it passes may still need several times more.
inline constexpr std::uint64_t kMinBytesPerNode = 400;

// The memory this machine can give a new allocation now: MemAvailable of /proc/meminfo
// (nullopt where it cannot be read; then nothing is refused for memory).
std::optional<std::uint64_t> available_memory();

// Throws sdk::InputError when `bytes` exceed available_memory(): "WHAT needs at least X GiB
// (HOW), more than the Y GiB this machine has available now; HINT". Work that needs more than
// the machine has would end in std::bad_alloc, or in the kernel's OOM killer, after the time it
// took to get there.
void check_memory(std::uint64_t bytes, const std::string& what, const std::string& how, const std::string& hint);

}  // namespace ejecta::core
