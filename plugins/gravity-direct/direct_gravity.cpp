#include "direct_gravity.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::plugins::gravity_direct {
namespace {

constexpr const char* kLabel = "gravity.direct";

// [G] = m^3 kg^-1 s^-2
constexpr sdk::Dimension kGravitationalConstant =
    sdk::dim::length.pow(3) / (sdk::dim::mass * sdk::dim::time.pow(2));

SofteningKernel parse_kernel(const std::string& word) {
  if (word == "plummer") return SofteningKernel::plummer;
  throw sdk::InputError(std::string(kLabel) + ": unknown softening_kernel '" + word +
                        "' (known: plummer)");
}

const char* kernel_name(SofteningKernel k) {
  switch (k) {
    case SofteningKernel::plummer:
      return "plummer";
  }
  return "?";
}

// Partial sums for one target particle.
struct Sums {
  double ax = 0.0, ay = 0.0, az = 0.0;  // sum_j m_j (x_j - x_i) / (r^2 + eps^2)^{3/2}
  double phi = 0.0;                     // sum_j m_j / sqrt(r^2 + eps^2)
};

// Plummer-softened sum over sources j in [begin, end) for the target at (xi, yi, zi).
// Written for the vectoriser: unit-stride SoA loads, no branch, one sqrt and one division per
// pair (-fno-math-errno lets GCC vectorise the sqrt). `omp simd reduction` lets the compiler
// keep one partial sum per vector lane: the summation order is then fixed by the code path
// (the vector width), not by the thread count or the run, so results are bitwise reproducible.
inline __attribute__((always_inline)) void accumulate_plummer(
    const double* __restrict x, const double* __restrict y, const double* __restrict z,
    const double* __restrict m, std::int64_t begin, std::int64_t end, double xi, double yi,
    double zi, double eps2, Sums& s) {
  double ax = s.ax, ay = s.ay, az = s.az, phi = s.phi;
#pragma omp simd reduction(+ : ax, ay, az, phi)
  for (std::int64_t j = begin; j < end; ++j) {
    const double dx = x[j] - xi;
    const double dy = y[j] - yi;
    const double dz = z[j] - zi;
    const double r2 = dx * dx + dy * dy + dz * dz + eps2;
    const double inv_r = 1.0 / std::sqrt(r2);
    const double m_inv_r = m[j] * inv_r;
    const double m_inv_r3 = m_inv_r * inv_r * inv_r;
    ax += m_inv_r3 * dx;
    ay += m_inv_r3 * dy;
    az += m_inv_r3 * dz;
    phi += m_inv_r;
  }
  s.ax = ax;
  s.ay = ay;
  s.az = az;
  s.phi = phi;
}

// The pair loop is bound by the throughput of sqrt and division, which the vector width
// multiplies: the baseline x86-64 build (SSE2, 2 lanes) reaches ~5e8 pairs/s per core, the
// AVX-512 path ~2e9. So on x86-64 the per-target kernel is compiled for three ISA levels and
// the loader picks the best one the CPU has, once (an ifunc): no -march=native needed, and
// one indirect call per target, not per pair. A given machine always takes the same path,
// so results stay bitwise reproducible there; across CPUs of different ISA levels they may
// differ in the last bits (the lane count sets the summation order).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(EJECTA_NO_TARGET_CLONES)
#define EJECTA_GRAVITY_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define EJECTA_GRAVITY_CLONES
#endif

// Sums over every source but i itself: the j range is split at i so that leaving out the
// self term costs no branch per pair.
EJECTA_GRAVITY_CLONES __attribute__((noinline)) Sums sum_for_target(
    const double* __restrict x, const double* __restrict y, const double* __restrict z,
    const double* __restrict m, std::int64_t i, std::int64_t n, double eps2) {
  Sums s;
  const double xi = x[i], yi = y[i], zi = z[i];
  accumulate_plummer(x, y, z, m, 0, i, xi, yi, zi, eps2, s);
  accumulate_plummer(x, y, z, m, i + 1, n, xi, yi, zi, eps2, s);
  return s;
}

}  // namespace

sdk::ParameterSchema DirectGravity::schema() {
  sdk::ParameterSchema s;
  s.real("G", kGravitationalConstant,
         "Gravitational constant; change it only to run in another unit system")
      .def(sdk::constants::G)
      .positive();
  s.choice("softening_kernel", {"plummer"},
           "Shape of the softened potential: plummer, phi = -G m / sqrt(r^2 + eps^2)")
      .def(std::string("plummer"));
  s.real("softening", sdk::dim::length,
         "Softening length eps; when unset, eps = softening_factor * the scene's node spacing. "
         "0 gives unsoftened Newtonian gravity (coincident particles then give non-finite "
         "accelerations)")
      .min(0.0);
  s.real("softening_factor", sdk::dim::none,
         "eps as a fraction of the smallest initial node spacing, used when `softening` is unset")
      .def(0.5)
      .positive();
  return s;
}

namespace {
DirectGravityOptions options_from(const sdk::Parameters& p) {
  DirectGravityOptions o;
  o.G = p.real("G");
  o.kernel = parse_kernel(p.string("softening_kernel"));
  if (p.has("softening")) o.softening = p.real("softening");
  o.softening_factor = p.real("softening_factor");
  return o;
}
}  // namespace

DirectGravity::DirectGravity(const sdk::Parameters& parameters)
    : DirectGravity(options_from(parameters)) {}

DirectGravity::DirectGravity(const DirectGravityOptions& options) : options_(options) {
  // The scenario loader checks these ranges already; a component built directly (tests, other
  // front ends) gets the same refusal.
  if (!(std::isfinite(options_.G) && options_.G > 0.0))
    throw sdk::InputError(std::string(kLabel) + ": G must be a finite number > 0, got " +
                          sdk::format_number(options_.G));
  if (options_.softening && !(std::isfinite(*options_.softening) && *options_.softening >= 0.0))
    throw sdk::InputError(std::string(kLabel) + ": softening must be a finite length >= 0, got " +
                          sdk::format_number(*options_.softening) + " m");
  if (!(std::isfinite(options_.softening_factor) && options_.softening_factor > 0.0))
    throw sdk::InputError(std::string(kLabel) + ": softening_factor must be > 0, got " +
                          sdk::format_number(options_.softening_factor));
}

void DirectGravity::declare_fields(sdk::ParticleStore& store) {
  store.declare(sdk::field::position);
  store.declare(sdk::field::mass);
  store.declare(sdk::field::acceleration);
  store.declare(sdk::field::gravity_acceleration);
  store.declare(sdk::field::potential);
}

void DirectGravity::setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) {
  if (options_.softening) {
    eps_ = *options_.softening;
  } else {
    if (!(std::isfinite(scene.spacing) && scene.spacing > 0.0))
      throw sdk::InputError(
          std::string(kLabel) +
          ": no softening length: `softening` is not set and the scene has no node spacing "
          "to derive it from (spacing = " +
          sdk::format_number(scene.spacing) +
          " m); set physics.gravity.softening to a length, e.g. softening: 10 km");
    eps_ = options_.softening_factor * scene.spacing;
  }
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
}

double DirectGravity::softening_length() const {
  if (set_up_) return eps_;
  return options_.softening.value_or(0.0);
}

std::string DirectGravity::approximations() const {
  // The manifest prefixes the component's name ("gravity.direct: ...").
  std::string text = std::string(kernel_name(options_.kernel)) + " softening, eps = " +
                     sdk::format_number(softening_length()) + " m";
  if (!options_.softening) text += " (" + sdk::format_number(options_.softening_factor) + " x node spacing)";
  return text;
}

void DirectGravity::compute(sdk::ParticleStore& store, const sdk::StepInfo& /*step*/) {
  if (!set_up_)
    throw sdk::RuntimeError(std::string(kLabel) + ": compute() called before setup()");
  // One check per call, not per pair: re-resolve if the store was resized or swapped.
  if (&store != store_ || store.layout_version() != layout_version_ || store.size() != n_)
    resolve_spans(store);

  const std::int64_t n = static_cast<std::int64_t>(n_);
  const double* __restrict x = x_;
  const double* __restrict y = y_;
  const double* __restrict z = z_;
  const double* __restrict m = m_;
  double* __restrict ax = acceleration_.x;
  double* __restrict ay = acceleration_.y;
  double* __restrict az = acceleration_.z;
  double* __restrict gx = gravity_acceleration_.x;
  double* __restrict gy = gravity_acceleration_.y;
  double* __restrict gz = gravity_acceleration_.z;
  double* __restrict pot = potential_;
  const double G = options_.G;
  const double eps2 = eps_ * eps_;

  // Each target i owns its sums and walks the sources in the same fixed order (j ascending),
  // whatever the thread count: no atomics, no cross-thread reductions, so the arrays are
  // bitwise identical from run to run. schedule(static): every i costs the same.
  //
  // a_i   =  G sum_{j != i} m_j (x_j - x_i) / (|x_j - x_i|^2 + eps^2)^{3/2}
  // phi_i = -G sum_{j != i} m_j / sqrt(|x_j - x_i|^2 + eps^2)            (Plummer softening)
  // The self term is left out of both: it adds no force, and its potential -G m_i / eps is an
  // artefact of the softening (it would shift every particle's potential by a resolution-
  // dependent constant and break the bound-mass energy test).
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Sums s = sum_for_target(x, y, z, m, i, n, eps2);
    const double g_x = G * s.ax, g_y = G * s.ay, g_z = G * s.az;
    gx[i] = g_x;
    gy[i] = g_y;
    gz[i] = g_z;
    ax[i] += g_x;  // the scheduler zeroed "acceleration" before gathering rates
    ay[i] += g_y;
    az[i] += g_z;
    pot[i] = -G * s.phi;
  }
  last_pair_count_ = n > 1 ? n * (n - 1) : 0;
}

}  // namespace ejecta::plugins::gravity_direct
