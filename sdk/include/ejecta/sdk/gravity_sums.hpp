#pragma once
// Inline pair sums for self-gravity solvers: the softened particle-particle sum (kernel or
// Plummer softening) and the multipole (monopole + quadrupole) node sum. gravity.direct and
// gravity.octree evaluate every interaction through these, so the two agree to round-off
// wherever the tree opens all the way down, and a solver written out of tree can reuse them.
//
// Conventions. Sums hold, for one target i, a_i / G and -phi_i / G:
//   ax = sum_j m_j g(r_ij) (x_j - x_i) / r_ij,   phi = sum_j m_j p(r_ij)   (p = 1/r far away)
// so the acceleration is G * (ax, ay, az) and the potential -G * phi.
//
// Kernel softening (sdk/kernel.hpp): a point mass smeared with the kernel at softening length
// eps; the pair uses eps_ij = max(eps_i, eps_j) (symmetric, so pair forces are antisymmetric and
// momentum is conserved to round-off; GADGET-4 and SWIFT use the same rule). Past the support,
// support * eps_ij, the force is exactly Newtonian. The loops are written for the vectoriser:
// sources in blocks of 64, the Newtonian law for every far pair in one `omp simd` loop that
// also counts the near pairs; only a block that holds a near pair is walked again, scalar, for
// the kernel law. With N sources and ~60 neighbours inside the support, almost every block is
// far for large N.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "ejecta/sdk/kernel.hpp"
#include "ejecta/sdk/particles.hpp"
#include "ejecta/sdk/simd_clones.hpp"

namespace ejecta::sdk::gravity {

struct Sums {
  double ax = 0.0, ay = 0.0, az = 0.0;  // a / G [kg m^-2]
  double phi = 0.0;                     // -potential / G [kg m^-1]
};

// Sources in structure-of-arrays form. rs2[j] = (support * eps[j])^2, the squared radius
// inside which a pair with j may be softened; ids (optional) name each source so a target can
// leave itself out (index j is the name when ids is null).
struct Sources {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const double* m = nullptr;
  const double* eps = nullptr;
  const double* rs2 = nullptr;
  const std::uint32_t* ids = nullptr;
  std::int64_t n = 0;
};

struct Target {
  double x = 0.0, y = 0.0, z = 0.0;
  double eps = 0.0, rs2 = 0.0;
  std::int64_t self = -1;  // the target's own name among the sources, or -1
};

// The vector width sets the speed of these loops (sqrt and division throughput): solvers compile
// the function that calls them for several x86-64 levels (EJECTA_SIMD_CLONES, simd_clones.hpp).

// Lane-parallel accumulation: each of `lanes` partial sums takes every lanes-th source, in a
// fixed order, and the lanes are added up at the end. Written as plain arrays (not an `omp simd
// reduction`, which GCC keeps in memory and folds horizontally at the end of every loop), the
// lane loop becomes one vector operation per statement at any vector width, and the summation
// order is set by the code alone.
inline constexpr int lanes = 8;

struct LaneSums {
  alignas(64) double ax[lanes] = {}, ay[lanes] = {}, az[lanes] = {}, phi[lanes] = {};
  void add_to(Sums& s) const {
    for (int l = 0; l < lanes; ++l) {
      s.ax += ax[l];
      s.ay += ay[l];
      s.az += az[l];
      s.phi += phi[l];
    }
  }
};

// The kernel law for one near pair (scalar: rare).
template <int P, bool Uniform>
inline void add_softened_pair(const KernelTable& kernel, const Sources& src, std::int64_t j,
                              const Target& t, double dx, double dy, double dz, double r2, Sums& s) {
  const double r = std::sqrt(r2);
  const double eps = Uniform ? t.eps : std::max(src.eps[j], t.eps);
  double p, f;
  kernel.softened_potential_force_over_r<P>(r, r > 0 ? 1.0 / r : 0.0, 1.0 / eps, p, f);
  s.ax += src.m[j] * f * dx;
  s.ay += src.m[j] * f * dy;
  s.az += src.m[j] * f * dz;
  s.phi -= src.m[j] * p;  // p = potential / (G m) < 0
}

// The kernel law for every near pair of sources [b, e) (the pairs inside the softening range of
// either particle; the target itself is left out): the second pass over a block that holds one.
template <int P, bool Uniform>
inline void add_near_pairs(const KernelTable& kernel, const Sources& src, std::int64_t b, std::int64_t e,
                           const Target& t, Sums& s) {
  for (std::int64_t j = b; j < e; ++j) {
    const double dx = src.x[j] - t.x, dy = src.y[j] - t.y, dz = src.z[j] - t.z;
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 >= (Uniform ? t.rs2 : std::max(src.rs2[j], t.rs2))) continue;
    if ((src.ids ? std::int64_t(src.ids[j]) : j) == t.self) continue;
    add_softened_pair<P, Uniform>(kernel, src, j, t, dx, dy, dz, r2, s);
  }
}

// Kernel-softened sum over sources [begin, end) (P: the kernel table's width). Uniform: every
// particle has the target's eps (a fixed softening), so src.eps and src.rs2 are not read.
template <int P, bool Uniform = false>
inline __attribute__((always_inline)) void accumulate_softened(const KernelTable& kernel,
                                                               const Sources& src,
                                                               std::int64_t begin,
                                                               std::int64_t end,
                                                               const Target& t, Sums& s) {
  constexpr std::int64_t block = 64;  // a multiple of lanes
  const double* __restrict x = src.x;
  const double* __restrict y = src.y;
  const double* __restrict z = src.z;
  const double* __restrict m = src.m;
  const double* __restrict rs2 = Uniform ? nullptr : src.rs2;
  const double xi = t.x, yi = t.y, zi = t.z, rs2_i = t.rs2;
  LaneSums acc;
  Sums near_sums;
  auto near_r2 = [&](std::int64_t j) { return Uniform ? rs2_i : std::max(rs2[j], rs2_i); };
  // Whole chunks of `lanes` sources, in blocks; then the tail.
  const std::int64_t full = begin + (end - begin) / lanes * lanes;
  for (std::int64_t b = begin; b < full; b += block) {
    const std::int64_t be = std::min(b + block, full);
    // Per lane, the smallest r^2 - limit seen: a block holds a near pair when one is < 0 (with a
    // uniform eps the limit is a constant and r^2 alone is tracked: one operation per pair).
    alignas(64) double closest[lanes];
    for (int l = 0; l < lanes; ++l) closest[l] = std::numeric_limits<double>::infinity();
    for (std::int64_t c = b; c < be; c += lanes) {
      // No aligned(closest) clause: the compiler sees the alignas of this local array, and the
      // clause crashes clang 14's code generation under UBSan (the fuzz build).
#pragma omp simd
      for (int l = 0; l < lanes; ++l) {
        const std::int64_t j = c + l;
        const double dx = x[j] - xi;
        const double dy = y[j] - yi;
        const double dz = z[j] - zi;
        const double r2 = dx * dx + dy * dy + dz * dz;
        const double gap = Uniform ? r2 : r2 - std::max(rs2[j], rs2_i);
        const bool far = Uniform ? r2 >= rs2_i : gap >= 0.0;
        // Near pairs weigh nothing here (r = 0 gives inf, which the select drops).
        const double inv_r = far ? 1.0 / std::sqrt(r2) : 0.0;
        const double mr = m[j] * inv_r;
        const double mr3 = mr * inv_r * inv_r;
        acc.ax[l] += mr3 * dx;
        acc.ay[l] += mr3 * dy;
        acc.az[l] += mr3 * dz;
        acc.phi[l] += mr;
        closest[l] = std::min(closest[l], gap);
      }
    }
    double least = closest[0];
    for (int l = 1; l < lanes; ++l) least = std::min(least, closest[l]);
    if (least < (Uniform ? rs2_i : 0.0)) add_near_pairs<P, Uniform>(kernel, src, b, be, t, near_sums);
  }
  const std::int64_t b = full;
  // The tail (< lanes sources), scalar, into lane 0.
  for (std::int64_t j = b; j < end; ++j) {
    const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 < near_r2(j)) {
      if ((src.ids ? std::int64_t(src.ids[j]) : j) != t.self)
        add_softened_pair<P, Uniform>(kernel, src, j, t, dx, dy, dz, r2, near_sums);
      continue;
    }
    const double inv_r = 1.0 / std::sqrt(r2);
    const double mr = m[j] * inv_r;
    const double mr3 = mr * inv_r * inv_r;
    acc.ax[0] += mr3 * dx;
    acc.ay[0] += mr3 * dy;
    acc.az[0] += mr3 * dz;
    acc.phi[0] += mr;
  }
  acc.add_to(s);
  s.ax += near_sums.ax;
  s.ay += near_sums.ay;
  s.az += near_sums.az;
  s.phi += near_sums.phi;
}

// Plummer-softened sum over [begin, end): p = 1 / sqrt(r^2 + eps^2), one fixed eps. No compact
// support, so it is for the direct sum only. The self term is the caller's to leave out (split
// the range at i).
inline __attribute__((always_inline)) void accumulate_plummer(const Sources& src,
                                                              std::int64_t begin,
                                                              std::int64_t end, const Target& t,
                                                              double eps2, Sums& s) {
  const double* __restrict x = src.x;
  const double* __restrict y = src.y;
  const double* __restrict z = src.z;
  const double* __restrict m = src.m;
  const double xi = t.x, yi = t.y, zi = t.z;
  LaneSums acc;
  double gx, gy, gz, p;
#define EJECTA_PLUMMER_TERM(j)                                                   \
  do {                                                                           \
    const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;                 \
    const double inv_r = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz + eps2);    \
    p = m[j] * inv_r;                                                            \
    const double mr3 = p * inv_r * inv_r;                                        \
    gx = mr3 * dx, gy = mr3 * dy, gz = mr3 * dz;                                 \
  } while (0)
  const std::int64_t full = begin + (end - begin) / lanes * lanes;
  for (std::int64_t c = begin; c < full; c += lanes) {
#pragma omp simd private(gx, gy, gz, p)
    for (int l = 0; l < lanes; ++l) {
      EJECTA_PLUMMER_TERM(c + l);
      acc.ax[l] += gx;
      acc.ay[l] += gy;
      acc.az[l] += gz;
      acc.phi[l] += p;
    }
  }
  for (std::int64_t j = full; j < end; ++j) {  // the tail, into lane 0
    EJECTA_PLUMMER_TERM(j);
    acc.ax[0] += gx;
    acc.ay[0] += gy;
    acc.az[0] += gz;
    acc.phi[0] += p;
  }
#undef EJECTA_PLUMMER_TERM
  acc.add_to(s);
}

// Multipole sources: tree nodes as point masses at their centre of mass, with the traceless
// quadrupole Q_ab = sum_k m_k (3 s_a s_b - s^2 delta_ab), s = x_k - com, about it. For a target
// at d = x_i - com, r = |d| (the caller guarantees that every particle of the node lies outside
// the softening range of the target, so the Newtonian expansion applies):
//   phi_i = -G [M / r + (1/2) d.Q.d / r^5]
//   a_i   =  G [-M d / r^3 + Q.d / r^5 - (5/2) (d.Q.d) d / r^7]
// (Barnes & Hut 1986 with the quadrupole term of Hernquist 1987, ApJS 64, 715, eq. 2.)
struct Multipoles {
  const double* x = nullptr;  // centre of mass
  const double* y = nullptr;
  const double* z = nullptr;
  const double* m = nullptr;
  const double *qxx = nullptr, *qyy = nullptr, *qzz = nullptr;
  const double *qxy = nullptr, *qxz = nullptr, *qyz = nullptr;
  std::int64_t n = 0;
};

template <bool Quadrupole>
inline __attribute__((always_inline)) void accumulate_multipoles(const Multipoles& nodes,
                                                                 const Target& t, Sums& s) {
  const double* __restrict cx = nodes.x;
  const double* __restrict cy = nodes.y;
  const double* __restrict cz = nodes.z;
  const double* __restrict M = nodes.m;
  const double* __restrict qxx = nodes.qxx;
  const double* __restrict qyy = nodes.qyy;
  const double* __restrict qzz = nodes.qzz;
  const double* __restrict qxy = nodes.qxy;
  const double* __restrict qxz = nodes.qxz;
  const double* __restrict qyz = nodes.qyz;
  const double xi = t.x, yi = t.y, zi = t.z;
  const std::int64_t n = nodes.n;
  LaneSums acc;
  double gx, gy, gz, p;
#define EJECTA_MULTIPOLE_TERM(k)                                                               \
  do {                                                                                         \
    const double dx = xi - cx[k], dy = yi - cy[k], dz = zi - cz[k];                            \
    const double inv_r = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz);                         \
    const double inv_r2 = inv_r * inv_r;                                                       \
    const double mr = M[k] * inv_r, mr3 = mr * inv_r2;                                         \
    gx = -mr3 * dx, gy = -mr3 * dy, gz = -mr3 * dz, p = mr;                                    \
    if constexpr (Quadrupole) {                                                                \
      const double qdx = qxx[k] * dx + qxy[k] * dy + qxz[k] * dz;                              \
      const double qdy = qxy[k] * dx + qyy[k] * dy + qyz[k] * dz;                              \
      const double qdz = qxz[k] * dx + qyz[k] * dy + qzz[k] * dz;                              \
      const double dqd = dx * qdx + dy * qdy + dz * qdz;                                       \
      const double inv_r5 = inv_r2 * inv_r2 * inv_r, radial = 2.5 * dqd * inv_r5 * inv_r2;     \
      gx += qdx * inv_r5 - radial * dx, gy += qdy * inv_r5 - radial * dy;                      \
      gz += qdz * inv_r5 - radial * dz, p += 0.5 * dqd * inv_r5;                               \
    }                                                                                          \
  } while (0)
  const std::int64_t full = n / lanes * lanes;
  for (std::int64_t c = 0; c < full; c += lanes) {
#pragma omp simd private(gx, gy, gz, p)
    for (int l = 0; l < lanes; ++l) {
      EJECTA_MULTIPOLE_TERM(c + l);
      acc.ax[l] += gx;
      acc.ay[l] += gy;
      acc.az[l] += gz;
      acc.phi[l] += p;
    }
  }
  for (std::int64_t k = full; k < n; ++k) {  // the tail, into lane 0
    EJECTA_MULTIPOLE_TERM(k);
    acc.ax[0] += gx;
    acc.ay[0] += gy;
    acc.az[0] += gz;
    acc.phi[0] += p;
  }
#undef EJECTA_MULTIPOLE_TERM
  acc.add_to(s);
}

// Writes one target's result: G * sums to `gravity` and added to `total` (the scheduler zeroed
// it before the rates were gathered), -G * phi to `potential`.
inline void store_result(const Sums& s, double G, std::size_t i, const Vec3Span& gravity,
                         const Vec3Span& total, double* potential) {
  const double gx = G * s.ax, gy = G * s.ay, gz = G * s.az;
  gravity.x[i] = gx;
  gravity.y[i] = gy;
  gravity.z[i] = gz;
  total.x[i] += gx;
  total.y[i] += gy;
  total.z[i] += gz;
  potential[i] = -G * s.phi;
}

// Calls f(std::integral_constant<int, P>) for the kernel's width (4, 6, 9 or 12), so that a
// cloned function can instantiate the always-inline loops above inside itself.
#define EJECTA_KERNEL_WIDTH_SWITCH(table, CALL) \
  switch ((table).width()) {                   \
    case 4: CALL(4); break;                    \
    case 6: CALL(6); break;                    \
    case 9: CALL(9); break;                    \
    default: CALL(12); break;                  \
  }

}  // namespace ejecta::sdk::gravity
