#pragma once
// The simulated domain: open space (the default, for impacts) or a box periodic along any of
// its axes (for verification problems: shock tubes, blast waves, planar shocks). Pair loops in
// a periodic box take the nearest image of each separation with nearest_image(); positions are
// wrapped back into the box by the scheduler after every drift.
#include <cmath>

namespace ejecta::sdk {

struct Domain {
  bool periodic[3] = {false, false, false};
  double lower[3] = {0, 0, 0};  // the box, along periodic axes [m]
  double upper[3] = {0, 0, 0};

  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }
  double length(int k) const { return upper[k] - lower[k]; }

  // The nearest image of a separation component along axis k (|dx| <= L/2 afterwards).
  double nearest(double dx, int k) const {
    if (!periodic[k]) return dx;
    const double L = upper[k] - lower[k];
    if (dx > 0.5 * L) return dx - L;
    if (dx < -0.5 * L) return dx + L;
    return dx;
  }
  void nearest_image(double& dx, double& dy, double& dz) const {
    dx = nearest(dx, 0);
    dy = nearest(dy, 1);
    dz = nearest(dz, 2);
  }
  // A coordinate along axis k brought back into [lower, upper) (a particle moves less than a
  // box length per step, so one shift suffices; the loop guards the pathological case).
  double wrap(double x, int k) const {
    if (!periodic[k]) return x;
    const double L = upper[k] - lower[k];
    while (x >= upper[k]) x -= L;
    while (x < lower[k]) x += L;
    return x;
  }
};

// The nearest-image separation in a pair loop compiled for open space or a periodic box: the
// open-space form carries no branch (SPH-family pair loops, hydro.sph and hydro.asph).
template <bool Periodic>
inline void separation(const Domain& dom, double& dx, double& dy, double& dz) {
  if constexpr (Periodic) dom.nearest_image(dx, dy, dz);
}

}  // namespace ejecta::sdk
