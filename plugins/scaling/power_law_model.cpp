#include "power_law_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::plugins::scaling {
namespace {

constexpr const char* kLabel = "scaling.power-law";

// Benz & Asphaug (1999, Icarus 142, 5-20) Table III, gravity-regime term B rho R^b (cgs), with
// the density of their Table II basalt (2700 kg/m^3; plugins/eos-tillotson/tillotson_eos.cpp).
// These rows agree with two public codes (OpenSPH's evalBenzAsphaugScalingLaw: 5 km/s
// B = 0.5, b = 1.36; MarsDiskSimulation's qstar.py: 3 km/s B = 0.3, 5 km/s B = 0.5, b = 1.36).
// Their ice rows are left out: two recollections of the table disagree about which velocity
// each belongs to, and no copy of it was at hand to decide.
constexpr BenzAsphaugRow kBasalt3{0.3, 1.36, 2.7};
constexpr BenzAsphaugRow kBasalt5{0.5, 1.36, 2.7};

// The seed author's power law, in SI as the author's public helper code gives it
// (nmovshov/nutils, mFiles/psci_helpers/Q_star_D.m and pyFiles/psci_helpers.py, methods
// MKN14_ice and MKN14_basalt: "power law derived from our 2014 Spheral++ simulations together
// with Benz & Asphaug 1999 data"): by that description the seed's main-text eq. 2, which is not
// in the supporting information we have. The Python version accepts target radii of
// 100-1000 km only: the range of the fit.
constexpr double kMovshovitzIceB = 0.05, kMovshovitzIceb = 1.1876;        // [J/kg], -
constexpr double kMovshovitzBasaltB = 1.48, kMovshovitzBasaltb = 0.9893;  // [J/kg], -

// "movshovitz-ice, movshovitz-basalt, ...": the presets' names, for messages.
std::string preset_names() {
  std::string s;
  for (const PowerLawPreset& p : PowerLawModel::presets()) s += (s.empty() ? "" : ", ") + std::string(p.name);
  return s;
}

// m' = alpha m of the seed's B1-B3 (via l and alpha): the impactor's mass in the volume that
// intercepts the target.
inline double interacting_mass(double R, double m, double r, double theta) {
  const double l = (R + r) * (1.0 - std::sin(theta));                                      // B1
  const double alpha = l < 2.0 * r ? (3.0 * r * l * l - l * l * l) / (4.0 * r * r * r) : 1.0;  // B2
  return alpha * m;                                                                        // B3
}

struct Kernel {
  double B, b;
  SpecificEnergy energy;
  struct Out {
    double q_target, q_r, q, q_d_star, m_tr;
    std::uint8_t regime;
  };
  Out operator()(double M, double R, double m, double r, double v, double theta) const {
    Out o{};
    const double total = M + m;
    o.q_target = 0.5 * m * v * v / M;
    o.q_r = 0.5 * M * m * v * v / (total * total);  // mu v^2 / (2 (M + m)), mu = M m / (M + m)
    switch (energy) {
      case SpecificEnergy::target: o.q = o.q_target; break;
      case SpecificEnergy::reduced: o.q = o.q_r; break;
      // m' v^2 / (2 M): the sine only for this choice.
      case SpecificEnergy::interacting: o.q = 0.5 * interacting_mass(R, m, r, theta) * v * v / M; break;
    }
    o.q_d_star = B * std::pow(R, b);  // R in metres: (R / 1 m)^b
    const double ratio = o.q / o.q_d_star;
    o.m_tr = M * std::max(0.0, 1.0 - 0.5 * ratio);
    o.regime = ratio < 1.0 ? PowerLawModel::sub_catastrophic
                           : (ratio < 2.0 ? PowerLawModel::catastrophic : PowerLawModel::dispersed);
    return o;
  }
};

// As the scenario gives them: B and b unset mean the preset's.
struct PowerLawParameters {
  std::string preset = "none";
  std::optional<double> B, b;
  SpecificEnergy energy = SpecificEnergy::target;
};

const sdk::Declarations<PowerLawParameters>& declarations() {
  static const sdk::Declarations<PowerLawParameters> d = [] {
    std::vector<std::string> choices{"none"};
    std::string listed;
    for (const PowerLawPreset& p : PowerLawModel::presets()) {
      choices.emplace_back(p.name);
      listed += (listed.empty() ? "" : "; ") + std::string(p.name) + " (B = " + sdk::format_number(p.B) +
                " J/kg, b = " + sdk::format_number(p.b) + ": " + std::string(p.source) + ")";
    }
    using P = PowerLawParameters;
    sdk::Declarations<P> d;
    d.choice("preset", &P::preset, choices,
             "B and b of a published Q*_D = B (R / 1 m)^b, B in SI: " + listed +
                 ". The ba99 rows are the gravity-regime term Q_D = B rho R^b (cgs) of Benz & Asphaug (1999, "
                 "Icarus 142, 5-20), B_SI = 1e-4 B_cgs rho_cgs 100^b. none: give B and b. B or b given "
                 "override the preset's");
    d.real("B", &P::B, sdk::dim::specific_energy,
           "Q*_D of a 1 m target, in Q*_D = B (R / 1 m)^b; required without a preset, else default: "
           "the preset's")
        .positive()
        .finite();
    d.real("b", &P::b, sdk::dim::none,
           "The exponent b of Q*_D = B (R / 1 m)^b; required without a preset, else default: the preset's")
        .finite();
    d.choice("energy", &P::energy,
             {{"target", SpecificEnergy::target}, {"reduced", SpecificEnergy::reduced}, {"interacting", SpecificEnergy::interacting}},
             "The specific impact energy Q compared with Q*_D: target = m v^2 / (2 M), the kinetic "
             "energy per target mass (Benz & Asphaug's definition); reduced = Q_R = mu v^2 / (2 (M + m)) "
             "with mu = M m / (M + m) (LS12's), = target x (M / (M + m))^2; interacting = m' v^2 / (2 M) "
             "with m' = alpha m the impactor mass that intercepts the target (seed B1-B3: l = (R + r)(1 - "
             "sin theta), alpha = (3 r l^2 - l^3) / (4 r^3) for l < 2 r, else 1), as in the seed author's "
             "collision_outcome.m; = target x alpha, and the only choice that uses r and the angle");
    return d;
  }();
  return d;
}

// The preset's B and b, overridden by any given; without a preset both are needed (one message
// naming what is missing).
PowerLawOptions options_from(const sdk::Parameters& p) {
  const PowerLawParameters given = declarations().read(p);
  const std::optional<PowerLawPreset> preset = PowerLawModel::preset(given.preset);
  if (!preset && !(given.B && given.b)) {
    const char* missing = !given.B && !given.b ? "B and b" : (!given.B ? "B" : "b");
    throw sdk::InputError(std::string(kLabel) + ": no preset chosen and " + missing +
                          " missing (give B [J/kg] and b of Q*_D = B (R / 1 m)^b, or choose a preset: " +
                          preset_names() + ")");
  }
  PowerLawOptions o;
  o.B = given.B ? *given.B : preset->B;
  o.b = given.b ? *given.b : preset->b;
  o.energy = given.energy;
  return o;
}

}  // namespace

double BenzAsphaugRow::B_si() const { return 1e-4 * B_cgs * rho_cgs * std::pow(100.0, b); }

std::span<const PowerLawPreset> PowerLawModel::presets() {
  // Built on first use: B_si() calls std::pow, which is not constexpr.
  static const PowerLawPreset table[] = {
      {"movshovitz-ice", kMovshovitzIceB, kMovshovitzIceb,
       "the seed author's fit to the 2014 SPH runs with Benz & Asphaug 1999 data (nmovshov/nutils Q_star_D, "
       "MKN14_ice), for 100-1000 km ice targets"},
      {"movshovitz-basalt", kMovshovitzBasaltB, kMovshovitzBasaltb,
       "the same fit for basalt (nutils MKN14_basalt), for 100-1000 km targets"},
      {"ba99-basalt-3kms", kBasalt3.B_si(), kBasalt3.b,
       "Benz & Asphaug 1999 Table III, basalt at 3 km/s: B_cgs = 0.3, rho = 2.7 g/cm^3"},
      {"ba99-basalt-5kms", kBasalt5.B_si(), kBasalt5.b,
       "Benz & Asphaug 1999 Table III, basalt at 5 km/s: B_cgs = 0.5, rho = 2.7 g/cm^3"},
  };
  return table;
}

std::optional<PowerLawPreset> PowerLawModel::preset(std::string_view preset_name) {
  for (const PowerLawPreset& p : presets())
    if (p.name == preset_name) return p;
  return std::nullopt;
}

sdk::ParameterSchema PowerLawModel::schema() { return declarations().schema(); }

PowerLawModel::PowerLawModel(const sdk::Parameters& parameters) : PowerLawModel(options_from(parameters)) {}

PowerLawModel::PowerLawModel(const PowerLawOptions& options) : options_(options) {}

std::vector<std::string> PowerLawModel::regimes() const { return {"sub-catastrophic", "catastrophic", "dispersed"}; }

double PowerLawModel::q_d_star(double target_radius) const { return options_.B * std::pow(target_radius, options_.b); }

void PowerLawModel::evaluate(const sdk::CollisionBatch& in, const sdk::OutcomeBatch& out) const {
  const Kernel k{options_.B, options_.b, options_.energy};
  sdk::evaluate_each(kLabel, in, out, [&k](double M, double R, double m, double r, double v, double theta) {
    const Kernel::Out o = k(M, R, m, r, v, theta);
    return sdk::CollisionOutcome{o.m_tr, o.q, o.q_d_star, o.regime};
  });
}

std::vector<sdk::NamedValue> PowerLawModel::details(const sdk::Collision& c) const {
  evaluate_one(c);  // the same input checks as evaluate()
  const Kernel k{options_.B, options_.b, options_.energy};
  const Kernel::Out o = k(c.target_mass, c.target_radius, c.impactor_mass, c.impactor_radius, c.speed, c.angle);
  const double m_prime = interacting_mass(c.target_radius, c.impactor_mass, c.impactor_radius, c.angle);
  namespace dim = sdk::dim;
  return {{"q_d_star", o.q_d_star, dim::specific_energy},
          {"q", o.q, dim::specific_energy},
          {"q_target", o.q_target, dim::specific_energy},
          {"q_r", o.q_r, dim::specific_energy},
          {"mu", c.target_mass * c.impactor_mass / (c.target_mass + c.impactor_mass), dim::mass},
          {"m_prime", m_prime, dim::mass},
          {"q_interacting", 0.5 * m_prime * c.speed * c.speed / c.target_mass, dim::specific_energy}};
}

}  // namespace ejecta::plugins::scaling
