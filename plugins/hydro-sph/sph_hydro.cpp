#include "sph_hydro.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/log.hpp"
#include "ejecta/sdk/smoothing_limits.hpp"

namespace ejecta::plugins::sph {
namespace {

constexpr const char* kLabel = "hydro.sph";
namespace field = sdk::field;

const sdk::Field<sdk::Vec3> xsph_field{"xsph_velocity", sdk::dim::speed, "",
                                       "XSPH correction added to the velocity in the drift"};

// Smoothing-length iteration of summation density: growth allowed per neighbour gather, the
// number of gathers, and the relative tolerance on h.
constexpr double kGrow = 1.3;
constexpr int kRounds = 8;
constexpr double kTolerance = 1e-8;

}  // namespace

void SphFields::bind(sdk::ParticleStore& store, const SphOptions& options) {
  // The particles, as the scheduler moves them.
  x = store.get(field::position), v = store.get(field::velocity);
  m = store.get(field::mass), material = store.get(field::material);
  // The thermodynamic state (P and c from the EOS each step; h and rho kept by constrain()).
  rho = store.get(field::density), u = store.get(field::internal_energy), h = store.get(field::smoothing_length);
  P = store.get(field::pressure), c = store.get(field::sound_speed);
  // What compute() writes for the integrator and the Courant criterion.
  acceleration = store.get(field::acceleration), du = store.get(field::internal_energy_rate);
  vsig = store.get(field::signal_speed);
  if (!options.summation) drho = store.get(field::density_rate);
  if (options.balsara) {
    balsara = store.get(field::balsara);
    divv = store.get(field::velocity_divergence);
  }
  if (options.xsph > 0) xsph = store.get(xsph_field);
}

const sdk::Declarations<SphOptions>& SphHydro::declarations() {
  static const sdk::Declarations<SphOptions> d = [] {
    using O = SphOptions;
    namespace dim = sdk::dim;
    sdk::Declarations<O> d;
    d.choice("density", &O::summation, {{"continuity", false}, {"summation", true}},
             "How density is found: integrating the continuity equation (the seed's choice, Appendix A) "
             "or by kernel summation over the neighbours");
    // eta and h_max: 0 in the struct stands for unset (the kernel's eta, h_max_factor x spacing).
    d.real("eta", &O::eta, dim::none,
           "Smoothing length in units of the local particle spacing, h = eta (m / rho)^(1/3) (sets the neighbour number); "
           "unset: the kernel's recommended value (1.2 for the cubic spline, about 58 neighbours)")
        .no_default()
        .positive()
        .max(3.0);
    d.real("h_max", &O::h_max, dim::length,
           "Largest smoothing length; sets the density floor rho_min = m / h_max^3 (seed A4); unset: h_max_factor x the initial node spacing")
        .no_default()
        .positive();
    d.real("h_max_factor", &O::h_max_factor, dim::none,
           "h_max in units of the smallest initial node spacing, when h_max is unset (seed: 'a few times')")
        .positive();
    d.real("h_min", &O::h_min, dim::length, "Smallest smoothing length; 0: no limit").min(0.0);
    d.real("alpha", &O::alpha, dim::none, "Linear (bulk) artificial viscosity coefficient (Monaghan 1992)").min(0.0);
    d.real("beta", &O::beta, dim::none, "Quadratic (von Neumann-Richtmyer) artificial viscosity coefficient").min(0.0);
    d.boolean("balsara", &O::balsara,
              "Scale the viscosity by the Balsara (1995) factor |div v| / (|div v| + |curl v|) to spare shear flows");
    d.real("xsph", &O::xsph, dim::none,
           "XSPH coefficient eps (Monaghan 1989): particles drift with the velocity smoothed by this fraction; 0: off")
        .range(0.0, 1.0);
    return d;
  }();
  return d;
}

SphHydro::SphHydro(const sdk::Parameters& parameters) : SphHydro(declarations().read(parameters)) {}

SphHydro::SphHydro(const SphOptions& options) : options_(options) {
  // The loader enforces each declared range; this check relates two keys.
  if (options_.h_max > 0 && options_.h_min > options_.h_max)
    throw sdk::InputError(std::string(kLabel) + ": h_min (" + sdk::format_number(options_.h_min) + " m) is above h_max (" +
                          sdk::format_number(options_.h_max) + " m)");
}

void SphHydro::bind(sdk::HydroBindings bindings) {
  if (bindings.eos.empty())
    throw sdk::InputError(std::string(kLabel) + ": the scene defines no materials; hydro needs an EOS for every body");
  for (std::size_t k = 0; k < bindings.eos.size(); ++k)
    if (!bindings.eos[k])
      throw sdk::InputError(std::string(kLabel) + ": material '" + bindings.material_names[k] + "' has no EOS");
  bindings_ = std::move(bindings);
  eta_ = options_.eta > 0 ? options_.eta : bindings_.kernel.eta();
  if (!(eta_ > 0)) eta_ = 1.2;
}

std::vector<sdk::EvolvedField> SphHydro::evolved_fields() const {
  std::vector<sdk::EvolvedField> out{{field::internal_energy.name, field::internal_energy_rate.name}};
  if (!options_.summation) out.push_back({field::density.name, field::density_rate.name});
  return out;
}

void SphHydro::declare_fields(sdk::ParticleStore& store) {
  for (const sdk::FieldSpec* f : std::initializer_list<const sdk::FieldSpec*>{
           &field::density, &field::internal_energy, &field::pressure, &field::sound_speed, &field::smoothing_length,
           &field::internal_energy_rate, &field::signal_speed, &field::material})
    store.declare(*f);
  if (!options_.summation) store.declare(field::density_rate);
  if (options_.balsara) {
    store.declare(field::balsara);
    store.declare(field::velocity_divergence);
  }
  if (options_.xsph > 0) store.declare(xsph_field);
}

void SphHydro::setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) {
  domain_ = scene.domain;
  h_max_ = sdk::resolve_h_max(kLabel, options_.h_max, options_.h_max_factor, options_.h_min, scene,
                              bindings_.kernel.support());
  // First smoothing lengths from the initial densities; summation refines them in compute().
  const SphFields& f = fields_.get(store, options_);
  const auto h = f.h;
  const auto m = f.m;
  const auto rho = f.rho;
  bool fresh = true;  // a restart brings its smoothing lengths along
  for (double v : h)
    if (v > 0) { fresh = false; break; }
  if (fresh)
    for (std::size_t i = 0; i < h.size(); ++i)
      h[i] = std::clamp(eta_ * std::cbrt(m[i] / rho[i]), options_.h_min, h_max_);
  min_h_ = h.empty() ? 0.0 : *std::min_element(h.begin(), h.end());
}

void SphHydro::tie_h_to_density(sdk::ParticleStore& store) {
  const SphFields& f = fields_.get(store, options_);
  const auto h = f.h;
  const auto rho = f.rho;
  const auto m = f.m;
  const double hmax3 = h_max_ * h_max_ * h_max_, eta = eta_, hmin = options_.h_min, hmax = h_max_;
  const std::size_t n = h.size();
  double lo = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min : lo)
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = std::max(rho[i], m[i] / hmax3);  // seed A4
    h[i] = std::clamp(eta * std::cbrt(m[i] / rho[i]), hmin, hmax);
    lo = std::min(lo, h[i]);
  }
  min_h_ = n ? lo : 0.0;
}

void SphHydro::constrain(sdk::ParticleStore& store) {
  if (!options_.summation) {
    tie_h_to_density(store);
    return;
  }
  const auto h = fields_.get(store, options_).h;
  min_h_ = h.empty() ? 0.0 : *std::min_element(h.begin(), h.end());
}

// Summation density with h = eta (m_i / rho_i)^(1/3): per particle, solve
//   F(h) = sum_j m_j w(r_ij / h) - m_i eta^3 = 0        (rho h^3 = m eta^3; w = h^3 W, self included)
// by Newton's method safeguarded by bisection; F increases with h. Candidates are gathered out
// to kGrow times the support of the current h; a particle whose root lies beyond is moved to
// the edge and gathered again in the next round.
const sdk::Octree& SphHydro::tree_for(const sdk::StepInfo& step, sdk::ConstVec3Span x) {
  if (step.tree && step.tree->size() == x.n) return *step.tree;
  own_tree_.build(x, 32);
  return own_tree_;
}

void SphHydro::solve_smoothing_lengths(sdk::ParticleStore& store, std::span<const std::uint32_t> active,
                                       const sdk::Octree& tree) {
  const SphFields& fields = fields_.get(store, options_);
  const auto x = fields.x;
  const auto m = fields.m;
  const auto h = fields.h;
  const auto rho = fields.rho;
  const std::size_t n = h.size();
  const sdk::KernelTable& kernel = bindings_.kernel;
  const double support = kernel.support(), eta3 = eta_ * eta_ * eta_, hmin = options_.h_min, hmax = h_max_;
  // With a subset active the others keep their h and rho (no gather, no iteration).
  std::vector<char> done(n, active.empty() ? 0 : 1);
  for (const std::uint32_t i : active) done[i] = 0;
  radius_.resize(n);
  for (int round = 0; round < kRounds; ++round) {
    std::size_t pending = 0;
    for (std::size_t i = 0; i < n; ++i) {
      radius_[i] = done[i] ? 0.0 : support * std::min(h[i] * kGrow, hmax);
      pending += !done[i];
    }
    if (pending == 0) break;
    search_.gather(tree, radius_, {}, list_, domain_);
    const bool periodic = domain_.any_periodic();
    kernel.dispatch([&](auto p) {
      constexpr int P = decltype(p)::value;
      const double w0 = kernel.w_q<P>(0.0);
#pragma omp parallel
      {
        std::vector<double> r, mj;
#pragma omp for schedule(dynamic, 64)
        for (std::size_t i = 0; i < n; ++i) {
          if (done[i]) continue;
          r.clear();
          mj.clear();
          for (std::int64_t s = list_.offset[i]; s < list_.offset[i + 1]; ++s) {
            const std::uint32_t j = list_.index[s];
            double dx = x.x[i] - x.x[j], dy = x.y[i] - x.y[j], dz = x.z[i] - x.z[j];
            if (periodic) domain_.nearest_image(dx, dy, dz);
            r.push_back(std::sqrt(dx * dx + dy * dy + dz * dz));
            mj.push_back(m[j]);
          }
          const double target = m[i] * eta3;
          auto F = [&](double hh, double& dF) {
            const double inv = 1.0 / hh;
            double f = m[i] * w0 - target, d = 0;
            for (std::size_t t = 0; t < r.size(); ++t) {
              double w, dw;
              const double q = r[t] * inv;
              kernel.w_dw_q<P>(q, w, dw);
              f += mj[t] * w;
              d -= mj[t] * dw * q * inv;  // d w(r/h)/dh = -w'(q) q / h
            }
            dF = d;
            return f;
          };
          const double reach = std::min(h[i] * kGrow, hmax);  // candidates are complete up to here
          double lo = std::max(hmin, h[i] / kGrow), hi = reach, dF = 0;
          if (lo >= hi) lo = hi;
          const double f_hi = F(hi, dF);
          double hh;
          if (f_hi < 0) {
            hh = hi;  // too few neighbours: grow (and gather again, unless capped at h_max)
            done[i] = hi >= hmax;
          } else if (F(lo, dF) > 0) {
            hh = lo;  // too many: shrink (the candidates stay complete), unless at h_min
            done[i] = lo <= hmin;
          } else {
            hh = std::clamp(h[i], lo, hi);
            for (int it = 0; it < 60; ++it) {
              const double f = F(hh, dF);
              if (f > 0) hi = hh; else lo = hh;
              double next = dF > 0 ? hh - f / dF : 0.5 * (lo + hi);
              if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
              const bool converged = std::abs(next - hh) <= kTolerance * hh || hi - lo <= kTolerance * hh;
              hh = next;
              if (converged) break;
            }
            done[i] = 1;
          }
          h[i] = hh;
          double unused;
          rho[i] = (F(hh, unused) + target) / (hh * hh * hh);
        }
      }
    });
  }
  std::size_t unconverged = 0;
  for (std::size_t i = 0; i < n; ++i) unconverged += !done[i];
  if (unconverged)
    sdk::log::warn(std::string(kLabel) + ": " + std::to_string(unconverged) +
                   " smoothing lengths did not converge in " + std::to_string(kRounds) + " neighbour gathers");
  const double hmax3 = hmax * hmax * hmax;
  double lo = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = std::max(rho[i], m[i] / hmax3);  // seed A4
    lo = std::min(lo, h[i]);
  }
  min_h_ = n ? lo : 0.0;
}

SphArrays SphHydro::arrays(const SphFields& f) const {
  SphArrays a;
  a.n = f.m.size();
  a.x = f.x.x, a.y = f.x.y, a.z = f.x.z;
  a.vx = f.v.x, a.vy = f.v.y, a.vz = f.v.z;
  a.m = f.m.data();
  a.rho = f.rho.data();
  a.P = f.P.data();
  a.c = f.c.data();
  a.h = f.h.data();
  if (options_.balsara) a.balsara = f.balsara.data();
  a.ax = f.acceleration.x, a.ay = f.acceleration.y, a.az = f.acceleration.z;
  a.du = f.du.data();
  if (!options_.summation) a.drho = f.drho.data();
  a.vsig = f.vsig.data();
  if (options_.xsph > 0) a.xsph_x = f.xsph.x, a.xsph_y = f.xsph.y, a.xsph_z = f.xsph.z;
  return a;
}

void SphHydro::compute(sdk::ParticleStore& store, const sdk::StepInfo& step) {
  const SphFields& f = fields_.get(store, options_);
  const sdk::Octree& tree = tree_for(step, f.x);
  if (options_.summation) solve_smoothing_lengths(store, step.active, tree);
  evaluate_eos_by_material(bindings_.eos, f.material, f.rho, f.u, f.P, f.c, eos_scratch_);
  const auto h = f.h;
  const std::size_t n = h.size();
  const sdk::KernelTable& kernel = bindings_.kernel;
  radius_.resize(n);
  for (std::size_t i = 0; i < n; ++i) radius_[i] = kernel.support() * h[i];
  if (n == 0) return;
  // Individual time steps: lists (and so rates) for the active particles only; their
  // neighbours enter with the state the scheduler predicted for them.
  search_.symmetric(tree, radius_, step.active, list_, domain_);
  SphArrays a = arrays(f);
  if (!step.all_active()) a.rows = step.active.data();
  const SphCoefficients k{options_.alpha, options_.beta, options_.xsph};
  const bool periodic = domain_.any_periodic();
  kernel.dispatch([&](auto p) {
    constexpr int P = decltype(p)::value;
    if (options_.balsara) {
      double* divv = f.divv.data();
      double* factor = f.balsara.data();
      if (periodic) balsara_factors<P, true>(kernel, domain_, list_, a, divv, factor);
      else balsara_factors<P, false>(kernel, domain_, list_, a, divv, factor);
    }
    if (periodic) forces<P, true>(kernel, domain_, list_, a, k);
    else forces<P, false>(kernel, domain_, list_, a, k);
  });
}

std::string SphHydro::drift_velocity() const { return options_.xsph > 0 ? xsph_field.name : std::string{}; }

std::string SphHydro::approximations() const {
  return options_.xsph > 0 ? "XSPH drift with eps = " + sdk::format_number(options_.xsph) + " (positions move with a smoothed velocity)" : "";
}

}  // namespace ejecta::plugins::sph
