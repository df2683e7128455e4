#pragma once
// Placement quality of one body's SPH nodes (neighbour spacing statistics, density scatter,
// hydrostatic drift), used by `ejecta compare-placers` and by verification
// checks. Two standalone measurements:
//
// measure_placement(): the nodes as placed, against the density the body was built with.
//   - nearest-neighbour distance d_i = min_j |x_i - x_j|: mean and coefficient of variation
//     (population std / mean). A perfect lattice has CV = 0; a Poisson (uniform random) set
//     has CV ~ 0.52.
//   - neighbour count N_i = #{j != i : |x_i - x_j| < support * h_i} (the node itself is not
//     counted; KernelTable::neighbours(eta) is the expected value of N_i in a uniform medium):
//     mean, population std, min, max over all nodes.
//   - SPH summation density rho_i = sum_j m_j W(|x_i - x_j|, h_i), self term j = i included
//     (a gather sum with each node's own h), and its relative error e_i = rho_i / rho_exp,i - 1
//     against the expected density. Reported as mean ("bias") and rms about the mean
//     ("scatter") over the bulk (r < bulk_fraction R, default 0.7), over the surface layer
//     (R - r < h_i: the outermost smoothing length, where kernels reach past the surface and
//     the sum falls short; the deficit is the "surface" bias), over all nodes, and as a radial
//     profile of mean e in bins of r / R.
//   A lattice's bulk bias is not zero: it is the lattice sum of the kernel minus one,
//   sum_lattice d^3 W(|k| d, h) - 1 (a few 1e-3 for the cubic spline at h = 1.2 d); the scatter
//   about it is what distinguishes placements.
//
// settling(): the body's initial and final state (positions, velocities, masses), for "does
// it sit still": v_rms / v_esc with v_rms = sqrt(sum m |v - v_com|^2 / M) of the final state
// and v_esc = sqrt(2 G M / R); the radius drift, the relative change of the mass-weighted rms
// radius about the centre of mass, sqrt(sum m |x - x_com|^2 / M), final / initial - 1; and,
// for information, the relative change of the radius about the centre of mass that encloses
// 90 % of the mass. A settled hydrostatic target has v_rms / v_esc < 1e-2 after 5 gravity
// times and |radius drift| < 1e-2.
//
// No O(N^2): neighbours come from sdk::NeighbourSearch (a gather with radius support * h_i);
// the per-node work runs in OpenMP, the sums over nodes run serially in node order, so the
// results do not depend on the thread count. Open space only (no periodic images).
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "ejecta/sdk/kernel.hpp"
#include "ejecta/sdk/particles.hpp"

namespace ejecta::core {

// One body's nodes for measure_placement(). Spans of equal length (positions as x, y, z arrays).
struct PlacementNodes {
  sdk::ConstVec3Span position;
  std::span<const double> mass;
  // Per-node smoothing lengths; empty: h_i = eta (m_i / rho_exp,i)^(1/3) with
  // PlacementOptions::eta, or the kernel's recommended eta() when that is 0.
  std::span<const double> smoothing_length;
  // The density each node should have (the profile the body was built with); empty: every
  // node has `uniform_density`.
  std::span<const double> expected_density;
  double uniform_density = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the body's centre
  double radius = 0.0;                               // the body's radius R [m]
};

struct PlacementOptions {
  double bulk_fraction = 0.7;  // bulk: r < bulk_fraction * R
  int profile_bins = 20;       // radial profile: bins of equal width in r / R over [0, 1]
  double eta = 0.0;            // for derived smoothing lengths; 0: the kernel's eta()
};

// Relative density error e = rho_sph / rho_exp - 1 over a set of nodes.
struct DensityErrorStats {
  std::int64_t nodes = 0;
  double bias = 0.0;     // mean of e (NaN for no nodes)
  double scatter = 0.0;  // rms of e about its mean (NaN for no nodes)
  double min = 0.0, max = 0.0;
};

struct RadialBin {
  double r_lo = 0.0, r_hi = 0.0;  // in units of R; the last bin also holds nodes with r >= R
  std::int64_t nodes = 0;
  double mean_radius = 0.0;  // mean r / R of its nodes (NaN when empty): where to plot the bin
  double mean_error = 0.0;   // mean e of its nodes (NaN when empty)
};

struct PlacementQuality {
  std::int64_t nodes = 0;
  // Nearest-neighbour distance [m]: mean and std / mean (NaN with fewer than two nodes).
  double spacing_mean = 0.0, spacing_cv = 0.0, spacing_min = 0.0, spacing_max = 0.0;
  // Neighbours within support * h_i (the node itself not counted).
  double neighbours_mean = 0.0, neighbours_std = 0.0;
  std::int64_t neighbours_min = 0, neighbours_max = 0;
  double h_mean = 0.0;  // mean smoothing length used [m]
  DensityErrorStats bulk, surface, all;
  std::vector<RadialBin> profile;
};

// Throws sdk::InputError for spans of different lengths, no nodes, R <= 0, a non-positive or
// non-finite mass, smoothing length or expected density, or derived smoothing lengths without
// an eta.
PlacementQuality measure_placement(const PlacementNodes& nodes, const sdk::KernelTable& kernel,
                                   const PlacementOptions& options = {});
// The same from positions as vectors (copied into x, y, z arrays).
PlacementQuality measure_placement(const std::vector<Eigen::Vector3d>& positions, std::span<const double> mass,
                                   std::span<const double> smoothing_length,
                                   std::span<const double> expected_density, const Eigen::Vector3d& centre,
                                   double radius, const sdk::KernelTable& kernel,
                                   const PlacementOptions& options = {});

// One body's state for settling(): spans of equal length.
struct BodyState {
  sdk::ConstVec3Span position, velocity;
  std::span<const double> mass;
};

struct SettlingMetrics {
  double mass = 0.0;              // M, the final state's total mass [kg]
  double v_esc = 0.0;             // sqrt(2 G M / R) [m/s]
  double v_rms_initial = 0.0;     // sqrt(sum m |v - v_com|^2 / M) of the initial state [m/s]
  double v_rms = 0.0;             // the same of the final state [m/s]
  double v_rms_over_v_esc = 0.0;  // v_rms / v_esc (final state)
  double rms_radius_initial = 0.0, rms_radius_final = 0.0;  // sqrt(sum m |x - x_com|^2 / M) [m]
  double radius_drift = 0.0;  // rms_radius_final / rms_radius_initial - 1
  double r90_initial = 0.0, r90_final = 0.0;  // radius about x_com enclosing 90 % of the mass [m]
  double r90_drift = 0.0;                     // r90_final / r90_initial - 1 (informational)
};

// `radius` is the body's radius R for v_esc. Throws sdk::InputError for spans of different
// lengths, an empty state, a non-positive total mass or R <= 0. The two states may hold
// different node counts (escaping nodes removed, say); each is measured on its own.
SettlingMetrics settling(const BodyState& initial, const BodyState& final_state, double radius);

// The radius about `centre` within which the fraction `fraction` (0, 1] of the mass lies: the
// distance of the node at which the cumulative mass, nodes sorted by distance, first reaches it.
double mass_fraction_radius(sdk::ConstVec3Span position, std::span<const double> mass,
                            const Eigen::Vector3d& centre, double fraction);

}  // namespace ejecta::core
