#include "tillotson_eos.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::plugins::eos_tillotson {
namespace {

constexpr const char* kLabel = "eos.tillotson";
// Densities below this fraction of rho0 are evaluated at it (see the header): it keeps 1/eta^2
// <= 1e40 and z <= 1e20, so every term below stays finite for any finite parameter set.
constexpr double kDensityGuardFraction = 1e-20;

// Benz & Asphaug (1999) Table II in SI (Melosh 1989 convention: alpha on the quadratic term,
// beta on the linear one; cross-checked against miluphcuda, the Reinhardt & Stadel library,
// SWIFT and WoMa), and the named variants users ask for.
//                                     rho0    A        B        u0      u_iv    u_cv    a    b    alpha beta
constexpr TillotsonMaterial kBasalt{2700.0, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 1.82e7, 0.5, 1.5, 5.0, 5.0};
constexpr TillotsonMaterial kIce{917.0, 9.47e9, 9.47e9, 1.0e7, 7.73e5, 3.04e6, 0.3, 0.1, 10.0, 5.0};

constexpr TillotsonMaterial with(TillotsonMaterial m, double TillotsonMaterial::*constant, double value) {
  m.*constant = value;
  return m;
}

// Every preset, once: the choice words, the lookup and the doc of `preset` come from here.
constexpr TillotsonPreset kPresets[] = {
    {"ice", kIce, "Benz & Asphaug 1999 Table II"},
    {"basalt", kBasalt, "Benz & Asphaug 1999 Table II"},
    {"pure-ice-spheral", with(kIce, &TillotsonMaterial::B, 1.33e10), "ice with B = 1.33e10 Pa"},  // Spheral's "pure ice"
    {"basalt-spheral", with(kBasalt, &TillotsonMaterial::rho0, 2900.0),
     "basalt with rho0 = 2900 kg/m^3"},  // Spheral's basalt since 2022
    {"ice-melosh", with(with(with(kIce, &TillotsonMaterial::rho0, 1293.0), &TillotsonMaterial::A, 1.07e10),
                        &TillotsonMaterial::B, 6.5e10),
     "Melosh 1989: rho0 = 1293, A = 1.07e10, B = 6.5e10"},
};

// "ice, basalt, pure-ice-spheral, ...", for messages.
std::string listed_presets() {
  std::string out;
  for (const auto& p : kPresets) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

// "ice or basalt (Benz & Asphaug 1999 Table II), pure-ice-spheral (ice with ...), ...": presets
// from the same source are named together.
std::string described_presets() {
  std::string out;
  const std::size_t n = std::size(kPresets);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && kPresets[j].source == kPresets[i].source) ++j;
    out += out.empty() ? "" : ", ";
    for (std::size_t k = i; k < j; ++k)
      out += (k == i ? "" : k + 1 == j ? " or " : ", ") + std::string(kPresets[k].name);
    out += " (" + std::string(kPresets[i].source) + ")";
    i = j;
  }
  return out;
}

// The pressure-determining pieces of one form: P, dP/drho|_u and (dP/du|_rho)/rho. Keeping
// dP/du divided by rho lets c_s^2 = dP/drho + (P/rho) * g avoid 1/rho^2.
struct Form {
  double p, dp_drho, g;
};

// Everything the point kernel needs, copied out of the options once per batch.
struct Coefficients {
  TillotsonMaterial m;
  double inv_rho0 = 0.0;
  double inv_du = 0.0;  // 1 / (u_cv - u_iv)
  ColdExpanded cold = ColdExpanded::none;
  double eta_cut = 0.0, eta_high = 1.0, eta_low = 0.0, inv_ramp = 0.0;
  double p_floor = 0.0;
  double c2_floor = 0.0;  // (sound_speed_floor c0)^2
  double rho_guard = 0.0;
};

Coefficients coefficients(const TillotsonOptions& o) {
  Coefficients k;
  k.m = o.material;
  k.inv_rho0 = 1.0 / o.material.rho0;
  k.inv_du = 1.0 / (o.material.u_cv - o.material.u_iv);
  k.cold = o.cold_expanded;
  k.eta_cut = o.cold_eta_cut;
  k.eta_high = o.ramp_eta_high;
  k.eta_low = o.ramp_eta_low;
  k.inv_ramp = 1.0 / (o.ramp_eta_high - o.ramp_eta_low);
  k.p_floor = o.pressure_floor;
  const double c_min = o.sound_speed_floor * std::sqrt(o.material.A / o.material.rho0);
  k.c2_floor = c_min * c_min;
  k.rho_guard = std::max(o.min_density, kDensityGuardFraction * o.material.rho0);
  return k;
}

// omega = 1 + u/(u0 eta^2) enters only through r = 1/omega and s = (omega - 1)/omega^2
// = r (1 - r), both in [0, 1] and finite even when u/(u0 eta^2) overflows.
struct Omega {
  double r, s;
};
inline Omega omega_terms(const Coefficients& k, double u, double eta2) {
  const double x = u / (k.m.u0 * eta2);  // u >= 0, eta2 > 0 after the guards
  const double r = 1.0 / (1.0 + x);
  return {r, r * (1.0 - r)};
}

// P_c = [a + b/omega] rho u + A mu + B mu^2 (Melosh 1989), with
//   dP_c/drho|_u = [a + b/omega] u + 2 b u (omega - 1)/omega^2 + (A + 2 B mu)/rho0
//   dP_c/du|_rho = rho ([a + b/omega] - b (omega - 1)/omega^2)
// (d omega/drho = -2 (omega - 1)/rho, d omega/du = 1/(u0 eta^2) = (omega - 1)/u).
inline Form compressed_form(const Coefficients& k, double rho, double u, double mu, const Omega& w) {
  const double ab = k.m.a + k.m.b * w.r;
  return {ab * rho * u + k.m.A * mu + k.m.B * mu * mu,
          ab * u + 2.0 * k.m.b * u * w.s + (k.m.A + 2.0 * k.m.B * mu) * k.inv_rho0,
          ab - k.m.b * w.s};
}

// The cold_expanded option applied to P_c below rho0 (cold-expanded states and the P_c half of
// the hybrid interpolation): derivatives follow the modified pressure.
inline void apply_cold_option(const Coefficients& k, double eta, Form& f) {
  switch (k.cold) {
    case ColdExpanded::none:
      return;
    case ColdExpanded::zero_below_eta:  // miluphcuda
      if (eta < k.eta_cut) f = {0.0, 0.0, 0.0};
      return;
    case ColdExpanded::ramp:  // SWIFT: factor (eta - eta_low)/(eta_high - eta_low) in between
      if (eta >= k.eta_high) return;
      if (eta <= k.eta_low) {
        f = {0.0, 0.0, 0.0};
        return;
      }
      const double w = (eta - k.eta_low) * k.inv_ramp;
      f.dp_drho = w * f.dp_drho + f.p * k.inv_ramp * k.inv_rho0;  // d(w P)/drho, dw/drho = 1/(rho0 dEta)
      f.p *= w;
      f.g *= w;
      return;
  }
}

// P_e = a rho u + [b rho u/omega + A mu exp(-beta z)] exp(-alpha z^2), z = rho0/rho - 1 (Melosh
// 1989; Benz & Asphaug 1999 eq. for expanded states), with T = b rho u/omega, C = A mu e^{-beta z},
// E = e^{-alpha z^2}, dz/drho = -1/(rho0 eta^2):
//   dP_e/drho = a u + (dT/drho + dC/drho) E + (T + C) E 2 alpha z/(rho0 eta^2)
//   dT/drho = b u/omega + 2 b u (omega - 1)/omega^2
//   dC/drho = A e^{-beta z} (1 + beta mu/eta^2)/rho0
//   dP_e/du = rho (a + E b [1/omega - (omega - 1)/omega^2])
// When E underflows to 0 (rho -> 0) only a rho u is left; the branch keeps 0 * large out.
inline Form expanded_form(const Coefficients& k, double rho, double u, double eta, double mu, double eta2,
                          const Omega& w) {
  const double z = 1.0 / eta - 1.0;
  const double E = std::exp(-k.m.alpha * z * z);
  Form f{k.m.a * rho * u, k.m.a * u, k.m.a};
  if (E > 0.0) {
    const double eb = std::exp(-k.m.beta * z);
    const double inv_rho0_eta2 = k.inv_rho0 / eta2;
    const double T = k.m.b * rho * u * w.r;
    const double C = k.m.A * mu * eb;
    const double dT = k.m.b * u * (w.r + 2.0 * w.s);
    const double dC = k.m.A * eb * (k.inv_rho0 + k.m.beta * mu * inv_rho0_eta2);
    f.p += (T + C) * E;
    f.dp_drho += (dT + dC) * E + (T + C) * E * 2.0 * k.m.alpha * z * inv_rho0_eta2;
    f.g += E * k.m.b * (w.r - w.s);
  }
  return f;
}

struct PointResult {
  double p, c2_raw;
  Regime regime;
};

// One state. Inlined into the batch loop: no virtual call, no lookup per particle.
inline PointResult evaluate_point(const Coefficients& k, double rho_in, double u_in) {
  const double rho = std::max(rho_in, k.rho_guard);  // rho -> 0 and rho <= 0: see the header
  const double u = std::max(u_in, 0.0);              // u < 0: a cold state
  const double eta = rho * k.inv_rho0;
  const double eta2 = eta * eta;
  const double mu = eta - 1.0;
  const Omega w = omega_terms(k, u, eta2);
  PointResult out{};
  Form f;
  if (rho >= k.m.rho0) {
    out.regime = Regime::compressed;
    f = compressed_form(k, rho, u, mu, w);
  } else if (u <= k.m.u_iv) {
    out.regime = Regime::cold_expanded;
    f = compressed_form(k, rho, u, mu, w);
    apply_cold_option(k, eta, f);
  } else if (u >= k.m.u_cv) {
    out.regime = Regime::expanded;
    f = expanded_form(k, rho, u, eta, mu, eta2, w);
  } else {
    // Hybrid: P and c_s^2 interpolated linearly in u between the two forms.
    out.regime = Regime::hybrid;
    Form c = compressed_form(k, rho, u, mu, w);
    apply_cold_option(k, eta, c);
    const Form e = expanded_form(k, rho, u, eta, mu, eta2, w);
    const double we = (u - k.m.u_iv) * k.inv_du, wc = (k.m.u_cv - u) * k.inv_du;
    const double c2c = c.dp_drho + c.p / rho * c.g;
    const double c2e = e.dp_drho + e.p / rho * e.g;
    out.p = std::max(we * e.p + wc * c.p, k.p_floor);
    out.c2_raw = we * c2e + wc * c2c;
    return out;
  }
  out.p = std::max(f.p, k.p_floor);
  out.c2_raw = f.dp_drho + f.p / rho * f.g;
  return out;
}

[[noreturn]] void throw_non_finite(std::size_t i, double rho, double u) {
  throw sdk::RuntimeError(std::string(kLabel) + ": non-finite input at index " + std::to_string(i) +
                          ": density = " + sdk::format_number(rho, 17) + " kg/m^3, internal energy = " +
                          sdk::format_number(u, 17) + " J/kg");
}

// The ten constants: each optional (unset means the preset's), finite, and > 0 or >= 0.
struct Constant {
  const char* name;
  double TillotsonMaterial::*member;
  sdk::Dimension dimension;
  bool positive;  // else >= 0
  const char* doc;
};
constexpr Constant kConstants[] = {
    {"rho0", &TillotsonMaterial::rho0, sdk::dim::density, true, "Reference (zero-pressure, cold) density rho0"},
    {"A", &TillotsonMaterial::A, sdk::dim::pressure, true, "Tillotson A (bulk-modulus term A mu)"},
    {"B", &TillotsonMaterial::B, sdk::dim::pressure, false, "Tillotson B (term B mu^2)"},
    {"u0", &TillotsonMaterial::u0, sdk::dim::specific_energy, true, "Tillotson E0 (in omega = u/(u0 eta^2) + 1)"},
    {"u_iv", &TillotsonMaterial::u_iv, sdk::dim::specific_energy, false,
     "Specific energy of incipient vaporisation: below rho0, states with u <= u_iv use the compressed form"},
    {"u_cv", &TillotsonMaterial::u_cv, sdk::dim::specific_energy, true,
     "Specific energy of complete vaporisation: below rho0, states with u >= u_cv use the expanded form "
     "(u_iv < u < u_cv: interpolated); must exceed u_iv"},
    {"a", &TillotsonMaterial::a, sdk::dim::none, false, "Tillotson a"},
    {"b", &TillotsonMaterial::b, sdk::dim::none, false, "Tillotson b"},
    {"alpha", &TillotsonMaterial::alpha, sdk::dim::none, false,
     "Tillotson alpha, on the quadratic term exp(-alpha (rho0/rho - 1)^2) (Melosh 1989 convention)"},
    {"beta", &TillotsonMaterial::beta, sdk::dim::none, false,
     "Tillotson beta, on the linear term exp(-beta (rho0/rho - 1)) (Melosh 1989 convention)"},
};

const sdk::Declarations<TillotsonMaterial>& constant_declarations() {
  static const sdk::Declarations<TillotsonMaterial> d = [] {
    sdk::Declarations<TillotsonMaterial> d;
    for (const Constant& c : kConstants) {
      sdk::ParamSpec& s = d.real(c.name, c.member, c.dimension, std::string(c.doc) + "; default: the preset's");
      s.no_default().finite();
      if (c.positive) s.positive();
      else s.min(0.0);
    }
    return d;
  }();
  return d;
}

// The preset's constants, then every constant the scenario gives; without a preset all ten are
// needed, and the message lists the missing ones at once (one error, not ten).
TillotsonOptions options_from(const sdk::Parameters& p) {
  const auto& d = TillotsonEos::declarations();
  TillotsonOptions base = d.defaults();
  base.preset = d.read(p).preset;
  const std::optional<TillotsonMaterial> preset = TillotsonEos::preset(base.preset);
  if (preset) base.material = *preset;
  std::string missing;
  for (const auto& c : constant_declarations().schema().specs())
    if (!preset && !p.has(c.name)) missing += (missing.empty() ? "" : ", ") + c.name;
  if (!missing.empty())
    throw sdk::InputError(std::string(kLabel) + ": no preset chosen and these material parameters are "
                          "missing: " + missing + " (give them all, or choose a preset: " + listed_presets() + ")");
  return d.read(p, base);
}

void require(bool ok, const std::string& what, double value, const char* unit = "") {
  if (!ok)
    throw sdk::InputError(std::string(kLabel) + ": " + what + ", got " + sdk::format_number(value) +
                          (*unit ? std::string(" ") + unit : std::string()));
}

}  // namespace

const char* to_string(Regime r) {
  switch (r) {
    case Regime::compressed: return "compressed";
    case Regime::cold_expanded: return "cold-expanded";
    case Regime::hybrid: return "hybrid";
    case Regime::expanded: return "expanded";
  }
  return "?";
}

std::span<const TillotsonPreset> TillotsonEos::presets() { return kPresets; }

const std::vector<std::string>& TillotsonEos::preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& p : kPresets) n.emplace_back(p.name);
    return n;
  }();
  return names;
}

std::optional<TillotsonMaterial> TillotsonEos::preset(std::string_view preset_name) {
  for (const auto& p : kPresets)
    if (p.name == preset_name) return p.material;
  return std::nullopt;
}

const sdk::Declarations<TillotsonOptions>& TillotsonEos::declarations() {
  static const sdk::Declarations<TillotsonOptions> d = [] {
    using O = TillotsonOptions;
    namespace dim = sdk::dim;
    sdk::Declarations<O> d;
    std::vector<std::string> presets{"none"};
    for (const auto& n : preset_names()) presets.push_back(n);
    d.choice("preset", &O::preset, presets,
             "Material constants: " + described_presets() +
                 "; none: give all ten constants. Any constant given overrides the preset's");
    d.include(&O::material, constant_declarations());
    d.choice("cold_expanded", &O::cold_expanded,
             {{"none", ColdExpanded::none}, {"zero-below-eta", ColdExpanded::zero_below_eta}, {"ramp", ColdExpanded::ramp}},
             "Cold expanded states (rho < rho0; the compressed form, also in the hybrid "
             "interpolation): none = plain Tillotson, tension down to pressure_floor (Spheral, the "
             "seed's study); zero-below-eta = P_c = 0 below eta = cold_eta_cut (miluphcuda); ramp = "
             "P_c falls linearly to 0 from ramp_eta_high to ramp_eta_low (SWIFT)");
    d.real("cold_eta_cut", &O::cold_eta_cut, dim::none,
           "eta = rho/rho0 below which P_c = 0; used only with cold_expanded: zero-below-eta")
        .min(0.0, true)
        .max(1.0);
    d.real("ramp_eta_high", &O::ramp_eta_high, dim::none,
           "eta at and above which the cold-expanded pressure is unchanged; used only with "
           "cold_expanded: ramp")
        .min(0.0, true)
        .max(1.0);
    d.real("ramp_eta_low", &O::ramp_eta_low, dim::none,
           "eta at and below which the cold-expanded pressure is 0 (must be below ramp_eta_high); "
           "used only with cold_expanded: ramp")
        .min(0.0)
        .max(1.0, true);
    d.real("pressure_floor", &O::pressure_floor, dim::pressure,
           "P = max(P, pressure_floor). 0: no tension, as in the seed's study; a negative value "
           "allows tension down to it; -.inf: plain Tillotson, any tension")
        .max(0.0);
    d.real("sound_speed_floor", &O::sound_speed_floor, dim::none,
           "c_s >= sound_speed_floor * c0, c0 = sqrt(A/rho0): keeps c_s real where the analytic "
           "c_s^2 = dP/drho + P/rho^2 dP/du is small or negative (cold expanded states)")
        .min(0.0, true)
        .max(1.0);
    d.real("min_density", &O::min_density, dim::density,
           "States below this density are evaluated at it (0: off; below 1e-20 rho0 the EOS always "
           "evaluates at 1e-20 rho0, which keeps every term finite as rho -> 0)")
        .min(0.0)
        .finite();
    d.only_with("cold_eta_cut", "cold_expanded", {"zero-below-eta"});
    d.only_with("ramp_eta_high", "cold_expanded", {"ramp"});
    d.only_with("ramp_eta_low", "cold_expanded", {"ramp"});
    return d;
  }();
  return d;
}

TillotsonEos::TillotsonEos(const sdk::Parameters& parameters) : TillotsonEos(options_from(parameters)) {}

TillotsonEos::TillotsonEos(const TillotsonOptions& options) : options_(options) {
  // The loader enforces each declared range; these checks relate two constants.
  const TillotsonMaterial& m = options_.material;
  require(m.u_cv > m.u_iv, "u_cv must be above u_iv = " + sdk::format_number(m.u_iv) + " J/kg", m.u_cv, "J/kg");
  const TillotsonOptions& o = options_;
  require(o.ramp_eta_low < o.ramp_eta_high, "ramp_eta_low must be below ramp_eta_high = " + sdk::format_number(o.ramp_eta_high),
          o.ramp_eta_low);
}

double TillotsonEos::reference_sound_speed() const {
  return std::sqrt(options_.material.A / options_.material.rho0);
}

double TillotsonEos::density_guard() const {
  return std::max(options_.min_density, kDensityGuardFraction * options_.material.rho0);
}

void TillotsonEos::evaluate(std::span<const double> density, std::span<const double> internal_energy,
                            std::span<double> pressure, std::span<double> sound_speed) const {
  const std::size_t n = density.size();
  sdk::check_batch_sizes(kLabel, density, internal_energy, pressure, sound_speed);
  const Coefficients k = coefficients(options_);
  const double* __restrict rho = density.data();
  const double* __restrict u = internal_energy.data();
  double* __restrict p = pressure.data();
  double* __restrict c = sound_speed.data();
  bool all_finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    all_finite &= std::isfinite(rho[i]);  // not &&: no branch, so the loop vectorises
    all_finite &= std::isfinite(u[i]);
    const PointResult r = evaluate_point(k, rho[i], u[i]);
    p[i] = r.p;
    c[i] = std::sqrt(std::max(r.c2_raw, k.c2_floor));
  }
  if (all_finite) return;
  for (std::size_t i = 0; i < n; ++i)  // only on failure: name the first bad state
    if (!std::isfinite(rho[i]) || !std::isfinite(u[i])) throw_non_finite(i, rho[i], u[i]);
}

TillotsonState TillotsonEos::state(double density, double internal_energy) const {
  if (!std::isfinite(density) || !std::isfinite(internal_energy)) throw_non_finite(0, density, internal_energy);
  const Coefficients k = coefficients(options_);
  const PointResult r = evaluate_point(k, density, internal_energy);
  return {r.p, std::sqrt(std::max(r.c2_raw, k.c2_floor)), r.c2_raw, r.regime};
}

std::string TillotsonEos::regime(double density, double internal_energy) const {
  return to_string(state(density, internal_energy).regime);
}

std::string TillotsonEos::approximations() const {
  const TillotsonOptions& o = options_;
  std::string text = "preset " + o.preset + ", rho0 = " + sdk::format_number(o.material.rho0) + " kg/m^3; cold expanded: ";
  switch (o.cold_expanded) {
    case ColdExpanded::none: text += "plain Tillotson"; break;
    case ColdExpanded::zero_below_eta: text += "P_c = 0 below eta = " + sdk::format_number(o.cold_eta_cut); break;
    case ColdExpanded::ramp:
      text += "P_c ramped to 0 from eta = " + sdk::format_number(o.ramp_eta_high) + " to " + sdk::format_number(o.ramp_eta_low);
      break;
  }
  text += "; pressure floor " + sdk::format_number(o.pressure_floor) + " Pa";
  if (o.pressure_floor == 0.0) text += " (no tension)";
  text += "; c_s >= " + sdk::format_number(o.sound_speed_floor) + " c0 = " +
          sdk::format_number(o.sound_speed_floor * reference_sound_speed()) + " m/s";
  if (o.min_density > 0.0) text += "; states below " + sdk::format_number(o.min_density) + " kg/m^3 evaluated there";
  return text;
}

}  // namespace ejecta::plugins::eos_tillotson
