#pragma once
// scaling.ls12: the outcome of a collision between gravity-dominated bodies from the scaling
// laws of Leinhardt & Stewart (2012, ApJ 745, 79; "LS12"), exactly as the seed writes them in its
// Appendix B (B1-B17). With M, R the target's mass and radius, m, r the impactor's, v the impact
// speed and theta the impact angle (0 = head-on):
//   v < v'_esc (B4)                         perfect merging      M_tr = M + m
//   grazing (sin theta > R/(R+r)), v < V_e  hit-and-run          M_tr = M
//   v > V_sc (B15)                          super-catastrophic   M_tr from B16
//   otherwise                               disruption           M_tr from B17
// The disruption branch includes partial accretion (M_tr > M for v'_esc < v < V_e, head-on).
//
// Two places where the seed and the LS12 paper differ are options:
//   mu_bar  (B10, B11): the seed uses 0.35, the LS12 paper's fits (and collresolve) 0.36;
//   super_catastrophic_onset (B14): the seed defines V_sc by M_tr = 0.1 M (the target mass);
//     LS12 by M_tr = 0.1 (M + m). With the LS12 form B16 and B17 meet at V_sc; with the seed's
//     M_tr jumps up there, by 0.1 (M+m) ((2 - 0.2 M/(M+m))/1.8)^eta - 0.1 M > 0 (a faster impact
//     leaves a larger remnant just above V_sc).
// M_tr also jumps at v'_esc, from M + m to B17 (or to M for a grazing impact): the scaling laws
// tell the regimes apart, they do not interpolate between them.
//
// Output per collision: m_tr, q = Q_R = mu v^2 / (2 (M + m)) (the reduced-mass specific energy),
// q_star = Q*_RD' (B11), the regime. At theta = 90 deg the interacting mass m' is 0 and Q*_RD' is
// infinite: the collision is perfect merging or hit-and-run, never a disruption.
#include <cstdint>
#include <string>
#include <vector>

#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/scaling.hpp"

namespace ejecta::plugins::scaling {

// Which mass defines the super-catastrophic onset V_sc (B14).
enum class SuperCatastrophicOnset {
  seed,  // M_tr = 0.1 M: Q_sc = 2 Q*_RD' (1 - 0.1 M / (M + m)), as the seed's B14
  ls12,  // M_tr = 0.1 (M + m): Q_sc = 1.8 Q*_RD', as the LS12 paper (continuous at V_sc)
};

struct Ls12Options {
  double c_star = 1.9;   // B7
  double mu_bar = 0.35;  // B10, B11 (the seed); LS12: 0.36
  double rho1 = 1000.0;  // B5 [kg m^-3]
  double eta = -1.5;     // B16
  SuperCatastrophicOnset onset = SuperCatastrophicOnset::seed;
  bool operator==(const Ls12Options&) const = default;  // which preset's constants these are
};

// Every intermediate of B1-B17 for one collision, SI.
struct Ls12Terms {
  double l, alpha, m_prime, v_esc_prime;          // B1-B4
  double r_c1, q_rd_gamma1, mu, mu_prime;         // B6-B9
  double q_rd, q_rd_prime;                        // B10, B11
  double q_e, v_e, q_sc, v_sc;                    // B12-B15
  double q_r;                                     // Q_R of B16
  bool grazing;
  double m_tr;
  std::uint8_t regime;  // index into Ls12Model::regimes()
};

class Ls12Model final : public sdk::OutcomeModel {
 public:
  static constexpr const char* name = "ls12";
  enum Regime : std::uint8_t { perfect_merging = 0, hit_and_run = 1, disruption = 2, super_catastrophic = 3 };

  static sdk::ParameterSchema schema();
  // From the resolved parameters: the preset's constants, overridden by any constant given.
  explicit Ls12Model(const sdk::Parameters& parameters);
  explicit Ls12Model(const Ls12Options& options);

  std::vector<std::string> regimes() const override;
  void evaluate(const sdk::CollisionBatch& in, const sdk::OutcomeBatch& out) const override;
  std::vector<sdk::NamedValue> details(const sdk::Collision& c) const override;

  // B1-B17 for one collision (no input checks: for valid input only).
  Ls12Terms terms(const sdk::Collision& c) const;
  const Ls12Options& options() const { return options_; }

 private:
  Ls12Options options_;
};

}  // namespace ejecta::plugins::scaling
