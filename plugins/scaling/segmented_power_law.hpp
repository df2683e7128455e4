#pragma once
// size-distribution.segmented-power-law: the seed's Appendix C (C1-C13) for any number of
// segments. The differential distribution is dN/dr ∝ r^-q_i on segment i (C1), segments split at
// the breaks r_1 < r_2 < ...; following the seed (C2), the cumulative fraction N(r) of bodies
// larger than r is a pure power law on each segment, N = c_i r^-a_i with a_i = q_i - 1 (no
// additive constant), continuous at the breaks, and N = 1 below r_min (C3). Preset isd: the
// Iapetus Scaled Distribution of Charnoz et al. (2009), q = 2.5, 3.5, 4.5 with breaks at 7.5 km
// and 100 km.
//
//   fraction_larger        N(r) (C3)
//   mass_fraction_smaller  M_c(r) = ∫_{r_min}^{r} r'^3 |dN/dr'| dr' / (the same to ∞) (C7-C9);
//                          on a segment with a_i = 3 the integral is a logarithm. The total is
//                          finite only when the last index is > 4. r_min = 0 is the seed's
//                          r_min -> 0 limit (the constant c_1 cancels; needs a first index < 4).
//                          For the ISD this is C9, with eta^-1 = 12 r1 r2^0.5 - 4 r1^1.5 - r_min^1.5
//                          (km): M_c(1 km) = 0.122 % and M_c(10 km) = 4.45 % at r_min = 0 (the
//                          seed's prose says "about 0.1 %" and "about 3 %"; C9 gives 4.45 %).
//   sample                 the inverse of F = 1 - N (C10-C13), r = r_min at x = 0.
//   mean_cube_radius       <r^3> = ∫_{r_min}^{∞} r^3 |dN/dr| dr (finite: last index > 4).
// With r_min = 0 numbers are undefined: fraction_larger, sample and mean_cube_radius throw
// sdk::InputError saying so. All radii SI [m]; the normalised laws are unit-free, so the seed's
// km formulas hold with r in any unit.
#include <vector>

#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/size_distribution.hpp"

namespace ejecta::plugins::scaling {

struct SegmentedPowerLawOptions {
  std::vector<double> indices;  // differential indices q_i of dN/dr ∝ r^-q_i, one more than breaks
  std::vector<double> breaks;   // [m], increasing
  double r_min = 1000.0;        // [m]; 0: the r_min -> 0 limit (mass distribution only)
};

class SegmentedPowerLaw final : public sdk::SizeDistribution {
 public:
  static constexpr const char* name = "segmented-power-law";
  static sdk::ParameterSchema schema();
  // The Iapetus Scaled Distribution (C1): indices 2.5, 3.5, 4.5, breaks 7.5 km and 100 km.
  static SegmentedPowerLawOptions isd(double r_min = 1000.0);

  // From the resolved parameters (preset isd or none; indices and breaks override the preset's;
  // the loader has checked each value's declared range: indices > 1, breaks > 0, r_min >= 0).
  // sdk::InputError naming the parameter for: no indices without a preset, a count of breaks
  // other than indices - 1, breaks not increasing, r_min not below the first break, a last index
  // <= 4 (the total mass diverges), and r_min = 0 with a first index >= 4 (the mass in small
  // bodies diverges).
  explicit SegmentedPowerLaw(const sdk::Parameters& parameters);
  explicit SegmentedPowerLaw(SegmentedPowerLawOptions options);

  double r_min() const override { return options_.r_min; }
  void fraction_larger(std::span<const double> radius, std::span<double> fraction) const override;
  void mass_fraction_smaller(std::span<const double> radius, std::span<double> fraction) const override;
  void sample(std::span<const double> uniform, std::span<double> radius) const override;
  double mean_cube_radius() const override;

  // One value each (for tests and `ejecta`); the same checks as the batch calls.
  double fraction_larger(double radius) const;
  double mass_fraction_smaller(double radius) const;
  double sample(double uniform) const;

  const SegmentedPowerLawOptions& options() const { return options_; }

 private:
  struct Segment {
    double a;        // a_i = q_i - 1: N ∝ r^-a_i
    double start;    // where the segment starts [m] (r_min for the first)
    double n_start;  // N(start), N(r_min) = 1 (only with r_min > 0)
    double inv_a;    // -1 / a_i, for the sampler
    // The mass below r, in units where r_ref (the first break, or r_min without breaks) is 1 and
    // N is k_i u^-a_i with k_1 = 1: mass(u) = mass_start + a_i k_i ∫_{lo}^{u} u'^(2 - a_i) du'.
    double k;
    double lo;          // the segment's lower limit in r_ref units (0 for r_min = 0)
    double mass_start;  // the mass below lo
  };
  double mass_below_scaled(std::size_t segment, double u) const;
  void require_numbers(const char* what) const;

  SegmentedPowerLawOptions options_;
  std::vector<Segment> segments_;
  double r_ref_ = 1.0;       // [m]
  double mass_total_ = 0.0;  // in the scaled units above
};

}  // namespace ejecta::plugins::scaling
