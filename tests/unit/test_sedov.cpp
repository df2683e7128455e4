// The Sedov-Taylor shock radius and its measurement from particles
// (core/tools/src/verification/sedov.cpp): the similarity law, and the binned density peak of
// synthetic particle sets whose peak is known.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ejecta/tools/verification/sedov.hpp"
#include "ejecta/sdk/error.hpp"

namespace {

namespace verification = ejecta::core::verification;
using verification::measure_shock_radius;
using verification::sedov_shock_radius;

TEST(Sedov, ShockRadiusFollowsSimilarityLaw) {
  EXPECT_DOUBLE_EQ(sedov_shock_radius(1.0, 1.0, 1.0), 1.15167);
  const double r1 = sedov_shock_radius(2.0, 3.0, 0.1);
  EXPECT_NEAR(r1, 1.15167 * std::pow(2.0 * 0.01 / 3.0, 0.2), 1e-15);
  EXPECT_NEAR(sedov_shock_radius(2.0, 3.0, 0.2) / r1, std::pow(2.0, 0.4), 1e-14);   // R ~ t^(2/5)
  EXPECT_NEAR(sedov_shock_radius(64.0, 3.0, 0.1) / r1, 2.0, 1e-14);                // R ~ E^(1/5)
  EXPECT_NEAR(sedov_shock_radius(2.0, 3.0, 0.1, 1.033) / r1, 1.033 / 1.15167, 1e-14);
  EXPECT_EQ(sedov_shock_radius(1.0, 1.0, 0.0), 0.0);
  EXPECT_THROW(sedov_shock_radius(0.0, 1.0, 1.0), ejecta::sdk::InputError);
  EXPECT_THROW(sedov_shock_radius(1.0, -1.0, 1.0), ejecta::sdk::InputError);
}

struct Cloud {
  std::vector<double> radius, density;
};

// A cubic lattice of spacing d filling [-1, 1]^3 with density profile f(r).
template <class F>
Cloud lattice(double d, F f) {
  Cloud c;
  const int n = static_cast<int>(std::lround(2.0 / d));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double x = -1.0 + (i + 0.5) * d, y = -1.0 + (j + 0.5) * d, z = -1.0 + (k + 0.5) * d;
        const double r = std::sqrt(x * x + y * y + z * z);
        c.radius.push_back(r);
        c.density.push_back(f(r));
      }
  return c;
}

TEST(Sedov, MeasuredRadiusFindsGaussianPeakWithinATenthOfABin) {
  const double w = 0.025;
  for (double peak : {0.43, 0.4375, 0.61}) {  // off-centre, at a bin centre, another bin
    const Cloud c = lattice(0.02, [&](double r) { return 1.0 + 3.0 * std::exp(-std::pow((r - peak) / 0.06, 2)); });
    const verification::ShockRadius s = measure_shock_radius(c.radius, c.density, w);
    EXPECT_TRUE(s.refined) << peak;
    EXPECT_NEAR(s.radius, peak, 0.1 * w) << peak;
    EXPECT_EQ(s.bin, static_cast<std::size_t>(peak / w)) << peak;
    EXPECT_GT(s.peak_density, 3.5) << peak;
  }
}

TEST(Sedov, MeasuredRadiusOfSedovLikeProfileIsAtTheFront) {
  // Density rising steeply behind the front (the Sedov profile goes roughly as (r/R)^9 near it)
  // to 4 rho at R = 0.5, then the undisturbed 1 outside.
  const double R = 0.5, w = 0.02;  // bins one spacing wide, as `ejecta verify sedov` uses them
  const Cloud c = lattice(0.02, [&](double r) { return r < R ? 4.0 * std::pow(r / R, 9) : 1.0; });
  const verification::ShockRadius s = measure_shock_radius(c.radius, c.density, w);
  EXPECT_LE(s.radius, R);
  EXPECT_GT(s.radius, R - w);
}

TEST(Sedov, PeakAtTheEdgeOrNextToAnEmptyBinIsNotRefined) {
  const std::vector<double> r{0.05, 0.15, 0.35}, rho{5.0, 2.0, 1.0};  // bin 2 empty at w = 0.1
  const verification::ShockRadius first = measure_shock_radius(r, rho, 0.1);
  EXPECT_FALSE(first.refined);
  EXPECT_EQ(first.bin, 0U);
  EXPECT_DOUBLE_EQ(first.radius, 0.05);
  const std::vector<double> r2{0.05, 0.15, 0.35}, rho2{1.0, 4.0, 1.0};
  const verification::ShockRadius lonely = measure_shock_radius(r2, rho2, 0.1);
  EXPECT_FALSE(lonely.refined);
  EXPECT_DOUBLE_EQ(lonely.radius, 0.15);
}

TEST(Sedov, ProfileAveragesEachBin) {
  const std::vector<double> r{0.01, 0.02, 0.11, 0.29}, rho{1.0, 3.0, 5.0, 7.0};
  const verification::RadialProfile p = verification::radial_density_profile(r, rho, 0.1);
  ASSERT_EQ(p.mean_density.size(), 3U);
  EXPECT_DOUBLE_EQ(p.mean_density[0], 2.0);
  EXPECT_DOUBLE_EQ(p.mean_density[1], 5.0);
  EXPECT_DOUBLE_EQ(p.mean_density[2], 7.0);
  EXPECT_EQ(p.count[0], 2U);
  EXPECT_DOUBLE_EQ(p.centre(2), 0.25);
}

TEST(Sedov, MeasurementRefusesBadInput) {
  const std::vector<double> r{0.1}, rho{1.0}, none;
  EXPECT_THROW(measure_shock_radius(r, rho, 0.0), ejecta::sdk::InputError);
  EXPECT_THROW(measure_shock_radius(r, none, 0.1), ejecta::sdk::InputError);
  EXPECT_THROW(measure_shock_radius(none, none, 0.1), ejecta::sdk::InputError);
}

}  // namespace
