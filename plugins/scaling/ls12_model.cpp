#include "ls12_model.hpp"

#include <cmath>
#include <cstddef>
#include <string>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::plugins::scaling {
namespace {

constexpr const char* kLabel = "scaling.ls12";
using sdk::constants::G;
using sdk::constants::pi;

// The options folded into the constants the kernel needs, once per batch.
struct Coefficients {
  double k_rc1;         // R_c1^3 = k_rc1 (M + m)                    (B6)
  double k_q1;          // Q*_RD,gamma=1 = k_q1 R_c1^2                (B7)
  double gamma_exp;     // 2 / (3 mu_bar) - 1                         (B10)
  double oblique_exp;   // 2 - 3 mu_bar / 2                           (B11)
  double sc_target;     // Q_sc = 2 Q*_RD' (1 - (sc_target M + sc_impactor m) / (M + m))  (B14)
  double sc_impactor;
  double eta;           // B16
  double b16_prefactor; // 0.1 / 1.8^eta                              (B16)
};

Coefficients coefficients(const Ls12Options& o) {
  Coefficients k{};
  k.k_rc1 = 3.0 / (4.0 * pi * o.rho1);
  k.k_q1 = o.c_star * (4.0 * pi / 5.0) * o.rho1 * G;
  k.gamma_exp = 2.0 / (3.0 * o.mu_bar) - 1.0;
  k.oblique_exp = 2.0 - 1.5 * o.mu_bar;
  k.sc_target = 0.1;
  k.sc_impactor = o.onset == SuperCatastrophicOnset::ls12 ? 0.1 : 0.0;
  k.eta = o.eta;
  k.b16_prefactor = 0.1 / std::pow(1.8, o.eta);
  return k;
}

// B1-B17 for one collision. The maths library's calls are not vectorised, so the costly ones
// (pow) sit behind the branches that need them; unused terms are dropped after inlining.
inline Ls12Terms kernel(const Coefficients& k, double M, double R, double m, double r, double v, double theta) {
  Ls12Terms t{};
  const double sin_theta = std::sin(theta);
  const double total = M + m;
  t.l = (R + r) * (1.0 - sin_theta);                                                      // B1
  t.alpha = t.l < 2.0 * r ? (3.0 * r * t.l * t.l - t.l * t.l * t.l) / (4.0 * r * r * r) : 1.0;  // B2
  t.m_prime = t.alpha * m;                                                                // B3
  t.v_esc_prime = std::sqrt(2.0 * G * (M + t.m_prime) / (R + r));                         // B4
  t.r_c1 = std::cbrt(k.k_rc1 * total);                                                    // B6
  t.q_rd_gamma1 = k.k_q1 * t.r_c1 * t.r_c1;                                               // B7
  t.mu = M * m / total;                                                                   // B8
  t.mu_prime = M * t.m_prime / (M + t.m_prime);                                           // B9
  const double gamma = m / M;
  t.q_rd = t.q_rd_gamma1 * std::pow(0.25 * (gamma + 1.0) * (gamma + 1.0) / gamma, k.gamma_exp);  // B10
  // B11; most impactors meet the target whole (alpha = 1, mu' = mu), where the factor is 1
  // exactly: skipping the pow there halves the model's cost in a bombardment.
  t.q_rd_prime = t.alpha == 1.0 ? t.q_rd : t.q_rd * std::pow(t.mu / t.mu_prime, k.oblique_exp);
  // B12 with 1 - M/(M+m) written m/(M+m): the same number, without the cancellation for m << M.
  t.q_e = 2.0 * t.q_rd_prime * (m / total);                                               // B12
  t.v_e = std::sqrt(2.0 * t.q_e * total / t.mu);                                          // B13
  t.q_sc = 2.0 * t.q_rd_prime * (1.0 - (k.sc_target * M + k.sc_impactor * m) / total);   // B14
  t.v_sc = std::sqrt(2.0 * t.q_sc * total / t.mu);                                        // B15
  t.q_r = t.mu * v * v / (2.0 * total);                                                   // Q_R of B16
  t.grazing = sin_theta > R / (R + r);
  const double ratio = t.q_r / t.q_rd_prime;
  if (v < t.v_esc_prime) {
    t.regime = Ls12Model::perfect_merging;
    t.m_tr = total;
  } else if (t.grazing && v < t.v_e) {
    t.regime = Ls12Model::hit_and_run;
    t.m_tr = M;
  } else if (v > t.v_sc) {
    t.regime = Ls12Model::super_catastrophic;
    t.m_tr = total * k.b16_prefactor * std::pow(ratio, k.eta);  // B16 (pow only where it is used)
  } else {
    t.regime = Ls12Model::disruption;
    t.m_tr = total * (1.0 - 0.5 * ratio);  // B17
  }
  return t;
}

// What `preset` chooses: all the constants at once; the constants given beside it then override
// its values (the declarations are read in order).
struct Ls12Parameters {
  Ls12Options constants;  // the seed's
};

const sdk::Declarations<Ls12Parameters>& declarations() {
  static const sdk::Declarations<Ls12Parameters> d = [] {
    Ls12Options ls12;  // the LS12 paper's (and collresolve's)
    ls12.mu_bar = 0.36;
    ls12.onset = SuperCatastrophicOnset::ls12;
    sdk::Declarations<Ls12Parameters> d;
    d.choice("preset", &Ls12Parameters::constants, {{"seed", Ls12Options{}}, {"ls12", ls12}},
             "The constants: seed = the seed's Appendix B (c* = 1.9, mu_bar = 0.35, rho1 = 1000 kg/m^3, "
             "eta = -1.5, super-catastrophic onset at M_tr = 0.1 M); ls12 = the LS12 paper's (mu_bar = "
             "0.36, as also in collresolve, and the onset at M_tr = 0.1 (M + m)). Any constant given "
             "overrides the preset's");
    using O = Ls12Options;
    sdk::Declarations<O> c;  // each unset: the preset's
    c.real("c_star", &O::c_star, sdk::dim::none,
           "c* of Q*_RD,gamma=1 = c* (4 pi / 5) rho1 G R_c1^2 (B7); default: the preset's (1.9)")
        .no_default()
        .positive()
        .finite();
    c.real("mu_bar", &O::mu_bar, sdk::dim::none,
           "The velocity exponent mu_bar of B10 and B11 (LS12: 1/3 = energy scaling, 2/3 = momentum "
           "scaling); default: the preset's (seed 0.35, ls12 0.36)")
        .no_default()
        .positive()
        .max(1.0);
    c.real("rho1", &O::rho1, sdk::dim::density,
           "The reference density of R_c1, the radius of the combined mass (B5, B6); default: the "
           "preset's (1000 kg/m^3)")
        .no_default()
        .positive()
        .finite();
    c.real("eta", &O::eta, sdk::dim::none,
           "The exponent of the super-catastrophic power law M_tr = (M + m) (0.1 / 1.8^eta) "
           "(Q_R / Q*_RD')^eta (B16); default: the preset's (-1.5)")
        .no_default()
        .max(0.0, true)
        .finite();
    c.choice("super_catastrophic_onset", &O::onset,
             {{"seed", SuperCatastrophicOnset::seed}, {"ls12", SuperCatastrophicOnset::ls12}},
             "Where the super-catastrophic regime starts (B14, B15): seed = where the linear law gives "
             "M_tr = 0.1 M (the target mass, the seed's B14; M_tr jumps at V_sc from 0.1 M to "
             "0.1 (M + m) ((2 - 0.2 M/(M+m))/1.8)^eta); ls12 = where it gives 0.1 (M + m) (the LS12 "
             "paper; M_tr continuous at V_sc); default: the preset's")
        .no_default();
    d.include(&Ls12Parameters::constants, c);
    return d;
  }();
  return d;
}

}  // namespace

sdk::ParameterSchema Ls12Model::schema() { return declarations().schema(); }

Ls12Model::Ls12Model(const sdk::Parameters& parameters) : Ls12Model(declarations().read(parameters).constants) {}

Ls12Model::Ls12Model(const Ls12Options& options) : options_(options) {}

std::vector<std::string> Ls12Model::regimes() const {
  return {"perfect-merging", "hit-and-run", "disruption", "super-catastrophic"};
}

void Ls12Model::evaluate(const sdk::CollisionBatch& in, const sdk::OutcomeBatch& out) const {
  const Coefficients k = coefficients(options_);
  sdk::evaluate_each(kLabel, in, out, [&k](double M, double R, double m, double r, double v, double theta) {
    const Ls12Terms t = kernel(k, M, R, m, r, v, theta);
    return sdk::CollisionOutcome{t.m_tr, t.q_r, t.q_rd_prime, t.regime};
  });
}

Ls12Terms Ls12Model::terms(const sdk::Collision& c) const {
  return kernel(coefficients(options_), c.target_mass, c.target_radius, c.impactor_mass, c.impactor_radius,
                c.speed, c.angle);
}

std::vector<sdk::NamedValue> Ls12Model::details(const sdk::Collision& c) const {
  evaluate_one(c);  // the same input checks as evaluate()
  const Ls12Terms t = terms(c);
  namespace dim = sdk::dim;
  return {{"l", t.l, dim::length},
          {"alpha", t.alpha, dim::none},
          {"m_prime", t.m_prime, dim::mass},
          {"v_esc_prime", t.v_esc_prime, dim::speed},
          {"r_c1", t.r_c1, dim::length},
          {"q_rd_gamma1", t.q_rd_gamma1, dim::specific_energy},
          {"mu", t.mu, dim::mass},
          {"mu_prime", t.mu_prime, dim::mass},
          {"q_rd", t.q_rd, dim::specific_energy},
          {"q_rd_prime", t.q_rd_prime, dim::specific_energy},
          {"q_e", t.q_e, dim::specific_energy},
          {"v_e", t.v_e, dim::speed},
          {"q_sc", t.q_sc, dim::specific_energy},
          {"v_sc", t.v_sc, dim::speed},
          {"q_r", t.q_r, dim::specific_energy},
          {"grazing", t.grazing ? 1.0 : 0.0, dim::none}};
}

}  // namespace ejecta::plugins::scaling
