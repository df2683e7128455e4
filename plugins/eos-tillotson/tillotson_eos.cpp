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

ColdExpanded parse_cold(const std::string& word) {
  if (word == "none") return ColdExpanded::none;
  if (word == "zero-below-eta") return ColdExpanded::zero_below_eta;
  if (word == "ramp") return ColdExpanded::ramp;
  throw sdk::InputError(std::string(kLabel) + ": unknown cold_expanded '" + word +
                        "' (known: none, zero-below-eta, ramp)");
}

struct MaterialField {
  const char* name;
  double TillotsonMaterial::*member;
};
constexpr MaterialField kMaterialFields[] = {
    {"rho0", &TillotsonMaterial::rho0}, {"A", &TillotsonMaterial::A},       {"B", &TillotsonMaterial::B},
    {"u0", &TillotsonMaterial::u0},     {"u_iv", &TillotsonMaterial::u_iv}, {"u_cv", &TillotsonMaterial::u_cv},
    {"a", &TillotsonMaterial::a},       {"b", &TillotsonMaterial::b},       {"alpha", &TillotsonMaterial::alpha},
    {"beta", &TillotsonMaterial::beta}};

TillotsonOptions options_from(const sdk::Parameters& p) {
  TillotsonOptions o;
  o.preset = p.string("preset");
  const std::optional<TillotsonMaterial> base = TillotsonEos::preset(o.preset);
  if (!base && o.preset != "none")
    throw sdk::InputError(std::string(kLabel) + ": unknown preset '" + o.preset + "'");
  if (base) o.material = *base;
  std::string missing;
  for (const auto& f : kMaterialFields) {
    if (p.has(f.name)) o.material.*f.member = p.real(f.name);
    else if (!base) missing += std::string(missing.empty() ? "" : ", ") + f.name;
  }
  if (!missing.empty())
    throw sdk::InputError(std::string(kLabel) + ": no preset chosen and these material parameters are "
                          "missing: " + missing + " (give them all, or choose a preset: ice, basalt, "
                          "pure-ice-spheral, basalt-spheral, ice-melosh)");
  o.cold_expanded = parse_cold(p.string("cold_expanded"));
  o.cold_eta_cut = p.real("cold_eta_cut");
  o.ramp_eta_high = p.real("ramp_eta_high");
  o.ramp_eta_low = p.real("ramp_eta_low");
  o.pressure_floor = p.real("pressure_floor");
  o.sound_speed_floor = p.real("sound_speed_floor");
  o.min_density = p.real("min_density");
  return o;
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

const std::vector<std::string>& TillotsonEos::preset_names() {
  static const std::vector<std::string> names{"ice", "basalt", "pure-ice-spheral", "basalt-spheral",
                                              "ice-melosh"};
  return names;
}

std::optional<TillotsonMaterial> TillotsonEos::preset(std::string_view preset_name) {
  if (preset_name == "ice") return kIce;
  if (preset_name == "basalt") return kBasalt;
  if (preset_name == "pure-ice-spheral") {  // Spheral's "pure ice": B = 1.33e10 Pa
    TillotsonMaterial m = kIce;
    m.B = 1.33e10;
    return m;
  }
  if (preset_name == "basalt-spheral") {  // Spheral's basalt since 2022: rho0 = 2900 kg/m^3
    TillotsonMaterial m = kBasalt;
    m.rho0 = 2900.0;
    return m;
  }
  if (preset_name == "ice-melosh") {  // Melosh (1989) ice: rho0 = 1293, A = 1.07e10, B = 6.5e10
    TillotsonMaterial m = kIce;
    m.rho0 = 1293.0;
    m.A = 1.07e10;
    m.B = 6.5e10;
    return m;
  }
  return std::nullopt;
}

sdk::ParameterSchema TillotsonEos::schema() {
  sdk::ParameterSchema s;
  std::vector<std::string> presets{"none"};
  for (const auto& n : preset_names()) presets.push_back(n);
  s.choice("preset", presets,
           "Material constants: ice or basalt (Benz & Asphaug 1999 Table II), pure-ice-spheral "
           "(ice with B = 1.33e10 Pa), basalt-spheral (basalt with rho0 = 2900 kg/m^3), ice-melosh "
           "(Melosh 1989: rho0 = 1293, A = 1.07e10, B = 6.5e10); none: give all ten constants. Any "
           "constant given overrides the preset's")
      .def(std::string("none"));
  s.real("rho0", sdk::dim::density, "Reference (zero-pressure, cold) density rho0; default: the preset's").positive();
  s.real("A", sdk::dim::pressure, "Tillotson A (bulk-modulus term A mu); default: the preset's").positive();
  s.real("B", sdk::dim::pressure, "Tillotson B (term B mu^2); default: the preset's").min(0.0);
  s.real("u0", sdk::dim::specific_energy, "Tillotson E0 (in omega = u/(u0 eta^2) + 1); default: the preset's").positive();
  s.real("u_iv", sdk::dim::specific_energy,
         "Specific energy of incipient vaporisation: below rho0, states with u <= u_iv use the "
         "compressed form; default: the preset's")
      .min(0.0);
  s.real("u_cv", sdk::dim::specific_energy,
         "Specific energy of complete vaporisation: below rho0, states with u >= u_cv use the "
         "expanded form (u_iv < u < u_cv: interpolated); must exceed u_iv; default: the preset's")
      .positive();
  s.real("a", sdk::dim::none, "Tillotson a; default: the preset's").min(0.0);
  s.real("b", sdk::dim::none, "Tillotson b; default: the preset's").min(0.0);
  s.real("alpha", sdk::dim::none,
         "Tillotson alpha, on the quadratic term exp(-alpha (rho0/rho - 1)^2) (Melosh 1989 "
         "convention); default: the preset's")
      .min(0.0);
  s.real("beta", sdk::dim::none,
         "Tillotson beta, on the linear term exp(-beta (rho0/rho - 1)) (Melosh 1989 convention); "
         "default: the preset's")
      .min(0.0);
  s.choice("cold_expanded", {"none", "zero-below-eta", "ramp"},
           "Cold expanded states (rho < rho0; the compressed form, also in the hybrid "
           "interpolation): none = plain Tillotson, tension down to pressure_floor (Spheral, the "
           "seed's study); zero-below-eta = P_c = 0 below eta = cold_eta_cut (miluphcuda); ramp = "
           "P_c falls linearly to 0 from ramp_eta_high to ramp_eta_low (SWIFT)")
      .def(std::string("none"));
  s.real("cold_eta_cut", sdk::dim::none,
         "eta = rho/rho0 below which P_c = 0; used only with cold_expanded: zero-below-eta")
      .def(0.9)
      .min(0.0, true)
      .max(1.0);
  s.real("ramp_eta_high", sdk::dim::none,
         "eta at and above which the cold-expanded pressure is unchanged; used only with "
         "cold_expanded: ramp")
      .def(0.925)
      .min(0.0, true)
      .max(1.0);
  s.real("ramp_eta_low", sdk::dim::none,
         "eta at and below which the cold-expanded pressure is 0 (must be below ramp_eta_high); "
         "used only with cold_expanded: ramp")
      .def(0.875)
      .min(0.0)
      .max(1.0, true);
  s.real("pressure_floor", sdk::dim::pressure,
         "P = max(P, pressure_floor). 0: no tension, as in the seed's study; a negative value "
         "allows tension down to it; -.inf: plain Tillotson, any tension")
      .def(0.0)
      .max(0.0);
  s.real("sound_speed_floor", sdk::dim::none,
         "c_s >= sound_speed_floor * c0, c0 = sqrt(A/rho0): keeps c_s real where the analytic "
         "c_s^2 = dP/drho + P/rho^2 dP/du is small or negative (cold expanded states)")
      .def(0.01)
      .min(0.0, true)
      .max(1.0);
  s.real("min_density", sdk::dim::density,
         "States below this density are evaluated at it (0: off; below 1e-20 rho0 the EOS always "
         "evaluates at 1e-20 rho0, which keeps every term finite as rho -> 0)")
      .def(0.0)
      .min(0.0);
  return s;
}

TillotsonEos::TillotsonEos(const sdk::Parameters& parameters) : TillotsonEos(options_from(parameters)) {}

TillotsonEos::TillotsonEos(const TillotsonOptions& options) : options_(options) {
  // The scenario loader checks single ranges; these are the cross-checks, and the same refusals
  // for a component built directly (tests, other front ends).
  const TillotsonMaterial& m = options_.material;
  auto finite = [](double v) { return std::isfinite(v); };
  require(finite(m.rho0) && m.rho0 > 0.0, "rho0 must be a finite density > 0", m.rho0, "kg/m^3");
  require(finite(m.A) && m.A > 0.0, "A must be a finite pressure > 0", m.A, "Pa");
  require(finite(m.B) && m.B >= 0.0, "B must be a finite pressure >= 0", m.B, "Pa");
  require(finite(m.u0) && m.u0 > 0.0, "u0 must be a finite specific energy > 0", m.u0, "J/kg");
  require(finite(m.u_iv) && m.u_iv >= 0.0, "u_iv must be a finite specific energy >= 0", m.u_iv, "J/kg");
  require(finite(m.u_cv) && m.u_cv > m.u_iv,
          "u_cv must be finite and above u_iv = " + sdk::format_number(m.u_iv) + " J/kg", m.u_cv, "J/kg");
  require(finite(m.a) && m.a >= 0.0, "a must be finite and >= 0", m.a);
  require(finite(m.b) && m.b >= 0.0, "b must be finite and >= 0", m.b);
  require(finite(m.alpha) && m.alpha >= 0.0, "alpha must be finite and >= 0", m.alpha);
  require(finite(m.beta) && m.beta >= 0.0, "beta must be finite and >= 0", m.beta);
  const TillotsonOptions& o = options_;
  require(finite(o.cold_eta_cut) && o.cold_eta_cut > 0.0 && o.cold_eta_cut <= 1.0,
          "cold_eta_cut must be in (0, 1]", o.cold_eta_cut);
  require(finite(o.ramp_eta_high) && o.ramp_eta_high > 0.0 && o.ramp_eta_high <= 1.0,
          "ramp_eta_high must be in (0, 1]", o.ramp_eta_high);
  require(finite(o.ramp_eta_low) && o.ramp_eta_low >= 0.0 && o.ramp_eta_low < o.ramp_eta_high,
          "ramp_eta_low must be >= 0 and below ramp_eta_high = " + sdk::format_number(o.ramp_eta_high),
          o.ramp_eta_low);
  require(!std::isnan(o.pressure_floor) && o.pressure_floor <= 0.0,
          "pressure_floor must be <= 0 (0: no tension; -.inf: none)", o.pressure_floor, "Pa");
  require(finite(o.sound_speed_floor) && o.sound_speed_floor > 0.0 && o.sound_speed_floor <= 1.0,
          "sound_speed_floor must be in (0, 1] (a fraction of c0 = sqrt(A/rho0))", o.sound_speed_floor);
  require(finite(o.min_density) && o.min_density >= 0.0, "min_density must be a finite density >= 0",
          o.min_density, "kg/m^3");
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
