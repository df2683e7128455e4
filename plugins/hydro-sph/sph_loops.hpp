#pragma once
// The SPH pair loops of hydro.sph, as inline functions over raw structure-of-arrays pointers
// and a CSR neighbour list, so that the plugin and the benchmark (tests/bench/bench_sph.cpp)
// run the same code. Kernels are evaluated inline from their coefficient table
// (sdk::KernelTable), specialised on the table's width P; periodic boxes take the nearest
// image of each separation (the Periodic template flag keeps that branch out of open-space runs).
//
// Equations (Monaghan 1992, ARA&A 30, 543; Price 2012, J. Comput. Phys. 231, 759), with the
// kernel gradient symmetrised as the mean of the two particles' gradients (Hernquist & Katz 1989),
// grad_i W_ij = (dW(r, h_i)/dr + dW(r, h_j)/dr) / 2 * (x_i - x_j) / r:
//   density (summation)  rho_i    = sum_j m_j W(r_ij, h_i)            (self term included)
//   continuity           drho_i/dt = sum_j m_j v_ij . grad_i W_ij
//   momentum             dv_i/dt  = -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij
//   energy               du_i/dt  =  sum_j m_j (P_i/rho_i^2 + Pi_ij / 2) v_ij . grad_i W_ij
//   viscosity            Pi_ij = f_ij (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij when v_ij . x_ij < 0,
//                        mu_ij = h_ij v_ij . x_ij / (r_ij^2 + 0.01 h_ij^2), bars = pair means,
//                        f_ij = (f_i + f_j) / 2 the Balsara factors (1 without the switch)
//   signal speed         v_sig,i = max_j (c_i + c_j - 3 min(0, v_ij . x_ij / r_ij))  (Monaghan 1997)
//   XSPH                 dx_i/dt = v_i + eps sum_j m_j (v_j - v_i) W_ij / rho_ij  (Monaghan 1989)
// The momentum and energy forms are antisymmetric in i, j, so linear and angular momentum and
// total energy are conserved by the pair sums; each pair is evaluated from both sides with
// bitwise identical terms (every sum in them commutes).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "ejecta/sdk/domain.hpp"
#include "ejecta/sdk/kernel.hpp"
#include "ejecta/sdk/neighbours.hpp"

namespace ejecta::plugins::sph {

struct SphArrays {
  std::size_t n = 0;
  const double *x = nullptr, *y = nullptr, *z = nullptr;
  const double *vx = nullptr, *vy = nullptr, *vz = nullptr;
  const double *m = nullptr, *rho = nullptr, *P = nullptr, *c = nullptr, *h = nullptr;
  const double* balsara = nullptr;  // nullptr: no switch (f = 1)
  double *ax = nullptr, *ay = nullptr, *az = nullptr;
  double* du = nullptr;    // du/dt
  double* drho = nullptr;  // d(rho)/dt, or nullptr (summation density)
  double* vsig = nullptr;
  double *xsph_x = nullptr, *xsph_y = nullptr, *xsph_z = nullptr;  // or nullptr
  // The particle of each row of the neighbour list (individual time steps: the active ones),
  // or nullptr when row i is particle i.
  const std::uint32_t* rows = nullptr;
  std::size_t row(std::size_t k) const { return rows ? rows[k] : k; }
};

struct SphCoefficients {
  double alpha = 1.0, beta = 2.0, xsph = 0.0;
};

using sdk::separation;

// rho_i = sum_j m_j W(r_ij, h_i) over a gather list (self included), for every particle.
template <int P, bool Periodic>
void density_summation(const sdk::KernelTable& kernel, const sdk::Domain& dom, const sdk::NeighbourList& list,
                       const double* x, const double* y, const double* z, const double* m, const double* h,
                       double* rho, std::size_t n) {
  const double w0 = kernel.w_q<P>(0.0);
#pragma omp parallel for schedule(dynamic, 128)
  for (std::size_t i = 0; i < n; ++i) {
    const double inv_h = 1.0 / h[i];
    const double xi = x[i], yi = y[i], zi = z[i];
    double sum = m[i] * w0;
    for (std::int64_t s = list.offset[i]; s < list.offset[i + 1]; ++s) {
      const std::uint32_t j = list.index[s];
      double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
      separation<Periodic>(dom, dx, dy, dz);
      const double q = std::sqrt(dx * dx + dy * dy + dz * dz) * inv_h;
      sum += m[j] * kernel.w_q<P>(q);
    }
    rho[i] = sum * inv_h * inv_h * inv_h;
  }
}

// Velocity divergence and the Balsara (1995) factor |div v| / (|div v| + |curl v| + 1e-4 c / h)
// from a symmetric list.
template <int P, bool Periodic>
void balsara_factors(const sdk::KernelTable& kernel, const sdk::Domain& dom, const sdk::NeighbourList& list,
                     const SphArrays& a, double* divv, double* balsara) {
  const std::size_t rows = list.size();
#pragma omp parallel for schedule(dynamic, 128) if (rows >= 256)
  for (std::size_t k = 0; k < rows; ++k) {
    const std::size_t i = a.row(k);
    const double inv_hi = 1.0 / a.h[i], inv_hi4 = inv_hi * inv_hi * inv_hi * inv_hi;
    double div = 0, cx = 0, cy = 0, cz = 0;
    for (std::int64_t s = list.offset[k]; s < list.offset[k + 1]; ++s) {
      const std::uint32_t j = list.index[s];
      double dx = a.x[i] - a.x[j], dy = a.y[i] - a.y[j], dz = a.z[i] - a.z[j];
      separation<Periodic>(dom, dx, dy, dz);
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (r == 0) continue;
      const double inv_hj = 1.0 / a.h[j], inv_hj4 = inv_hj * inv_hj * inv_hj * inv_hj;
      const double dw = 0.5 * (kernel.dw_q<P>(r * inv_hi) * inv_hi4 + kernel.dw_q<P>(r * inv_hj) * inv_hj4);
      const double g = a.m[j] * dw / r;  // m_j grad_i W_ij = g (x_i - x_j)
      const double vx = a.vx[i] - a.vx[j], vy = a.vy[i] - a.vy[j], vz = a.vz[i] - a.vz[j];
      div += g * (vx * dx + vy * dy + vz * dz);
      cx += g * (vy * dz - vz * dy);
      cy += g * (vz * dx - vx * dz);
      cz += g * (vx * dy - vy * dx);
    }
    const double inv_rho = 1.0 / a.rho[i];
    const double d = -div * inv_rho;  // div v_i = -(1/rho_i) sum_j m_j v_ij . grad_i W_ij
    const double curl = std::sqrt(cx * cx + cy * cy + cz * cz) * inv_rho;
    divv[i] = d;
    balsara[i] = std::abs(d) / (std::abs(d) + curl + 1e-4 * a.c[i] * inv_hi);
  }
}

// Momentum, energy (and continuity) rates, signal speeds and XSPH corrections of every row of
// `list` (a.row: the particle of each); overwrites their rates and adds to their accelerations.
template <int P, bool Periodic>
void forces(const sdk::KernelTable& kernel, const sdk::Domain& dom, const sdk::NeighbourList& list,
            const SphArrays& a, const SphCoefficients& k) {
  const bool visc_switch = a.balsara != nullptr;
  const bool xsph = a.xsph_x != nullptr;
  const std::size_t rows = list.size();
#pragma omp parallel for schedule(dynamic, 128) if (rows >= 256)
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t i = a.row(r);
    const double xi = a.x[i], yi = a.y[i], zi = a.z[i];
    const double vxi = a.vx[i], vyi = a.vy[i], vzi = a.vz[i];
    const double hi = a.h[i], inv_hi = 1.0 / hi, inv_hi4 = inv_hi * inv_hi * inv_hi * inv_hi;
    const double rhoi = a.rho[i], pi_term = a.P[i] / (rhoi * rhoi), ci = a.c[i];
    const double fi = visc_switch ? a.balsara[i] : 1.0;
    double axi = 0, ayi = 0, azi = 0, dui = 0, drhoi = 0, vsig = ci;
    double sx = 0, sy = 0, sz = 0;
    for (std::int64_t s = list.offset[r]; s < list.offset[r + 1]; ++s) {
      const std::uint32_t j = list.index[s];
      double dx = xi - a.x[j], dy = yi - a.y[j], dz = zi - a.z[j];
      separation<Periodic>(dom, dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 == 0) continue;  // coincident particles exert no force on each other
      const double r = std::sqrt(r2), inv_r = 1.0 / r;
      const double hj = a.h[j], inv_hj = 1.0 / hj, inv_hj4 = inv_hj * inv_hj * inv_hj * inv_hj;
      double wi, dwi, wj, dwj;
      kernel.w_dw_q<P>(r * inv_hi, wi, dwi);
      kernel.w_dw_q<P>(r * inv_hj, wj, dwj);
      const double dw = 0.5 * (dwi * inv_hi4 + dwj * inv_hj4);  // symmetrised dW/dr
      const double vx = vxi - a.vx[j], vy = vyi - a.vy[j], vz = vzi - a.vz[j];
      const double vdotx = vx * dx + vy * dy + vz * dz;
      const double rhoj = a.rho[j], cj = a.c[j];
      double visc = 0;
      if (vdotx < 0) {
        const double hij = 0.5 * (hi + hj);
        const double mu = hij * vdotx / (r2 + 0.01 * hij * hij);
        const double fij = visc_switch ? 0.5 * (fi + a.balsara[j]) : 1.0;
        visc = fij * (-k.alpha * 0.5 * (ci + cj) * mu + k.beta * mu * mu) / (0.5 * (rhoi + rhoj));
      }
      const double mj = a.m[j];
      const double g = mj * dw * inv_r;  // m_j grad_i W_ij = g (x_i - x_j)
      const double f = (pi_term + a.P[j] / (rhoj * rhoj)) + visc;
      axi -= f * g * dx;
      ayi -= f * g * dy;
      azi -= f * g * dz;
      dui += (pi_term + 0.5 * visc) * g * vdotx;
      drhoi += g * vdotx;
      vsig = std::max(vsig, ci + cj - 3.0 * std::min(0.0, vdotx * inv_r));
      if (xsph) {
        const double w = mj * 0.5 * (wi * inv_hi * inv_hi * inv_hi + wj * inv_hj * inv_hj * inv_hj) / (0.5 * (rhoi + rhoj));
        sx -= w * vx;
        sy -= w * vy;
        sz -= w * vz;
      }
    }
    a.ax[i] += axi;
    a.ay[i] += ayi;
    a.az[i] += azi;
    a.du[i] = dui;
    if (a.drho) a.drho[i] = drhoi;
    a.vsig[i] = vsig;
    if (xsph) {
      a.xsph_x[i] = k.xsph * sx;
      a.xsph_y[i] = k.xsph * sy;
      a.xsph_z[i] = k.xsph * sz;
    }
  }
}

}  // namespace ejecta::plugins::sph
