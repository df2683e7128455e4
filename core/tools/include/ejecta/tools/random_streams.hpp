#pragma once
// Reproducible random numbers for parallel Monte Carlo work: stream k of seed s is a
// std::mt19937_64 seeded from SplitMix64 mixes of (s, k), so a run's k-th unit of work (a
// Monte Carlo run, a block of samples) draws the same numbers whatever the thread count or
// the order in which threads reach it.
#include <cstdint>
#include <random>

namespace ejecta::core {

// SplitMix64 (Steele, Lea & Flood 2014): a bijective mix with good avalanche, the usual way to
// turn correlated seeds (s, s+1, ...) into well-spread generator states.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

inline std::mt19937_64 random_stream(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq seq{splitmix64(seed), splitmix64(seed ^ 0x5851f42d4c957f2dULL), splitmix64(stream),
                    splitmix64(stream + 0x14057b7ef767814fULL)};
  return std::mt19937_64(seq);
}

// A uniform deviate in [0, 1) with 53 random bits (std::generate_canonical may return 1.0 on
// some libraries: LWG 2524).
inline double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

}  // namespace ejecta::core
