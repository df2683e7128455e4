// timestep.courant (SPH): dt = factor * min_i h_i / v_sig,i. Hand-computed votes, the factor's
// scaling, particles with v_sig = 0 abstaining (+infinity when none votes, never 0), the refusal
// of a scene without hydro, and of non-finite signal speeds (an error naming the particle, not a
// NaN vote: the scheduler could only say "NaN", without the culprit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../../plugins/timestep/courant_criterion.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "test_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
using ejecta::plugins::timestep::CourantCriterion;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

sdk::Parameters resolved(const std::vector<std::pair<std::string, sdk::ParamValue>>& overrides = {}) {
  sdk::Parameters p;
  const sdk::ParameterSchema schema = CourantCriterion::declarations().schema();  // outlives the loop
  for (const auto& spec : schema.specs()) p.set(spec.name, spec.default_value);
  for (const auto& [name, value] : overrides) p.set(name, value);
  return p;
}

// What the hydro solver would leave in the store: h and v_sig per particle.
void fill(sdk::ParticleStore& store, CourantCriterion& c, const std::vector<double>& h,
          const std::vector<double>& v_sig) {
  ASSERT_EQ(h.size(), v_sig.size());
  store.declare(sdk::field::smoothing_length);  // the hydro's fields, not the criterion's
  store.declare(sdk::field::signal_speed);
  c.declare_fields(store);
  store.resize(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    store.real("smoothing_length")[i] = h[i];
    store.real("signal_speed")[i] = v_sig[i];
  }
  c.setup(store, sdk::SceneInfo{});
}

std::string setup_error(CourantCriterion& c, sdk::ParticleStore& s) {
  try {
    c.setup(s, sdk::SceneInfo{});
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string vote_error(CourantCriterion& c, const sdk::ParticleStore& s) {
  try {
    (void)c.vote(s, sdk::TimestepContext{});
  } catch (const sdk::RuntimeError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CourantTimestep, SchemaDefaults) {
  const sdk::ParameterSchema s = CourantCriterion::declarations().schema();
  ASSERT_NE(s.find("factor"), nullptr);
  EXPECT_EQ(std::get<double>(s.find("factor")->default_value), 0.3);
  EXPECT_EQ(s.find("factor")->max_value, 1.0);
  EXPECT_EQ(s.find("factor")->dimension, sdk::dim::none);
  EXPECT_FALSE(s.find("factor")->doc.empty());
  EXPECT_EQ(CourantCriterion(resolved()).approximations(), "");
}

TEST(CourantTimestep, TakesTheMinimumOverParticles) {
  CourantCriterion c(resolved({{"factor", 0.25}}));
  sdk::ParticleStore store;
  // h / v_sig = 10, 2.5, 4, 20: the second particle limits, though neither its h is the
  // smallest nor its v_sig the largest.
  fill(store, c, {100.0, 50.0, 20.0, 400.0}, {10.0, 20.0, 5.0, 20.0});
  EXPECT_DOUBLE_EQ(c.vote(store, sdk::TimestepContext{}), 0.25 * 2.5);
  EXPECT_DOUBLE_EQ(c.last_crossing_time(), 2.5);
}

TEST(CourantTimestep, AnAnisotropicKernelVotesWithItsShortestAxis) {
  // hydro.asph declares shortest_smoothing_axis: a signal crosses an ellipsoidal kernel fastest
  // along its short axis, so the step is C min_i a_i / v_sig,i, not the volume-equivalent h's.
  CourantCriterion c(resolved({{"factor", 0.5}}));
  sdk::ParticleStore store;
  store.declare(sdk::field::shortest_smoothing_axis);
  fill(store, c, {100.0, 50.0}, {10.0, 10.0});  // h / v_sig = 10, 5
  store.real("shortest_smoothing_axis")[0] = 25.0;  // axis / v_sig = 2.5: now the first limits
  store.real("shortest_smoothing_axis")[1] = 50.0;
  c.setup(store, sdk::SceneInfo{});
  EXPECT_DOUBLE_EQ(c.vote(store, sdk::TimestepContext{}), 0.5 * 2.5);
  std::vector<double> dt(2, kInf);
  c.vote_each(store, sdk::TimestepContext{}, {}, dt);
  EXPECT_DOUBLE_EQ(dt[0], 0.5 * 2.5);
  EXPECT_DOUBLE_EQ(dt[1], 0.5 * 5.0);
  store.real("shortest_smoothing_axis")[1] = kNaN;
  const std::string e = vote_error(c, store);
  EXPECT_NE(e.find("particle 1"), std::string::npos) << e;
  EXPECT_NE(e.find("shortest kernel axis nan m"), std::string::npos) << e;
}

TEST(CourantTimestep, MinimumOverManyParticlesMatchesASerialLoop) {
  // Enough particles for every thread of the reduction to get a share.
  CourantCriterion c(resolved());
  sdk::ParticleStore store;
  std::vector<double> h(10007), v(10007);
  double expected = kInf;
  for (std::size_t i = 0; i < h.size(); ++i) {
    h[i] = 1.0 + 0.001 * static_cast<double>((i * 7919) % 1000);
    v[i] = 100.0 + static_cast<double>((i * 104729) % 977);
    expected = std::min(expected, h[i] / v[i]);
  }
  fill(store, c, h, v);
  EXPECT_DOUBLE_EQ(c.vote(store, sdk::TimestepContext{}), 0.3 * expected);
}

TEST(CourantTimestep, ScalesWithTheFactor) {
  sdk::ParticleStore store;
  CourantCriterion base(resolved());
  fill(store, base, {2.0, 3.0}, {4.0, 1.0});
  EXPECT_DOUBLE_EQ(base.vote(store, sdk::TimestepContext{}), 0.3 * 0.5);  // default C = 0.3
  for (double factor : {0.05, 0.5, 1.0}) {
    CourantCriterion c(resolved({{"factor", factor}}));
    EXPECT_DOUBLE_EQ(c.vote(store, sdk::TimestepContext{}), factor * 0.5) << "factor " << factor;
  }
}

TEST(CourantTimestep, ZeroSignalSpeedDoesNotVote) {
  CourantCriterion c(resolved({{"factor", 1.0}}));
  sdk::ParticleStore store;
  // The isolated particles (v_sig = 0) would give h / 0 = inf, or 0 / 0 = NaN with h = 0.
  fill(store, c, {1.0, 0.0, 8.0, 5.0}, {0.0, 0.0, 2.0, 0.0});
  EXPECT_DOUBLE_EQ(c.vote(store, sdk::TimestepContext{}), 4.0);

  sdk::ParticleStore quiet;
  fill(quiet, c, std::vector<double>(50, 1.0), std::vector<double>(50, 0.0));
  const double dt = c.vote(quiet, sdk::TimestepContext{});
  EXPECT_EQ(dt, kInf);  // no vote, never 0
  EXPECT_EQ(c.last_crossing_time(), kInf);

  sdk::ParticleStore empty;
  fill(empty, c, {}, {});
  EXPECT_EQ(c.vote(empty, sdk::TimestepContext{}), kInf);
}

TEST(CourantTimestep, NeedsAHydroSolver) {
  const std::string expected =
      "timestep.courant: needs a hydro solver (physics.hydro): the signal speed comes from it";
  CourantCriterion c(resolved());
  sdk::ParticleStore store;
  c.declare_fields(store);
  // It declares neither field itself (the hydro does)...
  EXPECT_FALSE(store.has("smoothing_length"));
  EXPECT_FALSE(store.has("signal_speed"));
  store.declare(sdk::field::position);
  store.resize(4);
  EXPECT_EQ(setup_error(c, store), expected);
  // ... and needs both.
  store.declare(sdk::field::smoothing_length);
  EXPECT_EQ(setup_error(c, store), expected);
  sdk::ParticleStore only_signal;
  only_signal.declare(sdk::field::signal_speed);
  EXPECT_EQ(setup_error(c, only_signal), expected);
  store.declare(sdk::field::signal_speed);
  EXPECT_EQ(setup_error(c, store), "(no error)");
}

TEST(CourantTimestep, NonFiniteSignalSpeedIsAnErrorNamingTheParticle) {
  // Chosen over a NaN vote: the scheduler would stop on the NaN too, but could not say which
  // particle carried it.
  CourantCriterion c(resolved());
  sdk::ParticleStore store;
  std::vector<double> h(10, 1.0), v(10, 3.0);
  v[6] = kNaN;
  fill(store, c, h, v);
  EXPECT_EQ(vote_error(c, store),
            "timestep.courant: particle 6 has signal speed nan m s^-1 (smoothing length 1 m); "
            "no Courant step h / v_sig can be derived from it");
  store.real("signal_speed")[6] = kInf;
  store.declare(sdk::field::id);
  store.integer("id")[6] = 1006;
  EXPECT_EQ(vote_error(c, store),
            "timestep.courant: particle 6 (id 1006) has signal speed inf m s^-1 (smoothing length "
            "1 m); no Courant step h / v_sig can be derived from it");
  store.real("signal_speed")[6] = -2.0;  // a maximum of non-negative terms cannot be negative
  EXPECT_NE(vote_error(c, store).find("particle 6 (id 1006) has signal speed -2 m s^-1"),
            std::string::npos);
}

TEST(CourantTimestep, BadSmoothingLengthOfAVotingParticleIsAnError) {
  CourantCriterion c(resolved());
  sdk::ParticleStore store;
  fill(store, c, {1.0, kNaN, 0.0, 1.0}, {1.0, 0.0, 2.0, 1.0});
  // Particle 1 abstains (v_sig = 0), so its NaN h is nobody's business; particle 2 votes with h = 0.
  EXPECT_EQ(vote_error(c, store),
            "timestep.courant: particle 2 has smoothing length 0 m (signal speed 2 m s^-1); "
            "no Courant step h / v_sig can be derived from it");
}

TEST(CourantTimestep, RefusesAStepThatUnderflows) {
  CourantCriterion c(resolved({{"factor", 0.1}}));
  sdk::ParticleStore store;
  fill(store, c, {std::numeric_limits<double>::denorm_min()}, {1e300});
  EXPECT_NE(vote_error(c, store).find("time step underflows to 0 s"), std::string::npos);
}

TEST(CourantTimestep, TheDeclaredRangeRefusesBadFactors) {
  // Refused where the parameters are read (the criterion does not check them again).
  const sdk::ParameterSchema schema = CourantCriterion::declarations().schema();
  for (const char* bad : {"{factor: 0}", "{factor: -0.3}", "{factor: 1.5}"})
    EXPECT_NE(ejecta::test::loader_refusal(schema, bad).find("is out of range: expected 0 < factor <= 1"), std::string::npos)
        << bad;
  EXPECT_NE(ejecta::test::loader_refusal(schema, "{factor: .nan}").find("NaN is not a valid value"), std::string::npos);
  EXPECT_EQ(ejecta::test::loader_refusal(schema, "{factor: 1}"), "");
  EXPECT_NE(ejecta::test::loader_refusal(schema, "{factor: 2}", "test.yaml", "timestep.courant")
                .find("test.yaml:1:10: error: timestep.courant.factor = 2 is out of range: expected 0 < factor <= 1"),
            std::string::npos);
}
