// The bombardment Monte Carlo (core/tools/include/ejecta/tools/bombardment.hpp) against closed forms:
// with a fixed speed and angle and the power-law outcome model, an impact exceeds k Q*_D exactly
// when the impactor is larger than a radius r_k, so with a Poisson number of impactors of mean
// lambda, P(at least one) = 1 - exp(-lambda N(r_k)) and the mean count is lambda N(r_k).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "../../plugins/scaling/ls12_model.hpp"
#include "../../plugins/scaling/power_law_model.hpp"
#include "../../plugins/scaling/segmented_power_law.hpp"
#include "ejecta/tools/bombardment.hpp"
#include "ejecta/tools/random_streams.hpp"
#include "ejecta/sdk/constants.hpp"

namespace {

using ejecta::core::BombardmentComponents;
using ejecta::core::BombardmentScenario;
using ejecta::core::BombardmentTarget;
using ejecta::core::ParameterDistribution;
namespace sc = ejecta::plugins::scaling;
constexpr double kPi = ejecta::sdk::constants::pi;

// A 200 km, 1000 kg/m^3 target hit head-on at 20 km/s by ISD comets (r_min = 1 km) of
// 1000 kg/m^3; Q*_D = 0.05 (R / 1 m)^1.1876 J/kg.
struct MoonBombardment {
  BombardmentScenario s;
  BombardmentComponents c;
  std::shared_ptr<sc::SegmentedPowerLaw> sizes;
  double q_star = 0.0;
  MoonBombardment(double mean_impactors, std::int64_t runs, bool poisson) {
    sizes = std::make_shared<sc::SegmentedPowerLaw>(sc::SegmentedPowerLaw::isd(1000.0));
    sc::PowerLawOptions o;
    o.B = 0.05;
    o.b = 1.1876;
    auto model = std::make_shared<sc::PowerLawModel>(o);
    c.sizes = sizes;
    c.outcome = model;
    s.runs = runs;
    s.seed = 7;
    s.threads = 2;
    s.thresholds = {1.0, 2.0, 3.0};
    s.poisson = poisson;
    s.impactor_density = 1000.0;
    s.angle.kind = ParameterDistribution::Kind::fixed;
    s.angle.value = 0.0;
    BombardmentTarget t;
    t.name = "moon";
    t.radius = 2e5;
    t.density = 1000.0;
    t.mass = 4.0 / 3.0 * kPi * std::pow(t.radius, 3) * t.density;
    t.mean_impactors = mean_impactors;
    t.speed.kind = ParameterDistribution::Kind::fixed;
    t.speed.value = 2e4;
    s.targets.push_back(t);
    q_star = model->q_d_star(t.radius);
  }
  // The impactor radius at which q = k Q*_D: (1/2) m v^2 / M = k Q*_D, m = 4/3 pi rho r^3.
  double r_at(double k) const {
    const auto& t = s.targets[0];
    const double m = 2.0 * k * q_star * t.mass / (t.speed.value * t.speed.value);
    return std::cbrt(m / (4.0 / 3.0 * kPi * s.impactor_density));
  }
};

TEST(BombardmentMonteCarlo, PoissonRunsMatchOneMinusExpOfTheMeanNumberAboveEachThreshold) {
  // lambda chosen so that about one impact per run exceeds 1 x Q*_D: P ~ 0.63, where the
  // binomial error of 20000 runs is 0.0034.
  MoonBombardment probe(1.0, 1, true);
  const double lambda = 1.0 / probe.sizes->fraction_larger(probe.r_at(1.0));
  MoonBombardment w(lambda, 20000, true);
  const auto r = ejecta::core::run_bombardment(w.s, w.c);
  ASSERT_EQ(r.targets.size(), 1u);
  const auto& o = r.targets[0];
  for (std::size_t k = 0; k < 3; ++k) {
    const double expected_mean = lambda * w.sizes->fraction_larger(w.r_at(w.s.thresholds[k]));
    const double p = 1.0 - std::exp(-expected_mean);
    EXPECT_NEAR(o.probability(k), p, 4.0 * std::sqrt(p * (1 - p) / 20000.0)) << "threshold " << w.s.thresholds[k];
    // The count per run is Poisson with this mean: its average has the error sqrt(mean / runs).
    EXPECT_NEAR(o.mean_count[k], expected_mean, 4.0 * std::sqrt(expected_mean / 20000.0));
    EXPECT_NEAR(o.standard_error(k), std::sqrt(o.probability(k) * (1 - o.probability(k)) / 20000.0), 1e-15);
    // The histogram is over all runs and agrees with the count of runs with at least one.
    const auto& h = o.histogram[k];
    EXPECT_EQ(std::accumulate(h.begin(), h.end(), std::int64_t{0}), 20000);
    EXPECT_EQ(20000 - h[0], o.runs_with_one[k]);
  }
  EXPECT_NEAR(o.impactors_drawn, lambda, 4.0 * std::sqrt(lambda / 20000.0));
  EXPECT_GE(o.probability(0), o.probability(1));
  EXPECT_GE(o.probability(1), o.probability(2));
}

TEST(BombardmentMonteCarlo, FixedCountsGiveTheBinomialProbability) {
  MoonBombardment probe(1.0, 1, false);
  const double p1 = probe.sizes->fraction_larger(probe.r_at(1.0));
  const double n = std::round(0.7 / p1);
  MoonBombardment w(n, 20000, false);
  const auto o = ejecta::core::run_bombardment(w.s, w.c).targets[0];
  EXPECT_EQ(o.impactors_drawn, n);  // every run draws exactly the mean
  const double p = 1.0 - std::pow(1.0 - p1, n);
  EXPECT_NEAR(o.probability(0), p, 4.0 * std::sqrt(p * (1 - p) / 20000.0));
}

TEST(BombardmentMonteCarlo, TheResultDoesNotDependOnTheThreadCountAndChangesWithTheSeed) {
  MoonBombardment a(300.0, 400, true), b(300.0, 400, true), c(300.0, 400, true);
  a.s.threads = 1;
  b.s.threads = 2;
  c.s.threads = 2;
  c.s.seed = 8;
  std::int64_t calls = 0, last_done = -1, last_total = -1;
  const auto ra = ejecta::core::run_bombardment(a.s, a.c, [&](std::int64_t done, std::int64_t total) {
    ++calls;
    last_done = done;
    last_total = total;
  });
  const auto rb = ejecta::core::run_bombardment(b.s, b.c);
  const auto rc = ejecta::core::run_bombardment(c.s, c.c);
  EXPECT_GE(calls, 1);
  EXPECT_EQ(last_done, 400);
  EXPECT_EQ(last_total, 400);
  EXPECT_EQ(ra.targets[0].histogram, rb.targets[0].histogram);
  EXPECT_EQ(ra.targets[0].mean_count, rb.targets[0].mean_count);
  EXPECT_EQ(ra.targets[0].max_ratio, rb.targets[0].max_ratio);
  EXPECT_EQ(ra.regime_counts, rb.regime_counts);
  EXPECT_NE(ra.targets[0].histogram, rc.targets[0].histogram);
}

TEST(BombardmentMonteCarlo, RegimeCountsAddUpToTheImpactsDrawn) {
  MoonBombardment w(500.0, 200, true);
  auto ls12 = std::make_shared<sc::Ls12Model>(sc::Ls12Options{});
  w.c.outcome = ls12;
  const auto r = ejecta::core::run_bombardment(w.s, w.c);
  ASSERT_EQ(r.regimes, ls12->regimes());
  const auto& counts = r.regime_counts[0];
  const double total = double(std::accumulate(counts.begin(), counts.end(), std::int64_t{0}));
  EXPECT_DOUBLE_EQ(total / 200.0, r.targets[0].impactors_drawn);
  // Head-on comets at 20 km/s are far faster than the target's escape speed (~0.2 km/s):
  // nothing merges and nothing is grazing.
  EXPECT_EQ(counts[0], 0);  // perfect-merging
  EXPECT_EQ(counts[1], 0);  // hit-and-run
  EXPECT_GT(r.targets[0].min_remnant_fraction, 0.0);
  EXPECT_LT(r.targets[0].min_remnant_fraction, 1.0);
}

// A Kolmogorov-Smirnov distance between draws and a CDF.
template <class Cdf>
double ks_distance(std::vector<double> x, Cdf cdf) {
  std::sort(x.begin(), x.end());
  double d = 0.0;
  const double n = double(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, f - double(i) / n, double(i + 1) / n - f});
  }
  return d;
}

std::vector<double> draws(const ParameterDistribution& d, std::size_t n) {
  auto g = ejecta::core::random_stream(11, 0);
  std::vector<double> x(n);
  for (auto& v : x) v = d.draw(g);
  return x;
}

// The 1 % critical value of the KS distance for n draws (asymptotic: 1.63 / sqrt(n)).
constexpr std::size_t kDraws = 100000;
const double kCritical = 1.63 / std::sqrt(double(kDraws));

TEST(ImpactParameterDistributions, IsotropicAnglesFollowSinSquared) {
  ParameterDistribution d;
  d.kind = ParameterDistribution::Kind::isotropic;
  const auto x = draws(d, kDraws);
  EXPECT_LT(ks_distance(x, [](double t) { return std::sin(t) * std::sin(t); }), kCritical);
  // Power: the same draws are far from uniform on [0, 90 deg].
  EXPECT_GT(ks_distance(x, [](double t) { return t / (kPi / 2); }), kCritical);
  // The most likely angle is 45 deg and the median is 45 deg too (sin^2 = 1/2).
  auto sorted = x;
  std::nth_element(sorted.begin(), sorted.begin() + kDraws / 2, sorted.end());
  EXPECT_NEAR(sorted[kDraws / 2], kPi / 4, 0.01);
}

TEST(ImpactParameterDistributions, RayleighSpeedsFollowTheirCdfAndMean) {
  ParameterDistribution d;
  d.kind = ParameterDistribution::Kind::rayleigh;
  d.sigma = 1e4;
  d.mean = d.sigma * std::sqrt(kPi / 2);
  const auto x = draws(d, kDraws);
  EXPECT_LT(ks_distance(x, [&](double v) { return 1.0 - std::exp(-v * v / (2 * d.sigma * d.sigma)); }), kCritical);
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / double(kDraws);
  const double sd = d.sigma * std::sqrt((4 - kPi) / 2);  // the Rayleigh standard deviation
  EXPECT_NEAR(mean, d.mean, 4 * sd / std::sqrt(double(kDraws)));
}

TEST(ImpactParameterDistributions, TruncatedNormalAndUniformStayInTheirBounds) {
  ParameterDistribution n;
  n.kind = ParameterDistribution::Kind::normal;
  n.mean = 5e3;
  n.sigma = 5e3;
  n.min = 1e3;
  n.max = 8e3;
  const auto x = draws(n, kDraws);
  EXPECT_GE(*std::min_element(x.begin(), x.end()), 1e3);
  EXPECT_LE(*std::max_element(x.begin(), x.end()), 8e3);
  // Against the truncated normal CDF.
  auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double lo = phi((n.min - n.mean) / n.sigma), hi = phi((n.max - n.mean) / n.sigma);
  EXPECT_LT(ks_distance(x, [&](double v) { return (phi((v - n.mean) / n.sigma) - lo) / (hi - lo); }), kCritical);

  ParameterDistribution u;
  u.kind = ParameterDistribution::Kind::uniform;
  u.min = 0.1;
  u.max = 0.5;
  const auto y = draws(u, kDraws);
  EXPECT_LT(ks_distance(y, [&](double v) { return (v - 0.1) / 0.4; }), kCritical);
  EXPECT_EQ(u.largest(), 0.5);
}

}  // namespace
