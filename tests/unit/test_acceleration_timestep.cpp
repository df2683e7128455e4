// timestep.acceleration (seed A2): dt = fraction * sqrt(L / a_max). Hand-computed votes, the
// +infinity "no vote" of a body at rest (never 0: a zero step stalls the run), and the refusal of
// non-finite input.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../../plugins/timestep/acceleration_criterion.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/particles.hpp"
#include "test_support.hpp"

namespace {

namespace sdk = ejecta::sdk;
using ejecta::plugins::timestep::AccelerationCriterion;
using Eigen::Vector3d;

sdk::Parameters resolved(const std::vector<std::pair<std::string, sdk::ParamValue>>& overrides = {}) {
  sdk::Parameters p;
  const sdk::ParameterSchema schema = AccelerationCriterion::declarations().schema();  // outlives the loop
  for (const auto& spec : schema.specs()) p.set(spec.name, spec.default_value);
  for (const auto& [name, value] : overrides) p.set(name, value);
  return p;
}

void fill(sdk::ParticleStore& store, AccelerationCriterion& c, const std::vector<Vector3d>& a) {
  c.declare_fields(store);
  store.resize(a.size());
  const sdk::Vec3Span acc = store.vec3("acceleration");
  for (std::size_t i = 0; i < a.size(); ++i) acc.set(i, a[i]);
}

sdk::TimestepContext context(double length_scale) {
  sdk::TimestepContext ctx;
  ctx.length_scale = length_scale;
  return ctx;
}

std::string error_of(AccelerationCriterion& c, const sdk::ParticleStore& s, double length_scale) {
  try {
    (void)c.vote(s, context(length_scale));
  } catch (const sdk::RuntimeError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(AccelerationTimestep, SchemaDefaults) {
  const sdk::ParameterSchema s = AccelerationCriterion::declarations().schema();
  ASSERT_NE(s.find("fraction"), nullptr);
  EXPECT_EQ(std::get<double>(s.find("fraction")->default_value), 0.25);
  EXPECT_EQ(s.find("fraction")->max_value, 10.0);
  ASSERT_NE(s.find("length"), nullptr);
  EXPECT_TRUE(s.find("length")->optional());
  EXPECT_EQ(s.find("length")->dimension, sdk::dim::length);
}

TEST(AccelerationTimestep, MatchesAHandComputation) {
  AccelerationCriterion c(resolved({{"fraction", 0.3}, {"length", 100.0}}));
  sdk::ParticleStore store;
  fill(store, c, {Vector3d(3, 4, 0), Vector3d(0, 0, -12), Vector3d(1, 1, 1), Vector3d(-5, 0, 0)});
  // a_max = 12 (the second particle); 0.3 * sqrt(100 / 12).
  EXPECT_DOUBLE_EQ(c.vote(store, context(1.0)), 0.3 * std::sqrt(100.0 / 12.0));
  EXPECT_DOUBLE_EQ(c.last_max_acceleration(), 12.0);
  EXPECT_EQ(c.last_length(), 100.0);  // the parameter wins over the context
}

TEST(AccelerationTimestep, UsesTheContextLengthScaleByDefault) {
  AccelerationCriterion c(resolved());
  sdk::ParticleStore store;
  fill(store, c, {Vector3d(0, 2, 0), Vector3d(0, 0, 0)});
  EXPECT_DOUBLE_EQ(c.vote(store, context(8.0)), 0.25 * std::sqrt(8.0 / 2.0));
}

TEST(AccelerationTimestep, ABodyAtRestGivesNoVoteNeverZero) {
  AccelerationCriterion c(resolved());
  sdk::ParticleStore store;
  fill(store, c, std::vector<Vector3d>(100, Vector3d::Zero()));
  const double dt = c.vote(store, context(1.0e3));
  EXPECT_GT(dt, 0.0);
  EXPECT_EQ(dt, std::numeric_limits<double>::infinity());
  sdk::ParticleStore empty;
  c.declare_fields(empty);
  EXPECT_EQ(c.vote(empty, context(1.0e3)), std::numeric_limits<double>::infinity());
}

TEST(AccelerationTimestep, RefusesNonFiniteAccelerations) {
  AccelerationCriterion c(resolved());
  sdk::ParticleStore store;
  std::vector<Vector3d> a(10, Vector3d(1, 0, 0));
  a[7] = Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 0);
  fill(store, c, a);
  EXPECT_EQ(error_of(c, store, 1.0),
            "timestep.acceleration: a_max is not finite (nan m s^-2): particle 7 has acceleration "
            "(0, nan, 0) m s^-2; no time step can be derived from it");
  store.vec3("acceleration").set(7, Vector3d(0, 0, -std::numeric_limits<double>::infinity()));
  store.declare(sdk::field::id);
  store.integer("id")[7] = 1007;
  EXPECT_EQ(error_of(c, store, 1.0),
            "timestep.acceleration: a_max is not finite (inf m s^-2): particle 7 (id 1007) has "
            "acceleration (0, 0, -inf) m s^-2; no time step can be derived from it");
}

TEST(AccelerationTimestep, SurvivesASquareThatOverflows) {
  // |a|^2 overflows, |a| does not: still a finite, positive step.
  AccelerationCriterion c(resolved({{"length", 1.0e300}}));
  sdk::ParticleStore store;
  fill(store, c, {Vector3d(3e200, 4e200, 0), Vector3d(1, 0, 0)});
  const double dt = c.vote(store, context(0.0));
  EXPECT_NEAR(c.last_max_acceleration(), 5e200, 1e186);
  EXPECT_NEAR(dt, 0.25 * std::sqrt(1e300 / 5e200), 1e-12 * dt);
}

TEST(AccelerationTimestep, NeedsALengthScale) {
  AccelerationCriterion c(resolved());
  sdk::ParticleStore store;
  fill(store, c, {Vector3d(1, 0, 0)});
  EXPECT_EQ(error_of(c, store, 0.0),
            "timestep.acceleration: no length scale L for sqrt(L / a_max): `length` is not set and "
            "the active physics gives none (length_scale = 0 m); set timestep.acceleration.length");
  // Even a body at rest is told: the set-up is wrong whatever the state.
  sdk::ParticleStore rest;
  fill(rest, c, {Vector3d(0, 0, 0)});
  EXPECT_NE(error_of(c, rest, -1.0).find("length_scale = -1 m"), std::string::npos);
}

TEST(AccelerationTimestep, TheDeclaredRangesRefuseBadParameters) {
  // Refused where the parameters are read (the criterion does not check them again).
  const sdk::ParameterSchema schema = AccelerationCriterion::declarations().schema();
  for (const char* bad : {"{fraction: 0}", "{fraction: 10.5}", "{length: -3}", "{length: .inf}"})
    EXPECT_NE(ejecta::test::loader_refusal(schema, bad).find("is out of range"), std::string::npos) << bad;
  EXPECT_EQ(ejecta::test::loader_refusal(schema, "{fraction: 10}"), "");
}

TEST(AccelerationTimestep, RefusesAStepThatUnderflows) {
  AccelerationCriterion c(resolved({{"length", 1e-300}}));
  sdk::ParticleStore store;
  fill(store, c, {Vector3d(1e300, 0, 0)});
  EXPECT_NE(error_of(c, store, 0.0).find("time step underflows to 0 s"), std::string::npos);
}
