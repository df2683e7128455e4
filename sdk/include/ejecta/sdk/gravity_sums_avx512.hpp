#pragma once
// AVX-512 forms of the two far-field loops of gravity_sums.hpp (the softened particle sum and the
// multipole sum), for CPUs that have AVX-512 (x86-64-v4). They compute the same sums in the same
// lane order; what differs is 1/r:
//
//   1/sqrt(r^2) = y, from the hardware's estimate y0 = vrsqrt14pd(r^2) (relative error < 2^-14)
//   and one Newton-Raphson step y = y0 (3/2 - r^2 y0^2 / 2), which squares the error: at most
//   1.5 * 2^-28 < 6e-9 (always from below), instead of a square root and a division. That is
//   ~1e-9 rms on the forces, five orders below a tree's at theta = 0.3. A second step would give
//   1/r to round-off and, on this project's CPU, cost what the estimate saves. The same r^2 gives
//   the same 1/r on both particles of a pair, so pair forces stay antisymmetric.
//
// Near pairs (inside the softening range) are taken from the same vector test that drops them
// from the far sum, lane by lane, so a pair is counted exactly once. The generic loop instead
// walks a whole block of 64 sources again, scalar, when one of them is near; with the softening
// of an impact (half the node spacing) that second pass is the larger part of what this saves.
// Forces are 10-25 % faster (docs/benchmarks.md, "Gravity at equal error, faster").
//
// A solver calls these from a function compiled for x86-64-v4 (EJECTA_AVX512) and only where
// avx512::available() says the CPU has it; elsewhere the generic loops run (EJECTA_SIMD_CLONES).
// gravity.octree takes them by default (inverse_sqrt: fast); gravity.direct, the exact reference,
// does not.
#include "ejecta/sdk/gravity_sums.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(EJECTA_NO_TARGET_CLONES)
#define EJECTA_HAVE_AVX512_SUMS 1
#include <immintrin.h>

#define EJECTA_AVX512 __attribute__((target("arch=x86-64-v4")))

namespace ejecta::sdk::gravity::avx512 {

// The CPU runs the AVX-512 subsets x86-64-v4 code may use.
inline bool available() {
  static const bool yes = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  }();
  return yes;
}

EJECTA_AVX512 inline __attribute__((always_inline)) __m512d inv_sqrt(__m512d r2) {
  const __m512d half_r2 = _mm512_mul_pd(r2, _mm512_set1_pd(0.5));
  const __m512d three_halves = _mm512_set1_pd(1.5);
  // (maskz forms: GCC 12's unmasked ones read an undefined vector and warn.)
  __m512d y = _mm512_maskz_rsqrt14_pd(0xFF, r2);
  return _mm512_mul_pd(y, _mm512_fnmadd_pd(half_r2, _mm512_mul_pd(y, y), three_halves));
}

// The lanes' partial sums, added to s lane by lane in order (as LaneSums::add_to).
EJECTA_AVX512 inline __attribute__((always_inline)) void add_lanes(__m512d ax, __m512d ay, __m512d az, __m512d phi,
                                                                   Sums& s) {
  LaneSums acc;
  _mm512_store_pd(acc.ax, ax);
  _mm512_store_pd(acc.ay, ay);
  _mm512_store_pd(acc.az, az);
  _mm512_store_pd(acc.phi, phi);
  acc.add_to(s);
}

// The lanes of a chunk of 8 sources starting at c that exist (a short last chunk is masked).
inline __mmask8 live_lanes(std::int64_t c, std::int64_t end) {
  const std::int64_t left = end - c;
  return left >= 8 ? __mmask8(0xFF) : __mmask8((1u << left) - 1u);
}

// a[c .. c + 8), zero in the lanes that are not live.
EJECTA_AVX512 inline __attribute__((always_inline)) __m512d load(__mmask8 live, std::int64_t c, const double* a) {
  return _mm512_maskz_loadu_pd(live, a + c);
}

// gravity::accumulate_softened, vectorised by hand.
template <int P, bool Uniform = false>
EJECTA_AVX512 inline __attribute__((always_inline)) void accumulate_softened(const KernelTable& kernel,
                                                                             const Sources& src, std::int64_t begin,
                                                                             std::int64_t end, const Target& t,
                                                                             Sums& s) {
  static_assert(lanes == 8, "one __m512d per lane group");
  const __m512d xi = _mm512_set1_pd(t.x), yi = _mm512_set1_pd(t.y), zi = _mm512_set1_pd(t.z);
  const __m512d rs2_i = _mm512_set1_pd(t.rs2);
  __m512d ax = _mm512_setzero_pd(), ay = ax, az = ax, phi = ax;
  Sums near_sums;
  for (std::int64_t c = begin; c < end; c += lanes) {
    const __mmask8 live = live_lanes(c, end);
    const __m512d dx = _mm512_sub_pd(load(live, c, src.x), xi);
    const __m512d dy = _mm512_sub_pd(load(live, c, src.y), yi);
    const __m512d dz = _mm512_sub_pd(load(live, c, src.z), zi);
    const __m512d r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    const __m512d limit = Uniform ? rs2_i : _mm512_maskz_max_pd(0xFF, load(live, c, src.rs2), rs2_i);
    const __mmask8 far = _mm512_mask_cmp_pd_mask(live, r2, limit, _CMP_GE_OQ);
    // Near lanes (and r = 0) weigh nothing here: the estimate's inf or NaN is masked to zero.
    const __m512d inv_r = _mm512_maskz_mov_pd(far, inv_sqrt(r2));
    const __m512d mr = _mm512_mul_pd(load(live, c, src.m), inv_r);
    const __m512d mr3 = _mm512_mul_pd(mr, _mm512_mul_pd(inv_r, inv_r));
    ax = _mm512_fmadd_pd(mr3, dx, ax);
    ay = _mm512_fmadd_pd(mr3, dy, ay);
    az = _mm512_fmadd_pd(mr3, dz, az);
    phi = _mm512_add_pd(phi, mr);
    // The kernel law for the live lanes the test above left out (rare: ~60 of N per target).
    for (unsigned near = live & static_cast<unsigned>(static_cast<__mmask8>(~far)); near; near &= near - 1) {
      const std::int64_t j = c + __builtin_ctz(near);
      if ((src.ids ? std::int64_t(src.ids[j]) : j) == t.self) continue;
      const double ddx = src.x[j] - t.x, ddy = src.y[j] - t.y, ddz = src.z[j] - t.z;
      add_softened_pair<P, Uniform>(kernel, src, j, t, ddx, ddy, ddz, ddx * ddx + ddy * ddy + ddz * ddz, near_sums);
    }
  }
  add_lanes(ax, ay, az, phi, s);
  s.ax += near_sums.ax;
  s.ay += near_sums.ay;
  s.az += near_sums.az;
  s.phi += near_sums.phi;
}

// gravity::accumulate_multipoles, vectorised by hand (the same expansion, term for term).
template <bool Quadrupole>
EJECTA_AVX512 inline __attribute__((always_inline)) void accumulate_multipoles(const Multipoles& nodes,
                                                                               const Target& t, Sums& s) {
  const __m512d xi = _mm512_set1_pd(t.x), yi = _mm512_set1_pd(t.y), zi = _mm512_set1_pd(t.z);
  const __m512d half = _mm512_set1_pd(0.5), five_halves = _mm512_set1_pd(2.5);
  __m512d ax = _mm512_setzero_pd(), ay = ax, az = ax, phi = ax;
  for (std::int64_t k = 0; k < nodes.n; k += lanes) {
    const __mmask8 live = live_lanes(k, nodes.n);
    const __m512d dx = _mm512_sub_pd(xi, load(live, k, nodes.x));
    const __m512d dy = _mm512_sub_pd(yi, load(live, k, nodes.y));
    const __m512d dz = _mm512_sub_pd(zi, load(live, k, nodes.z));
    const __m512d r2 = _mm512_fmadd_pd(dx, dx, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dz, dz)));
    const __m512d inv_r = inv_sqrt(r2);
    const __m512d inv_r2 = _mm512_mul_pd(inv_r, inv_r);
    const __m512d mr = _mm512_mul_pd(load(live, k, nodes.m), inv_r);
    const __m512d mr3 = _mm512_mul_pd(mr, inv_r2);
    __m512d gx = _mm512_mul_pd(mr3, dx), gy = _mm512_mul_pd(mr3, dy), gz = _mm512_mul_pd(mr3, dz);
    __m512d p = mr;
    if constexpr (Quadrupole) {
      const __m512d qxx = load(live, k, nodes.qxx), qyy = load(live, k, nodes.qyy), qzz = load(live, k, nodes.qzz);
      const __m512d qxy = load(live, k, nodes.qxy), qxz = load(live, k, nodes.qxz), qyz = load(live, k, nodes.qyz);
      const __m512d qdx = _mm512_fmadd_pd(qxx, dx, _mm512_fmadd_pd(qxy, dy, _mm512_mul_pd(qxz, dz)));
      const __m512d qdy = _mm512_fmadd_pd(qxy, dx, _mm512_fmadd_pd(qyy, dy, _mm512_mul_pd(qyz, dz)));
      const __m512d qdz = _mm512_fmadd_pd(qxz, dx, _mm512_fmadd_pd(qyz, dy, _mm512_mul_pd(qzz, dz)));
      const __m512d dqd = _mm512_fmadd_pd(dx, qdx, _mm512_fmadd_pd(dy, qdy, _mm512_mul_pd(dz, qdz)));
      const __m512d inv_r5 = _mm512_mul_pd(_mm512_mul_pd(inv_r2, inv_r2), inv_r);
      const __m512d radial = _mm512_mul_pd(_mm512_mul_pd(five_halves, dqd), _mm512_mul_pd(inv_r5, inv_r2));
      // g = -M d / r^3 + Q.d / r^5 - (5/2) (d.Q.d) d / r^7, with gx etc. holding +M d / r^3.
      gx = _mm512_sub_pd(_mm512_fmsub_pd(qdx, inv_r5, _mm512_mul_pd(radial, dx)), gx);
      gy = _mm512_sub_pd(_mm512_fmsub_pd(qdy, inv_r5, _mm512_mul_pd(radial, dy)), gy);
      gz = _mm512_sub_pd(_mm512_fmsub_pd(qdz, inv_r5, _mm512_mul_pd(radial, dz)), gz);
      p = _mm512_fmadd_pd(_mm512_mul_pd(half, dqd), inv_r5, p);
    } else {
      const __m512d zero = _mm512_setzero_pd();
      gx = _mm512_sub_pd(zero, gx), gy = _mm512_sub_pd(zero, gy), gz = _mm512_sub_pd(zero, gz);
    }
    // Lanes past the end hold r = 0 (inf, NaN): only the live ones are added.
    ax = _mm512_mask_add_pd(ax, live, ax, gx);
    ay = _mm512_mask_add_pd(ay, live, ay, gy);
    az = _mm512_mask_add_pd(az, live, az, gz);
    phi = _mm512_mask_add_pd(phi, live, phi, p);
  }
  add_lanes(ax, ay, az, phi, s);
}

}  // namespace ejecta::sdk::gravity::avx512

#endif
