#pragma once
// Morton (Z-order) helpers shared by the neighbour search and the octree (core internal).
#include <cstdint>

namespace ejecta::core::morton {

// Spreads the low 21 bits of v so that two zero bits separate each: bit b of v goes to bit 3b.
// A key is spread(ix) | spread(iy) << 1 | spread(iz) << 2, so the three bits 3b..3b+2 are the
// octant (x: bit 0, y: bit 1, z: bit 2) at depth 20 - b.
inline std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

constexpr int bits_per_axis = 21;

}  // namespace ejecta::core::morton
