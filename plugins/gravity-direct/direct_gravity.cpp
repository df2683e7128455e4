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

void DirectGravity::declare_fields(sdk::ParticleStore& store) {
  store.declare(sdk::field::position);
  store.declare(sdk::field::mass);
  store.declare(sdk::field::acceleration);
  store.declare(sdk::field::gravity_acceleration);
  store.declare(sdk::field::potential);
}

void DirectGravity::setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) {
  softening_.setup(kernel_, store, scene);
  set_up_ = true;
  resolve_spans(store);
}

void DirectGravity::resolve_spans(sdk::ParticleStore& store) {
  const sdk::Vec3Span pos = store.vec3(sdk::field::position.name);
  x_ = pos.x;
  y_ = pos.y;
  z_ = pos.z;
  m_ = store.real(sdk::field::mass.name).data();
  acceleration_ = store.vec3(sdk::field::acceleration.name);
  gravity_acceleration_ = store.vec3(sdk::field::gravity_acceleration.name);
  potential_ = store.real(sdk::field::potential.name).data();
  n_ = store.size();
  store_ = &store;
  layout_version_ = store.layout_version();
  eps_.assign(n_, 0.0);
  rs2_.assign(n_, 0.0);
}

double DirectGravity::softening_length() const { return set_up_ ? softening_.length() : 0.0; }

std::string DirectGravity::approximations() const {
  // The manifest prefixes the component's name ("gravity.direct: ...").
  return softening_.describe(kernel_);
}

void DirectGravity::compute(sdk::ParticleStore& store, const sdk::StepInfo& /*step*/) {
  if (!set_up_) throw sdk::RuntimeError(std::string(kLabel) + ": compute() called before setup()");
  // One check per call, not per pair: re-resolve if the store was resized or swapped.
  if (&store != store_ || store.layout_version() != layout_version_ || store.size() != n_)
    resolve_spans(store);

  const std::int64_t n = static_cast<std::int64_t>(n_);
  gravity::Sources src;
  src.x = x_;
  src.y = y_;
  src.z = z_;
  src.m = m_;
  src.n = n;
  if (kernel_) {
    softening_.fill(store, eps_);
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
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    gravity::Target t;
    t.x = x_[i];
    t.y = y_[i];
    t.z = z_[i];
    t.self = i;
    gravity::Sums s;
    if (kernel_) {
      t.eps = eps_[i];
      t.rs2 = rs2_[i];
      s = kernel_sum(*kernel_, src, t, uniform);
    } else {
      s = plummer_sum(src, t, eps * eps);
    }
    gravity::store_result(s, G, static_cast<std::size_t>(i), gravity_acceleration_, acceleration_, potential_);
  }
  last_pair_count_ = n > 1 ? n * (n - 1) : 0;
}

}  // namespace ejecta::plugins::gravity_direct
