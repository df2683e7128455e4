#pragma once
// The largest smoothing length of an SPH-family hydro solver (hydro.sph, hydro.asph), shared so
// that both derive it alike: seed A4's density floor rho_min = m / h_max^3 rests on it.
#include <string>

#include "ejecta/sdk/component.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/log.hpp"

namespace ejecta::sdk {

// h_max when given (> 0), else factor x the scene's smallest node spacing; in a periodic box
// capped (and logged) so that a kernel of that size, reaching support x h_max, stays below half
// the shortest periodic edge and never sees two images of one neighbour. Refused (InputError,
// naming `label`) when there is none or when h_min lies above it.
inline double resolve_h_max(const std::string& label, double h_max, double factor, double h_min,
                            const SceneInfo& scene, double support) {
  double h = h_max > 0 ? h_max : factor * scene.spacing;
  if (!(h > 0)) throw InputError(label + ": no h_max: set physics.hydro.h_max (the scene has no node spacing)");
  for (int k = 0; k < 3; ++k)
    if (scene.domain.periodic[k]) {
      const double cap = 0.499 * scene.domain.length(k) / support;
      if (cap < h) {
        log::info(label + ": h_max lowered from " + format_number(h) + " m to " + format_number(cap) +
                  " m so that kernels stay within half the periodic box");
        h = cap;
      }
    }
  if (h_min > h)
    throw InputError(label + ": h_min (" + format_number(h_min) + " m) is above h_max (" + format_number(h) + " m)");
  return h;
}

}  // namespace ejecta::sdk
