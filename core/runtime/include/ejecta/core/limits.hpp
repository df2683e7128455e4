#pragma once
// Limits checked before any work (issue 22).

namespace ejecta::core {

// The most OpenMP threads a run or tool accepts (run.threads, bombardment.threads, --threads):
// far above any machine this targets, far below the counts that crash the OpenMP runtime.
inline constexpr int kMaxThreads = 1024;

}  // namespace ejecta::core
