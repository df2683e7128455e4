#pragma once
// EJECTA_SIMD_CLONES: compile a hot function for several x86-64 levels (AVX-512, AVX2, the
// baseline) and let the loader pick one per CPU (an ifunc), so the baseline build runs the widest
// vectors the CPU has. A machine always takes the same path, so results are bitwise reproducible
// there. Put it on a function called once per target (not per pair): the call is indirect. Off
// under sanitizers and with clang (the fuzz build), where target_clones is not supported alike.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(EJECTA_NO_TARGET_CLONES)
#define EJECTA_SIMD_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define EJECTA_SIMD_CLONES
#endif
