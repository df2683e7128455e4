// Self-gravity checks run through the CLI as a user would (`ejecta run`, then `ejecta verify`):
// the Kepler two-body orbit (scenarios/verification/kepler.yaml) must close after 10 periods and
// its closure error must fall as dt^2; the direct-sum potential of a uniform sphere
// (scenarios/verification/sphere_potential.yaml) must match the analytic one inside and out; the
// checks refuse runs that are not their setup, saying why. And ParticleIDs (with the t = 0
// Coordinates) are the same from run to run and at any thread count, so that two runs of one
// scenario can be compared particle by particle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "ejecta/tools/verification/run_output.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;
namespace verification = ejecta::core::verification;

namespace {

// The period of kepler.yaml's orbit (its header derives it): dt_max there is P / 1000.
constexpr double kKeplerPeriod = 302496.396043;

fs::path scenario(const std::string& name) { return source_path("scenarios/verification/" + name); }

CommandResult run_scenario(const fs::path& file, const fs::path& out, const std::vector<std::string>& sets = {},
                           const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"run", file.string(), "--out", out.string(), "--quiet"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args);
}

struct Verified {
  CommandResult result;
  nlohmann::json json;
};

Verified verify(const std::string& problem, const fs::path& out) {
  Verified v;
  v.result = run_cli({"verify", problem, out.string(), "--json"});
  const auto start = v.result.out.find('{');
  if (start != std::string::npos) v.json = nlohmann::json::parse(v.result.out.substr(start));
  return v;
}

const nlohmann::json& metric(const Verified& v, const std::string& name) {
  static const nlohmann::json missing;
  if (v.json.is_object())
    for (const auto& m : v.json.at("metrics"))
      if (m.at("name") == name) return m;
  ADD_FAILURE() << "no metric " << name << " in " << v.result.out << v.result.err;
  return missing;
}
double value(const Verified& v, const std::string& name) {
  const auto& m = metric(v, name);
  return m.is_object() ? m.at("value").get<double>() : std::nan("");
}

std::string dt_set(int steps_per_period) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "timestep.dt_max=%.12g s", kKeplerPeriod / steps_per_period);
  return buf;
}

// A run that should be refused by `ejecta verify PROBLEM`: exit 2 and a message with `needle`.
void expect_refusal(const std::string& problem, const fs::path& out, const std::string& needle) {
  const CommandResult r = run_cli({"verify", problem, out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.err;
  EXPECT_NE(r.err.find("verify " + problem + ":"), std::string::npos) << r.err;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Kepler

TEST(GravityChecks, KeplerOrbitClosesAfterTenPeriods) {
  const fs::path out = scratch_dir() / "kepler";
  const CommandResult run = run_scenario(scenario("kepler.yaml"), out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // One snapshot per period, the last at the end time.
  EXPECT_TRUE(fs::exists(out / "snapshot_0010.h5"));
  EXPECT_FALSE(fs::exists(out / "snapshot_0011.h5"));
  const Verified v = verify("kepler", out);
  EXPECT_EQ(v.result.exit_code, 0) << v.result.out << v.result.err;
  EXPECT_LT(value(v, "closure_error"), 3e-3);
  EXPECT_GT(value(v, "closure_error"), 1e-4) << "P/1000 leaves a phase error of about 2e-3: is the step P/1000?";
  EXPECT_LT(value(v, "energy_drift"), 1.5e-4);
  EXPECT_LT(value(v, "angular_momentum_drift"), 1e-12);
  EXPECT_EQ(value(v, "periods"), 10.0);
  EXPECT_NEAR(value(v, "eccentricity"), 0.5, 1e-9);
  EXPECT_NEAR(value(v, "semi_major_axis"), 1.8e6, 1e-3);
  EXPECT_NEAR(value(v, "period") / kKeplerPeriod, 1.0, 1e-11);
  EXPECT_DOUBLE_EQ(v.json.at("time").get<double>(), 10 * kKeplerPeriod);
}

TEST(GravityChecks, KeplerClosureFallsAsDtSquaredAndATooLargeStepFails) {
  // P/500 is twice the scenario's step: the leapfrog's phase error is four times larger and
  // over the threshold, so the check fails (exit 1) on closure_error and energy_drift.
  const fs::path dir = scratch_dir(), coarse_out = dir / "coarse", fine_out = dir / "fine";
  ASSERT_EQ(run_scenario(scenario("kepler.yaml"), coarse_out, {dt_set(500)}).exit_code, 0);
  ASSERT_EQ(run_scenario(scenario("kepler.yaml"), fine_out, {dt_set(1000)}).exit_code, 0);
  const Verified coarse = verify("kepler", coarse_out), fine = verify("kepler", fine_out);
  EXPECT_EQ(coarse.result.exit_code, 1) << coarse.result.out << coarse.result.err;
  EXPECT_FALSE(metric(coarse, "closure_error").value("passed", true));
  EXPECT_FALSE(metric(coarse, "energy_drift").value("passed", true));
  EXPECT_TRUE(metric(coarse, "angular_momentum_drift").value("passed", false)) << "kept exactly at any step";
  EXPECT_EQ(fine.result.exit_code, 0) << fine.result.out << fine.result.err;
  const double order = std::log2(value(coarse, "closure_error") / value(fine, "closure_error"));
  const double energy_order = std::log2(value(coarse, "energy_drift") / value(fine, "energy_drift"));
  std::printf("Kepler closure error %.4g (P/500), %.4g (P/1000): order %.3f; energy drift order %.3f\n",
              value(coarse, "closure_error"), value(fine, "closure_error"), order, energy_order);
  EXPECT_NEAR(order, 2.0, 0.05);
  EXPECT_NEAR(energy_order, 2.0, 0.05);
  // The table printed without --json names the failing metrics.
  const CommandResult table = run_cli({"verify", "kepler", coarse_out.string()});
  EXPECT_EQ(table.exit_code, 1);
  EXPECT_NE(table.out.find("kepler: FAILED (closure_error, energy_drift)"), std::string::npos) << table.out;
}

TEST(GravityChecks, KeplerRefusesAnEndTimeThatIsNotAWholeNumberOfPeriods) {
  const fs::path out = scratch_dir() / "kepler";
  char end[64];
  std::snprintf(end, sizeof end, "run.end_time=%.12g s", 2.4 * kKeplerPeriod);
  ASSERT_EQ(run_scenario(scenario("kepler.yaml"), out, {end}).exit_code, 0);
  expect_refusal("kepler", out, " s is 2.4 periods of the orbit (P = 2 pi sqrt(a^3 / (G (m1 + m2))) = ");
  // The suggestion is the nearest whole number of periods.
  expect_refusal("kepler", out, "set run.end_time = 604992.79208");
  expect_refusal("kepler", out, "(2 P)");
}

TEST(GravityChecks, KeplerRefusesARunThatStoppedEarly) {
  const fs::path out = scratch_dir() / "kepler";
  ASSERT_EQ(run_scenario(scenario("kepler.yaml"), out, {"run.max_steps=50"}).exit_code, 0);
  expect_refusal("kepler", out, "is at t = ");
  expect_refusal("kepler", out, "not at run.end_time = 3024963.96043 s: did the run stop early (run.max_steps)?");
}

TEST(GravityChecks, KeplerRefusesBodiesThatAreNotPointMasses) {
  const fs::path out = scratch_dir() / "kepler";
  ASSERT_EQ(run_scenario(scenario("kepler.yaml"), out, {"bodies.secondary.count=8", "run.max_steps=0"}).exit_code, 0);
  expect_refusal("kepler", out, "body 'secondary' has 8 nodes");
  expect_refusal("kepler", out, "a point mass is one node: set bodies.secondary.count: 1");
}

TEST(GravityChecks, KeplerRefusesAnUnboundPairAndAnotherNumberOfBodies) {
  const fs::path dir = scratch_dir();
  const fs::path unbound = dir / "unbound";
  ASSERT_EQ(run_scenario(scenario("kepler.yaml"), unbound, {"bodies.secondary.velocity=[0, 100 m/s, 0]", "run.max_steps=0"})
                .exit_code,
            0);
  expect_refusal("kepler", unbound, "bodies 'primary' and 'secondary' are not bound");
  expect_refusal("kepler", unbound, "escape speed");

  const fs::path sphere = dir / "sphere";
  ASSERT_EQ(run_scenario(scenario("sphere_potential.yaml"), sphere).exit_code, 0);
  expect_refusal("kepler", sphere,
                 "a Kepler run has two bodies, each a point mass (count: 1); " + (sphere / "resolved.yaml").string() +
                     " has 4 ('sphere', 'probe_x', 'probe_y', 'probe_z')");
}

// ---------------------------------------------------------------------------------------------
// The potential of a uniform sphere

TEST(GravityChecks, SpherePotentialMatchesTheAnalyticPotentialInsideAndOut) {
  const fs::path out = scratch_dir() / "sphere";
  ASSERT_EQ(run_scenario(scenario("sphere_potential.yaml"), out).exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "snapshot_0001.h5")) << "max_steps: 0 writes the t = 0 snapshot only";
  const Verified v = verify("sphere-potential", out);
  EXPECT_EQ(v.result.exit_code, 0) << v.result.out << v.result.err;
  EXPECT_EQ(value(v, "sphere_nodes"), 4224.0);
  EXPECT_EQ(value(v, "probes"), 3.0);
  EXPECT_LT(value(v, "rms_rel_error"), 1e-2);
  EXPECT_LT(value(v, "max_rel_error"), 1.2e-2);
  EXPECT_LT(value(v, "probe_max_rel_error"), 1e-3);
  // The lattice sum lacks each node's own mass: the potential is shallower than the continuum's.
  EXPECT_GT(value(v, "mean_rel_offset"), 0.0);
}

TEST(GravityChecks, SpherePotentialErrorFallsWithResolution) {
  // 40 nodes across (33,552 nodes, one direct sum): spacing halved, error about a quarter.
  const fs::path out = scratch_dir() / "sphere40";
  ASSERT_EQ(run_scenario(scenario("sphere_potential.yaml"), out,
                         {"bodies.sphere.nodes_across=40", "physics.gravity.softening=25 km"})
                .exit_code,
            0);
  const Verified v = verify("sphere-potential", out);
  EXPECT_EQ(v.result.exit_code, 0) << v.result.out << v.result.err;
  EXPECT_LT(value(v, "rms_rel_error"), 2.5e-3);
  EXPECT_LT(value(v, "probe_max_rel_error"), 1.5e-4);
}

TEST(GravityChecks, SpherePotentialOfTheColdCollapseSphere) {
  // The cold collapse's sphere (no probes) at its start.
  const fs::path out = scratch_dir() / "cold_collapse";
  ASSERT_EQ(run_scenario(source_path("scenarios/verification/cold_collapse.yaml"), out, {"run.max_steps=0"}).exit_code, 0);
  const Verified v = verify("sphere-potential", out);
  EXPECT_EQ(v.result.exit_code, 0) << v.result.out << v.result.err;
  EXPECT_EQ(value(v, "probes"), 0.0);
  EXPECT_LT(value(v, "rms_rel_error"), 1e-2);
}

TEST(GravityChecks, SpherePotentialRefusesOtherSetups) {
  const fs::path dir = scratch_dir();
  const fs::path kepler = dir / "kepler";
  ASSERT_EQ(run_scenario(scenario("kepler.yaml"), kepler, {"run.max_steps=0"}).exit_code, 0);
  expect_refusal("sphere-potential", kepler, "has no body of more than one node (bodies: 'primary', 'secondary')");

  const fs::path two = dir / "two_spheres";
  ASSERT_EQ(run_scenario(scenario("sphere_potential.yaml"), two, {"bodies.probe_x.count=8"}).exit_code, 0);
  expect_refusal("sphere-potential", two,
                 "bodies 'sphere' and 'probe_x' both have several nodes; other bodies may only be point-mass probes");

  const fs::path profiled = dir / "profiled";
  ASSERT_EQ(run_scenario(scenario("sphere_potential.yaml"), profiled, {"bodies.sphere.profile=power-law"}).exit_code, 0);
  expect_refusal("sphere-potential", profiled,
                 "body 'sphere' has a density profile (bodies.sphere.profile); the check's reference is a uniform sphere");

  const fs::path hydro = dir / "hydro";
  ASSERT_EQ(run_scenario(scenario("tillotson_static.yaml"), hydro, {"run.max_steps=0"}).exit_code, 0);
  expect_refusal("sphere-potential", hydro, "has no physics.gravity");
}

// ---------------------------------------------------------------------------------------------
// ParticleIDs

namespace {

// The first snapshot of a run must match the reference's particle for particle, bit for bit.
void expect_same_particles(const verification::Snapshot& a, const verification::Snapshot& b) {
  ASSERT_EQ(a.size(), b.size()) << a.path << " / " << b.path;
  ASSERT_EQ(a.id.size(), a.size());
  ASSERT_EQ(b.id.size(), b.size());
  std::size_t different = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    bool same = a.id[i] == b.id[i] && a.body[i] == b.body[i] && a.mass[i] == b.mass[i];
    for (int k = 0; k < 3; ++k) same = same && a.position[k][i] == b.position[k][i] && a.velocity[k][i] == b.velocity[k][i];
    if (!same && different++ < 5)
      ADD_FAILURE() << "row " << i << ": id " << a.id[i] << " at (" << a.position[0][i] << ", " << a.position[1][i]
                    << ", " << a.position[2][i] << ") in " << a.path << ", id " << b.id[i] << " at (" << b.position[0][i]
                    << ", " << b.position[1][i] << ", " << b.position[2][i] << ") in " << b.path;
  }
  EXPECT_EQ(different, 0u);
}

verification::Snapshot first_snapshot(const fs::path& out) { return verification::read_snapshot(out / "snapshot_0000.h5"); }

}  // namespace

TEST(ParticleIDs, StableAcrossRunsAndThreadCounts) {
  // Four bodies (a sphere and three probes): the same scenario run three times, on 1 and 2
  // threads, and once more from the first run's resolved.yaml.
  const fs::path file = scenario("sphere_potential.yaml");
  const fs::path dir = scratch_dir();
  const fs::path one = dir / "threads1", two = dir / "threads2", again = dir / "again", resolved = dir / "resolved";
  ASSERT_EQ(run_scenario(file, one, {}, {"--threads", "1"}).exit_code, 0);
  ASSERT_EQ(run_scenario(file, two, {}, {"--threads", "2"}).exit_code, 0);
  ASSERT_EQ(run_scenario(file, again, {}, {"--threads", "2"}).exit_code, 0);
  const CommandResult rerun = run_scenario(one / "resolved.yaml", resolved, {}, {"--threads", "2"});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;

  const verification::Snapshot ref = first_snapshot(one);
  for (const fs::path& other : {two, again, resolved}) expect_same_particles(ref, first_snapshot(other));

  // The IDs are 1..N, body by body in the scenario's order, each body's nodes in placer order.
  std::set<std::int64_t> ids(ref.id.begin(), ref.id.end());
  EXPECT_EQ(ids.size(), ref.size());
  EXPECT_EQ(*ids.begin(), 1);
  EXPECT_EQ(*ids.rbegin(), static_cast<std::int64_t>(ref.size()));
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_EQ(ref.id[i], static_cast<std::int64_t>(i) + 1);
    if (i > 0) EXPECT_GE(ref.body[i], ref.body[i - 1]);
  }
  ASSERT_EQ(ref.size(), 4224u + 3u);
  EXPECT_EQ(ref.body[4224], 1);  // probe_x, at (1500 km, 0, 0)
  EXPECT_EQ(ref.position[0][4224], 1.5e6);
  EXPECT_EQ(ref.body[4226], 3);  // probe_z, at (0, 0, 4000 km)
  EXPECT_EQ(ref.position[2][4226], 4.0e6);
}

TEST(ParticleIDs, KeepTheirParticlesThroughARun) {
  // The cold collapse for a few steps on 1 and 2 threads: the last snapshots hold the same IDs,
  // and a particle's ID still names the same particle (each body's nodes start where they were
  // placed; after 5 steps of a cold collapse none has moved by more than a small fraction of
  // the spacing).
  const fs::path file = source_path("scenarios/verification/cold_collapse.yaml");
  const fs::path dir = scratch_dir(), one = dir / "threads1", two = dir / "threads2";
  ASSERT_EQ(run_scenario(file, one, {"run.max_steps=5"}, {"--threads", "1"}).exit_code, 0);
  ASSERT_EQ(run_scenario(file, two, {"run.max_steps=5"}, {"--threads", "2"}).exit_code, 0);
  expect_same_particles(first_snapshot(one), first_snapshot(two));
  const auto last_one = verification::read_snapshot(verification::snapshot_files(one).back());
  const auto last_two = verification::read_snapshot(verification::snapshot_files(two).back());
  EXPECT_GT(last_one.time, 0.0);
  ASSERT_EQ(last_one.size(), last_two.size());
  const auto first = first_snapshot(one);
  std::map<std::int64_t, std::size_t> row_of;
  for (std::size_t i = 0; i < first.size(); ++i) row_of[first.id[i]] = i;
  double worst_two = 0.0, worst_moved = 0.0;
  std::map<std::int64_t, std::size_t> row_two;
  for (std::size_t i = 0; i < last_two.size(); ++i) row_two[last_two.id[i]] = i;
  for (std::size_t i = 0; i < last_one.size(); ++i) {
    const auto it = row_two.find(last_one.id[i]);
    ASSERT_NE(it, row_two.end()) << "id " << last_one.id[i] << " is missing from the 2-thread run";
    const std::size_t j = it->second, k = row_of.at(last_one.id[i]);
    for (int c = 0; c < 3; ++c) {
      worst_two = std::max(worst_two, std::abs(last_one.position[c][i] - last_two.position[c][j]));
      worst_moved = std::max(worst_moved, std::abs(last_one.position[c][i] - first.position[c][k]));
    }
  }
  const double spacing = 1.0e5;  // 2000 km / 20 nodes
  EXPECT_LT(worst_two, 1e-9 * spacing) << "the same particle on 1 and 2 threads";
  EXPECT_LT(worst_moved, 0.1 * spacing) << "an ID that moved further than any particle can in 5 steps";
}
