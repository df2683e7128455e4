#include "ejecta/sdk/softening.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::sdk {

namespace {
// [G] = m^3 kg^-1 s^-2
constexpr Dimension kGravitationalConstant = dim::length.pow(3) / (dim::mass * dim::time.pow(2));
}  // namespace

const Declarations<SofteningOptions>& softening_declarations() {
  static const Declarations<SofteningOptions> d = [] {
    Declarations<SofteningOptions> d;
    d.real("G", &SofteningOptions::G, kGravitationalConstant,
           "Gravitational constant; change it only to run in another unit system")
        .positive()
        .finite();
    d.real("softening", &SofteningOptions::softening, dim::length,
           "Fixed softening length eps for every particle; unset: softening_factor x the smallest "
           "initial node spacing (or x h with adaptive_softening). The law is "
           "physics.gravity.softening_kernel; with a kernel, forces are exactly Newtonian beyond "
           "support x eps. 0 is allowed for Plummer only (unsoftened)")
        .min(0.0)
        .finite();
    d.real("softening_factor", &SofteningOptions::factor, dim::none,
           "eps as a multiple of the smallest initial node spacing (default 1 for a kernel, 0.5 "
           "for Plummer) or, with adaptive_softening, of each particle's h (default 1); used when "
           "`softening` is unset")
        .positive()
        .finite();
    d.boolean("adaptive_softening", &SofteningOptions::adaptive,
              "eps_i = softening_factor x h_i, following the smoothing lengths every step (needs "
              "hydro and a kernel law). Off by default: without the correction terms for a "
              "changing eps (Price & Monaghan 2007) energy is not conserved (the Evrard collapse "
              "drifts by 1.7e-2 of the initial potential energy instead of 1e-4); named in the manifest when on");
    return d;
  }();
  return d;
}

Softening::Softening(const SofteningOptions& o, std::string label)
    : label_(std::move(label)), G_(o.G), fixed_(o.softening), factor_(o.factor), adaptive_(o.adaptive) {}

void Softening::setup(const std::optional<KernelTable>& kernel, const ParticleStore& store,
                      const SceneInfo& scene) {
  from_h_ = false;
  if (fixed_) {
    if (kernel && *fixed_ == 0.0)
      throw InputError(label_ + ": softening = 0 needs physics.gravity.softening_kernel: plummer "
                       "(a kernel softening needs eps > 0); give a length, e.g. softening: 10 km");
    length_ = *fixed_;
    return;
  }
  if (adaptive_) {
    if (!kernel)
      throw InputError(label_ + ": adaptive_softening needs a kernel softening law (physics.gravity."
                       "softening_kernel: auto or a kernel name), not plummer");
    if (!store.has(field::smoothing_length))
      throw InputError(label_ + ": adaptive_softening follows the smoothing lengths, and this scene has "
                       "none (no physics.hydro); remove it or add hydro");
    from_h_ = true;
    factor_in_use_ = factor_.value_or(1.0);
    length_ = 0.0;  // known after the first fill()
    return;
  }
  factor_in_use_ = factor_.value_or(kernel ? 1.0 : 0.5);
  if (!(std::isfinite(scene.spacing) && scene.spacing > 0.0))
    throw InputError(label_ +
                     ": no softening length: `softening` is not set and the scene has no node "
                     "spacing to derive it from (spacing = " +
                     format_number(scene.spacing) +
                     " m); set physics.gravity.softening to a length, e.g. softening: 10 km");
  length_ = factor_in_use_ * scene.spacing;
}

void Softening::fill(const ParticleStore& store, std::span<double> eps) {
  fill(from_h_ ? store.get(field::smoothing_length) : std::span<const double>{}, eps);
}

void Softening::fill(std::span<const double> h, std::span<double> eps) {
  if (!from_h_) {
    std::fill(eps.begin(), eps.end(), length_);
    return;
  }
  if (h.size() != eps.size())
    throw RuntimeError(label_ + ": " + std::to_string(h.size()) + " smoothing lengths for " +
                       std::to_string(eps.size()) + " particles");
  const double f = factor_in_use_;
  double smallest = std::numeric_limits<double>::infinity();
  bool bad = false;
#pragma omp parallel for schedule(static) reduction(min : smallest) reduction(|| : bad)
  for (std::size_t i = 0; i < eps.size(); ++i) {
    eps[i] = f * h[i];
    smallest = std::min(smallest, eps[i]);
    bad = bad || !(eps[i] > 0.0 && std::isfinite(eps[i]));
  }
  if (bad) {
    for (std::size_t i = 0; i < eps.size(); ++i)
      if (!(eps[i] > 0.0 && std::isfinite(eps[i])))
        throw RuntimeError(label_ + ": particle " + std::to_string(i) + " has smoothing length " +
                           format_number(h[i]) + " m, so no softening length");
  }
  length_ = eps.empty() ? 0.0 : smallest;
}

std::string Softening::describe(const std::optional<KernelTable>& kernel) const {
  std::string text = kernel ? std::string(kernel->name()) + " softening" : std::string("plummer softening");
  if (fixed_) return text + ", eps = " + format_number(*fixed_) + " m";
  if (from_h_)
    return text + ", adaptive eps = " + format_number(factor_in_use_) +
           " x h (per particle, every step; no correction terms: energy is not conserved exactly)";
  return text + ", eps = " + format_number(length_) + " m (" + format_number(factor_in_use_) + " x node spacing)";
}

}  // namespace ejecta::sdk
