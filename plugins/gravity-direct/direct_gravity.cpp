#include "direct_gravity.hpp"

#include <cmath>
#include <string>

#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/gravity_sums.hpp"

namespace ejecta::plugins::gravity_direct {
namespace {

constexpr const char* kLabel = "gravity.direct";
namespace gravity = sdk::gravity;

// One target against every source. Compiled for three x86-64 levels (EJECTA_SIMD_CLONES; the
// AVX-512 path runs ~4x the SSE2 baseline), one indirect call per target, not per pair.
// uniform: one eps for every particle (a fixed softening): a leaner far-pair test.
EJECTA_SIMD_CLONES __attribute__((noinline)) gravity::Sums kernel_sum(
    const sdk::KernelTable& kernel, const gravity::Sources& src, const gravity::Target& t, bool uniform) {
  gravity::Sums s;
#define EJECTA_CALL(P)                                                  \
  if (uniform) gravity::accumulate_softened<P, true>(kernel, src, 0, src.n, t, s); \
  else gravity::accumulate_softened<P, false>(kernel, src, 0, src.n, t, s)
  EJECTA_KERNEL_WIDTH_SWITCH(kernel, EJECTA_CALL)
#undef EJECTA_CALL
  return s;
}

// Plummer: the j range is split at i so that leaving out the self term costs no branch per pair.
EJECTA_SIMD_CLONES __attribute__((noinline)) gravity::Sums plummer_sum(const gravity::Sources& src,
                                                                       const gravity::Target& t,
                                                                       double eps2) {
  gravity::Sums s;
  gravity::accumulate_plummer(src, 0, t.self, t, eps2, s);
  gravity::accumulate_plummer(src, t.self + 1, src.n, t, eps2, s);
  return s;
}

}  // namespace

sdk::ParameterSchema DirectGravity::schema() { return sdk::softening_declarations().schema(); }

DirectGravity::DirectGravity(const sdk::Parameters& parameters)
    : softening_(sdk::softening_declarations().read(parameters), kLabel) {}

void DirectGravity::bind(const sdk::GravityBindings& bindings) { kernel_ = bindings.softening_kernel; }

void DirectGravity::declare_fields(sdk::ParticleStore& store) { sdk::GravityFields::declare(store); }

void DirectGravity::setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) {
  softening_.setup(kernel_, store, scene);
  set_up_ = true;
  fields_.get(store);
}

double DirectGravity::softening_length() const { return set_up_ ? softening_.length() : 0.0; }

std::string DirectGravity::approximations() const {
  // The manifest prefixes the component's name ("gravity.direct: ...").
  return softening_.describe(kernel_);
}

void DirectGravity::compute(sdk::ParticleStore& store, const sdk::StepInfo& step) {
  if (!set_up_) throw sdk::RuntimeError(std::string(kLabel) + ": compute() called before setup()");
  // One check per call, not per pair: re-resolved if the store was resized or swapped.
  const sdk::GravityFields& f = fields_.get(store);
  const double* x = f.position.x;
  const double* y = f.position.y;
  const double* z = f.position.z;
  const std::int64_t n = static_cast<std::int64_t>(f.mass.size());
  eps_.resize(f.mass.size());
  rs2_.resize(f.mass.size());
  gravity::Sources src;
  src.x = x;
  src.y = y;
  src.z = z;
  src.m = f.mass.data();
  src.n = n;
  if (kernel_) {
    softening_.fill(f.smoothing_length, eps_);
    const double support = kernel_->support();
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) rs2_[i] = (support * eps_[i]) * (support * eps_[i]);
    src.eps = eps_.data();
    src.rs2 = rs2_.data();
  }
  const double G = softening_.G();
  const double eps = softening_.length();
  const bool uniform = !softening_.from_smoothing_length();

  // Each target i owns its sums and walks the sources in the same fixed order (j ascending),
  // whatever the thread count: no atomics, no cross-thread reductions, so the arrays are
  // bitwise identical from run to run. schedule(static): every i costs the same.
  // The self term is left out of both force and potential: it adds no force, and its potential
  // is an artefact of the softening (a resolution-dependent constant that would break the
  // bound-mass energy test).
  // With individual time steps only the active targets are summed (from every source).
  const std::int64_t targets = step.all_active() ? n : static_cast<std::int64_t>(step.active.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < targets; ++k) {
    const std::int64_t i = step.all_active() ? k : static_cast<std::int64_t>(step.active[static_cast<std::size_t>(k)]);
    gravity::Target t;
    t.x = x[i];
    t.y = y[i];
    t.z = z[i];
    t.self = i;
    gravity::Sums s;
    if (kernel_) {
      t.eps = eps_[i];
      t.rs2 = rs2_[i];
      s = kernel_sum(*kernel_, src, t, uniform);
    } else {
      s = plummer_sum(src, t, eps * eps);
    }
    gravity::store_result(s, G, static_cast<std::size_t>(i), f.gravity_acceleration, f.acceleration,
                          f.potential.data());
  }
  last_pair_count_ = n > 1 ? targets * (n - 1) : 0;
}

}  // namespace ejecta::plugins::gravity_direct
