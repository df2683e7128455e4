#pragma once
// The pair loops of hydro.asph: the loops of hydro.sph (sph_loops.hpp, whose equations and
// symmetrisation they keep) with the kernel of each particle taken through its smoothing tensor
// H (Owen et al. 1998, ApJS 116, 155; Owen 2010, SPHERIC), as inline functions over raw
// structure-of-arrays pointers and a CSR neighbour list.
//
// Kernel and gradient of particle i at r = x_i - x_j (W(q) = w_q(q), the kernel at unit h, so
// H = I / h gives back W(r, h) = w_q(r / h) / h^3):
//   eta_i = |H_i r| = sqrt(r^T G_i r),   G_i = H_i H_i   (the kernel's metric, kept per particle)
//   W_i(r) = det(H_i) w(eta_i)
//   grad_i W_i = det(H_i) w'(eta_i) G_i r / eta_i
// Pairs use the mean of the two gradients, grad_i W_ij = (grad_i W_i + grad_i W_j) / 2, which is
// antisymmetric in i, j, so that the momentum and energy sums of sph_loops.hpp conserve linear
// momentum and total energy to round-off with any H. For H = I / h these are sph's gradients.
// The viscosity's h_ij is the mean of the two kernels' reach along the pair,
// h_i(r) = r / eta_i (= h_i for H = I / h).
//
// The force loop also returns, per row, the SPH velocity gradient
//   (dv/dx)_i = -(1 / rho_i) sum_j m_j (v_i - v_j) (x) grad_i W_ij     (d v_a / d x_b in [3a + b])
// and the moments of i's own neighbours that the ideal H needs (asph_hydro.cpp):
//   Z_i = sum_{j != i} w(eta_i),   M_i = sum_{j != i} w(eta_i)^2 s r r^T / (s r^2)^(1 + p)
// with s = det(H_i)^(2/3) (separations in units of i's volume-equivalent h, so that the powers
// stay in range; the scale drops out of the shape) and p = moment_power (1: SPHERAL's
// ASPHClassicSmoothingScale, w^2 r r^T / r^4).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "ejecta/sdk/domain.hpp"
#include "ejecta/sdk/kernel.hpp"
#include "ejecta/sdk/neighbours.hpp"

namespace ejecta::plugins::asph {

using sdk::separation;

// Viscosity and XSPH coefficients (hydro.sph's SphCoefficients; plugins share only the sdk).
struct AsphCoefficients {
  double alpha = 1.0, beta = 2.0, xsph = 0.0;
};

struct AsphArrays {
  std::size_t n = 0;
  const double *x = nullptr, *y = nullptr, *z = nullptr;
  const double *vx = nullptr, *vy = nullptr, *vz = nullptr;
  const double *m = nullptr, *rho = nullptr, *P = nullptr, *c = nullptr;
  const double* h = nullptr;  // volume-equivalent h = det(H)^(-1/3) (the Balsara switch's c / h)
  // The metric G = H H: xx, xy, xz, yy, yz, zz, and det(H), per particle.
  const double *gxx = nullptr, *gxy = nullptr, *gxz = nullptr, *gyy = nullptr, *gyz = nullptr, *gzz = nullptr;
  const double* det = nullptr;
  const double* balsara = nullptr;  // nullptr: no switch
  double *ax = nullptr, *ay = nullptr, *az = nullptr;
  double* du = nullptr;
  double* drho = nullptr;  // or nullptr (summation density)
  double* vsig = nullptr;
  double *xsph_x = nullptr, *xsph_y = nullptr, *xsph_z = nullptr;  // or nullptr
  // Per particle (written for the rows only): velocity gradient (9), Z (1), M (6: xx xy xz yy yz zz).
  double* dvdx = nullptr;
  double* zeroth = nullptr;
  double* second = nullptr;
  int power = 1;  // p of the second moment
  const std::uint32_t* rows = nullptr;
  std::size_t row(std::size_t k) const { return rows ? rows[k] : k; }

  // The term w^2 s rr^T / (s r^2)^(1+p) of the second moment, as its factor of r r^T.
  double moment_factor(double w, double s, double r2) const {
    const double q2 = s * r2;
    double d = q2;
    for (int k = 0; k < power; ++k) d *= q2;
    return w * w * s / d;
  }

  // r^T G_i r, and G_i r in (gx, gy, gz).
  double metric(std::size_t i, double dx, double dy, double dz, double& gx, double& gy, double& gz) const {
    gx = gxx[i] * dx + gxy[i] * dy + gxz[i] * dz;
    gy = gxy[i] * dx + gyy[i] * dy + gyz[i] * dz;
    gz = gxz[i] * dx + gyz[i] * dy + gzz[i] * dz;
    return dx * gx + dy * gy + dz * gz;
  }
};

// rho_i = m_i det(H_i) w(0) + sum_j m_j det(H_i) w(eta_i) over the rows of a list that holds at
// least i's own neighbours (a symmetric list does).
template <int P, bool Periodic>
void density_summation(const sdk::KernelTable& kernel, const sdk::Domain& dom, const sdk::NeighbourList& list,
                       const AsphArrays& a, double* rho) {
  const double w0 = kernel.w_q<P>(0.0);
  const std::size_t rows = list.size();
#pragma omp parallel for schedule(dynamic, 128) if (rows >= 256)
  for (std::size_t k = 0; k < rows; ++k) {
    const std::size_t i = a.row(k);
    double sum = a.m[i] * w0;
    for (std::int64_t s = list.offset[k]; s < list.offset[k + 1]; ++s) {
      const std::uint32_t j = list.index[s];
      double dx = a.x[i] - a.x[j], dy = a.y[i] - a.y[j], dz = a.z[i] - a.z[j];
      separation<Periodic>(dom, dx, dy, dz);
      double gx, gy, gz;
      sum += a.m[j] * kernel.w_q<P>(std::sqrt(a.metric(i, dx, dy, dz, gx, gy, gz)));
    }
    rho[i] = sum * a.det[i];
  }
}

// The moments Z_i and M_i alone (the ideal-H iteration on fixed positions), from a list
// holding at least each row's own neighbours (a gather list).
template <int P, bool Periodic>
void moments(const sdk::KernelTable& kernel, const sdk::Domain& dom, const sdk::NeighbourList& list,
             const AsphArrays& a) {
  const std::size_t rows = list.size();
#pragma omp parallel for schedule(dynamic, 128) if (rows >= 256)
  for (std::size_t k = 0; k < rows; ++k) {
    const std::size_t i = a.row(k);
    const double scale = std::cbrt(a.det[i] * a.det[i]);
    double Z = 0, M[6] = {0, 0, 0, 0, 0, 0};
    for (std::int64_t s = list.offset[k]; s < list.offset[k + 1]; ++s) {
      const std::uint32_t j = list.index[s];
      double dx = a.x[i] - a.x[j], dy = a.y[i] - a.y[j], dz = a.z[i] - a.z[j];
      separation<Periodic>(dom, dx, dy, dz);
      double gx, gy, gz;
      const double e2 = a.metric(i, dx, dy, dz, gx, gy, gz);
      if (!(e2 > 0)) continue;
      const double w = kernel.w_q<P>(std::sqrt(e2));
      if (!(w > 0)) continue;
      const double t = a.moment_factor(w, scale, dx * dx + dy * dy + dz * dz);
      Z += w;
      M[0] += t * dx * dx, M[1] += t * dx * dy, M[2] += t * dx * dz;
      M[3] += t * dy * dy, M[4] += t * dy * dz, M[5] += t * dz * dz;
    }
    a.zeroth[i] = Z;
    for (int c = 0; c < 6; ++c) a.second[6 * i + c] = M[c];
  }
}

// The symmetrised gradient m_j grad_i W_ij of one pair (Gx, Gy, Gz, without m_j), with eta_i,
// eta_j and the two kernel values; false for coincident particles (no force).
template <int P>
inline bool pair_gradient(const sdk::KernelTable& kernel, const AsphArrays& a, std::size_t i, std::size_t j,
                          double dx, double dy, double dz, double& Gx, double& Gy, double& Gz, double& ei, double& ej,
                          double& wi, double& wj) {
  double gix, giy, giz, gjx, gjy, gjz;
  const double ei2 = a.metric(i, dx, dy, dz, gix, giy, giz);
  const double ej2 = a.metric(j, dx, dy, dz, gjx, gjy, gjz);
  if (!(ei2 > 0) || !(ej2 > 0)) return false;
  ei = std::sqrt(ei2), ej = std::sqrt(ej2);
  double dwi, dwj;
  kernel.w_dw_q<P>(ei, wi, dwi);
  kernel.w_dw_q<P>(ej, wj, dwj);
  const double fi = 0.5 * a.det[i] * dwi / ei, fj = 0.5 * a.det[j] * dwj / ej;
  Gx = fi * gix + fj * gjx;
  Gy = fi * giy + fj * gjy;
  Gz = fi * giz + fj * gjz;
  return true;
}

// Velocity divergence and the Balsara (1995) factor, as sph's balsara_factors with the ASPH
// gradient.
template <int P, bool Periodic>
void balsara_factors(const sdk::KernelTable& kernel, const sdk::Domain& dom, const sdk::NeighbourList& list,
                     const AsphArrays& a, double* divv, double* balsara) {
  const std::size_t rows = list.size();
#pragma omp parallel for schedule(dynamic, 128) if (rows >= 256)
  for (std::size_t k = 0; k < rows; ++k) {
    const std::size_t i = a.row(k);
    double div = 0, cx = 0, cy = 0, cz = 0;
    for (std::int64_t s = list.offset[k]; s < list.offset[k + 1]; ++s) {
      const std::uint32_t j = list.index[s];
      double dx = a.x[i] - a.x[j], dy = a.y[i] - a.y[j], dz = a.z[i] - a.z[j];
      separation<Periodic>(dom, dx, dy, dz);
      double Gx, Gy, Gz, ei, ej, wi, wj;
      if (!pair_gradient<P>(kernel, a, i, j, dx, dy, dz, Gx, Gy, Gz, ei, ej, wi, wj)) continue;
      const double mj = a.m[j];
      const double vx = a.vx[i] - a.vx[j], vy = a.vy[i] - a.vy[j], vz = a.vz[i] - a.vz[j];
      div += mj * (vx * Gx + vy * Gy + vz * Gz);
      cx += mj * (vy * Gz - vz * Gy);
      cy += mj * (vz * Gx - vx * Gz);
      cz += mj * (vx * Gy - vy * Gx);
    }
    const double inv_rho = 1.0 / a.rho[i];
    const double d = -div * inv_rho;
    const double curl = std::sqrt(cx * cx + cy * cy + cz * cz) * inv_rho;
    divv[i] = d;
    balsara[i] = std::abs(d) / (std::abs(d) + curl + 1e-4 * a.c[i] / a.h[i]);
  }
}

// Momentum, energy (and continuity) rates, signal speeds, XSPH corrections, velocity gradients
// and the moments Z, M of every row of `list`; overwrites the rates and adds to the accelerations.
template <int P, bool Periodic>
void forces(const sdk::KernelTable& kernel, const sdk::Domain& dom, const sdk::NeighbourList& list,
            const AsphArrays& a, const AsphCoefficients& k) {
  const bool visc_switch = a.balsara != nullptr;
  const bool xsph = a.xsph_x != nullptr;
  const std::size_t rows = list.size();
#pragma omp parallel for schedule(dynamic, 128) if (rows >= 256)
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t i = a.row(r);
    const double xi = a.x[i], yi = a.y[i], zi = a.z[i];
    const double vxi = a.vx[i], vyi = a.vy[i], vzi = a.vz[i];
    const double rhoi = a.rho[i], pi_term = a.P[i] / (rhoi * rhoi), ci = a.c[i];
    const double fi = visc_switch ? a.balsara[i] : 1.0;
    double axi = 0, ayi = 0, azi = 0, dui = 0, drhoi = 0, vsig = ci;
    double sx = 0, sy = 0, sz = 0;
    double L[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    const double scale = std::cbrt(a.det[i] * a.det[i]);
    double Z = 0, Mxx = 0, Mxy = 0, Mxz = 0, Myy = 0, Myz = 0, Mzz = 0;
    for (std::int64_t s = list.offset[r]; s < list.offset[r + 1]; ++s) {
      const std::uint32_t j = list.index[s];
      double dx = xi - a.x[j], dy = yi - a.y[j], dz = zi - a.z[j];
      separation<Periodic>(dom, dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 == 0) continue;  // coincident particles exert no force on each other
      double Gx, Gy, Gz, ei, ej, wi, wj;
      if (!pair_gradient<P>(kernel, a, i, j, dx, dy, dz, Gx, Gy, Gz, ei, ej, wi, wj)) continue;
      const double rr = std::sqrt(r2), inv_r = 1.0 / rr;
      const double vx = vxi - a.vx[j], vy = vyi - a.vy[j], vz = vzi - a.vz[j];
      const double vdotx = vx * dx + vy * dy + vz * dz;
      const double rhoj = a.rho[j], cj = a.c[j];
      double visc = 0;
      if (vdotx < 0) {
        const double hij = 0.5 * (rr / ei + rr / ej);  // the kernels' reach along the pair
        const double mu = hij * vdotx / (r2 + 0.01 * hij * hij);
        const double fij = visc_switch ? 0.5 * (fi + a.balsara[j]) : 1.0;
        visc = fij * (-k.alpha * 0.5 * (ci + cj) * mu + k.beta * mu * mu) / (0.5 * (rhoi + rhoj));
      }
      const double mj = a.m[j];
      const double f = (pi_term + a.P[j] / (rhoj * rhoj)) + visc;
      axi -= f * mj * Gx;
      ayi -= f * mj * Gy;
      azi -= f * mj * Gz;
      const double vdotG = mj * (vx * Gx + vy * Gy + vz * Gz);
      dui += (pi_term + 0.5 * visc) * vdotG;
      drhoi += vdotG;
      vsig = std::max(vsig, ci + cj - 3.0 * std::min(0.0, vdotx * inv_r));
      if (xsph) {
        const double w = mj * 0.5 * (a.det[i] * wi + a.det[j] * wj) / (0.5 * (rhoi + rhoj));
        sx -= w * vx;
        sy -= w * vy;
        sz -= w * vz;
      }
      const double mv[3] = {mj * vx, mj * vy, mj * vz}, G[3] = {Gx, Gy, Gz};
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) L[3 * p + q] -= mv[p] * G[q];
      if (wi > 0) {  // j within i's own kernel
        const double t = a.moment_factor(wi, scale, r2);
        Z += wi;
        Mxx += t * dx * dx, Mxy += t * dx * dy, Mxz += t * dx * dz;
        Myy += t * dy * dy, Myz += t * dy * dz, Mzz += t * dz * dz;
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
    const double inv_rho = 1.0 / rhoi;
    for (int p = 0; p < 9; ++p) a.dvdx[9 * i + p] = L[p] * inv_rho;
    a.zeroth[i] = Z;
    double* M = a.second + 6 * i;
    M[0] = Mxx, M[1] = Mxy, M[2] = Mxz, M[3] = Myy, M[4] = Myz, M[5] = Mzz;
  }
}

}  // namespace ejecta::plugins::asph
