// Stability at the extremes (issue 8, item 3). Each scenario in tests/extremes/ is run here and
// must either finish with finite fields and conservation within the bound stated beside each
// check, or stop with a clear diagnostic: the particle (index and id), field, step, time and
// value, the last good snapshot kept on disk, exit code 1 and the manifest saying why. Each
// scenario file says what it tests and what to expect. The Extremes.Guard* tests drive the
// scheduler's per-step guard (core/runtime/src/scheduler.cpp, check_state) with a hydro solver that
// wraps the real SPH and breaks one value of one particle at one step.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <omp.h>

#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/scheduler.hpp"
#include "ejecta/core/simulation.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/hydro.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta::test;
namespace core = ejecta::core;
namespace sdk = ejecta::sdk;
namespace io = ejecta::io;
namespace verification = ejecta::core::verification;
using json = nlohmann::json;

namespace {

constexpr double kIceRho0 = 917.0;    // Benz & Asphaug (1999) ice, the `ice` preset
constexpr double kIceUcv = 3.04e6;    // its u_cv [J/kg]
constexpr double kIceUiv = 7.73e5;    // its u_iv [J/kg]

struct ExtremeRun {
  fs::path out;
  CommandResult result;
  double wall_seconds = 0;
};

// Runs tests/extremes/NAME.yaml into `out` (default: the test's scratch folder, emptied), on one
// thread (ctest runs two tests at once on 2 cores).
ExtremeRun run_extreme(const std::string& name, const std::vector<std::string>& sets = {}, fs::path out = {}) {
  ExtremeRun r;
  r.out = out.empty() ? scratch_dir() / "out" : out;
  std::vector<std::string> args{"run", source_path("tests/extremes/" + name + ".yaml").string(), "--out",
                                r.out.string(), "--quiet", "--threads", "1"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const auto t0 = std::chrono::steady_clock::now();
  r.result = run_cli(args);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

json manifest_of(const fs::path& out) { return json::parse(read_text(out / "manifest.json")); }

// A finished run: exit 0, the manifest says so, ended at end_time. Each extreme is kept to a few
// seconds so the whole suite stays within ~90 s on 2 cores.
void expect_finished(const ExtremeRun& r) {
  ASSERT_EQ(r.result.exit_code, 0) << show(r.result);
  const json m = manifest_of(r.out);
  EXPECT_EQ(m["status"], "finished");
  EXPECT_EQ(m["end"]["reason"], "end_time");
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(r.wall_seconds, 30.0) << "an extreme scenario must stay small";
#endif
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Every snapshot of the run, each checked: every field it holds is finite, and with hydro the
// density and smoothing length are positive.
std::vector<verification::Snapshot> checked_snapshots(const fs::path& out) {
  std::vector<verification::Snapshot> snaps;
  for (const auto& f : verification::snapshot_files(out)) {
    snaps.push_back(verification::read_snapshot(f));
    const auto& s = snaps.back();
    const std::string where = f.filename().string();
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(all_finite(s.position[k])) << where << ": Coordinates";
      EXPECT_TRUE(all_finite(s.velocity[k])) << where << ": Velocities";
    }
    for (const auto& [data, name] :
         {std::pair{&s.mass, "Masses"}, {&s.density, "Densities"}, {&s.pressure, "Pressures"},
          {&s.internal_energy, "InternalEnergies"}, {&s.sound_speed, "SoundSpeeds"},
          {&s.smoothing_length, "SmoothingLengths"}, {&s.potential, "Potentials"}})
      EXPECT_TRUE(all_finite(*data)) << where << ": " << name;
    for (double v : s.density) EXPECT_GT(v, 0.0) << where << ": Densities";
    for (double v : s.smoothing_length) EXPECT_GT(v, 0.0) << where << ": SmoothingLengths";
  }
  return snaps;
}

// Largest change since t = 0 over every row of diagnostics.csv: total energy, |momentum| and
// |angular momentum|.
struct Drifts {
  double energy = 0, momentum = 0, angular_momentum = 0;
  double e_kin0 = 0, e_int0 = 0, e_pot0 = 0, l0 = 0;
  std::size_t rows = 0;
};
Drifts drifts_of(const fs::path& out) {
  const auto d = verification::read_diagnostics(out / "diagnostics.csv");
  const auto e = d.column("e_tot"), px = d.column("px"), py = d.column("py"), pz = d.column("pz");
  const auto lx = d.column("lx"), ly = d.column("ly"), lz = d.column("lz");
  Drifts r;
  r.rows = e.size();
  if (e.empty()) return r;
  r.e_kin0 = d.column("e_kin")[0], r.e_int0 = d.column("e_int")[0], r.e_pot0 = d.column("e_pot")[0];
  r.l0 = std::hypot(lx[0], ly[0], lz[0]);
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_TRUE(std::isfinite(e[i])) << "diagnostics.csv row " << i << ": e_tot";
    r.energy = std::max(r.energy, std::abs(e[i] - e[0]));
    r.momentum = std::max(r.momentum, std::hypot(px[i] - px[0], py[i] - py[0], pz[i] - pz[0]));
    r.angular_momentum = std::max(r.angular_momentum, std::hypot(lx[i] - lx[0], ly[i] - ly[0], lz[i] - lz[0]));
  }
  return r;
}

// sum m |v| of a snapshot: the momentum scale of a scene whose total momentum is zero.
double momentum_scale(const verification::Snapshot& s) {
  double sum = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    sum += s.mass[i] * std::hypot(s.velocity[0][i], s.velocity[1][i], s.velocity[2][i]);
  return sum;
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// A measured value in the test report (--gtest_output=json), to 3 significant digits.
void record(const char* key, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  testing::Test::RecordProperty(key, text);
}

// The LS12 regime the scaling law gives a collision of ice bodies (ejecta scaling ls12 --json).
std::string ls12_regime(const std::string& target_radius, const std::string& impactor_radius,
                        const std::string& velocity) {
  const auto r = run_cli({"scaling", "ls12", "--target-radius", target_radius, "--impactor-radius", impactor_radius,
                          "--density", "917", "--velocity", velocity, "--json"});
  EXPECT_EQ(r.exit_code, 0) << show(r);
  if (r.exit_code != 0) return {};
  const json j = json::parse(r.out);
  record("ls12_q_over_q_star", j.at("q_over_q_star").get<double>());
  return j.at("regime").get<std::string>();
}

// An impact extreme: finished, finite, and energy and momentum drifts against the impact's
// kinetic energy (the centre-of-momentum frame's e_kin at t = 0) and the bodies' momentum
// (sum m |v| at t = 0, twice the impactor's in that frame).
struct ImpactMeasures {
  double energy_drift = 0, momentum_drift = 0, angular_drift = 0;
  std::vector<verification::Snapshot> snaps;
};
ImpactMeasures measure_impact(const ExtremeRun& r) {
  ImpactMeasures m;
  m.snaps = checked_snapshots(r.out);
  const Drifts d = drifts_of(r.out);
  EXPECT_GT(d.rows, 10u);
  EXPECT_GT(d.e_kin0, 0.0);
  m.energy_drift = d.energy / d.e_kin0;
  m.momentum_drift = d.momentum / momentum_scale(m.snaps.front());
  m.angular_drift = d.l0 > 0 ? d.angular_momentum / d.l0 : 0.0;
  record("energy_drift_over_impact_energy", m.energy_drift);
  record("momentum_drift_over_sum_m_v", m.momentum_drift);
  record("angular_momentum_drift", m.angular_drift);
  return m;
}

// Largest specific internal energy at the end, as a multiple of u_cv (the shock's heating).
double max_u_over_ucv(const verification::Snapshot& s) { return max_of(s.internal_energy) / kIceUcv; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Impacts at the extremes of speed and angle.

TEST(Extremes, ImpactAt50KmPerSecondIsSuperCatastrophicAndConserves) {
  EXPECT_EQ(ls12_regime("500km", "250km", "50km/s"), "super-catastrophic");
  const auto r = run_extreme("impact-50kms");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto m = measure_impact(r);
  // Measured 1.4e-4 of the impact's kinetic energy, as the quickstart at 3 km/s (1.1e-4): the
  // leapfrog's and the tree's error through the shock. 2e-3 (the quickstart's bound) catches a
  // lost du/dt term or viscous heating of the wrong sign, both of the order of e_kin itself.
  EXPECT_LT(m.energy_drift, 2e-3);
  // SPH pair forces conserve momentum exactly; the octree's gravity is not antisymmetric, but
  // gravity is a small part of the impulse at this speed: measured 3e-9 of sum m |v| (twice the
  // impactor's momentum in this frame); 1e-5 catches a one-sided hydro force.
  EXPECT_LT(m.momentum_drift, 1e-5);
  // Super-catastrophic: every node beyond incipient vaporisation u_iv = 0.773 MJ/kg (measured u
  // from 1.1 u_cv to 180 u_cv).
  EXPECT_GT(min_of(m.snaps.back().internal_energy), kIceUiv) << "every node vaporising";
  EXPECT_GT(max_u_over_ucv(m.snaps.back()), 100.0);
}

TEST(Extremes, ImpactAt100KmPerSecondIsSuperCatastrophicAndConserves) {
  EXPECT_EQ(ls12_regime("500km", "250km", "100km/s"), "super-catastrophic");
  const auto r = run_extreme("impact-100kms");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto m = measure_impact(r);
  EXPECT_LT(m.energy_drift, 2e-3);    // measured 1.1e-4; the bounds as at 50 km/s
  EXPECT_LT(m.momentum_drift, 1e-5);  // measured 4e-10
  EXPECT_GT(min_of(m.snaps.back().internal_energy), kIceUiv) << "every node vaporising";  // measured 3.9 u_cv
  EXPECT_GT(max_u_over_ucv(m.snaps.back()), 500.0);  // measured 790
}

TEST(Extremes, GrazingImpactAt80DegreesConservesAngularMomentum) {
  const auto r = run_extreme("grazing-80deg");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto m = measure_impact(r);
  // As the quickstart (2e-3 there): a glancing blow is no harder (measured 1.3e-5).
  EXPECT_LT(m.energy_drift, 2e-3);
  // Gravity dominates the momentum exchange of a slow pass, so the octree's force asymmetry
  // shows: measured 4.8e-6 of sum m |v|; 1e-4 catches a one-sided force.
  EXPECT_LT(m.momentum_drift, 1e-4);
  // The pass carries a large orbital angular momentum; SPH pair forces conserve it exactly and
  // the tree to its force error: measured 4.1e-6; 1e-4 catches a torque from a one-sided force.
  EXPECT_LT(m.angular_drift, 1e-4);
}

TEST(Extremes, BodiesTouchingAtRestMergeAndConserve) {
  const auto r = run_extreme("touching-at-rest");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto snaps = checked_snapshots(r.out);
  const Drifts d = drifts_of(r.out);
  ASSERT_GT(d.rows, 10u);
  EXPECT_EQ(d.e_kin0, 0.0) << "both bodies start at rest";
  ASSERT_LT(d.e_pot0, 0.0);
  // No impact energy to compare with: the scale is the binding energy |E_pot(0)|. Measured
  // 7.4e-6; 1e-4 catches a broken exchange between potential and kinetic energy in the fall
  // (the bodies gain 5e-3 |E_pot(0)| of kinetic energy by the end).
  record("energy_drift_over_potential_energy", d.energy / -d.e_pot0);
  EXPECT_LT(d.energy / -d.e_pot0, 1e-4);
  // Momentum against the small body's at the mutual escape speed, the speed the fall reaches.
  const json manifest = manifest_of(r.out);
  const double m_big = manifest["bodies"][0]["mass"].get<double>();
  const double m_small = manifest["bodies"][1]["mass"].get<double>();
  const double v_esc = std::sqrt(2 * sdk::constants::G * (m_big + m_small) / 750e3);
  // Measured 7e-5: the octree's force asymmetry over a gravity time.
  record("momentum_drift_over_small_body_momentum", d.momentum / (m_small * v_esc));
  EXPECT_LT(d.momentum, 1e-3 * m_small * v_esc);
  // They fall together: the small body's centre moves towards the big one's.
  auto centre_x = [](const verification::Snapshot& s, std::int64_t body) {
    double mx = 0, m = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.body[i] == body) mx += s.mass[i] * s.position[0][i], m += s.mass[i];
    return mx / m;
  };
  const double gap0 = centre_x(snaps.front(), 1) - centre_x(snaps.front(), 0);
  const double gap1 = centre_x(snaps.back(), 1) - centre_x(snaps.back(), 0);
  EXPECT_NEAR(gap0, 750e3, 30e3);
  EXPECT_LT(gap1, 0.8 * gap0) << "gravity pulls the bodies together (measured 750 -> 563 km)";
}

TEST(Extremes, NodesEscapingTo1000TargetRadiiHoldHmaxAndTheDensityFloor) {
  const auto r = run_extreme("escape-1000-radii");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto snaps = checked_snapshots(r.out);
  const Drifts d = drifts_of(r.out);
  ASSERT_GT(d.e_int0, 0.0);
  // The blast turns internal into kinetic energy, gravity is negligible: measured 7.6e-4 of
  // the initial internal energy, where the floors (which raise rho without work) and the
  // leapfrog through the first violent steps leave their error; 5e-3 catches a lost P dV term.
  record("energy_drift_over_internal_energy", d.energy / d.e_int0);
  EXPECT_LT(d.energy / d.e_int0, 5e-3);
  const auto& s = snaps.back();
  ASSERT_TRUE(s.has_scene);
  // h_max = h_max_factor (2 here) x the smallest initial node spacing; the floor
  // rho_min = m / h_max^3 (seed A4). Both must hold for every node however far it has gone.
  const double h_max = 2.0 * s.scene.spacing, radius = 100e3;
  std::size_t at_caps = 0, beyond = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double rho_min = s.mass[i] / (h_max * h_max * h_max);
    EXPECT_LE(s.smoothing_length[i], h_max * (1 + 1e-12)) << "node index " << i;
    EXPECT_GE(s.density[i], rho_min * (1 - 1e-12)) << "node index " << i;
    at_caps += s.smoothing_length[i] >= h_max * (1 - 1e-12) && s.density[i] <= rho_min * (1 + 1e-12);
    beyond += std::hypot(s.position[0][i], s.position[1][i], s.position[2][i]) > 1000 * radius;
  }
  record("nodes_beyond_1000_radii", static_cast<double>(beyond));
  record("nodes_at_h_max_and_the_floor", static_cast<double>(at_caps));
  // Measured: 126 of the 156 nodes beyond 1000 radii, 48 of them on both caps.
  EXPECT_GT(beyond, s.size() / 2) << "the cloud must have gone past 1000 radii";
  EXPECT_GT(at_caps, s.size() / 5) << "the outer nodes end on both caps";
}

// ---------------------------------------------------------------------------------------------
// The Tillotson EOS far from rho0 and far above u_cv.

namespace {
// `ejecta eos tillotson --preset ice` at one state: P, c_s and the regime.
json eos_state(double rho, double u) {
  auto text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  const auto r = run_cli({"eos", "tillotson", "--preset", "ice", "--rho", text(rho), "--u", text(u), "--json"});
  EXPECT_EQ(r.exit_code, 0) << show(r);
  return r.exit_code == 0 ? json::parse(r.out) : json{};
}

// A hydro-only extreme: energy is kinetic + internal, conserved by the SPH pair sums to the
// leapfrog's error; momentum to round-off (every pair term is antisymmetric).
void expect_hydro_conservation(const ExtremeRun& r, const std::vector<verification::Snapshot>& snaps) {
  const Drifts d = drifts_of(r.out);
  ASSERT_GT(d.rows, 10u);
  ASSERT_GT(d.e_int0, 0.0);
  record("energy_drift_over_internal_energy", d.energy / d.e_int0);
  // 5e-3 of the initial internal energy: measured 4.6e-4 (1000 u_cv), 1.6e-3 (vacuum) and
  // 1.7e-3 (20 rho0), the leapfrog's error at Courant 0.3 through the first violent steps of a
  // release into vacuum; a missing P dV term would move the total by e_int itself.
  EXPECT_LT(d.energy / d.e_int0, 5e-3);
  const double scale = momentum_scale(snaps.back());
  ASSERT_GT(scale, 0.0);
  record("momentum_drift_over_sum_m_v", d.momentum / scale);
  EXPECT_LT(d.momentum, 1e-12 * scale);
}
}  // namespace

TEST(Extremes, TillotsonDownTo1e6BelowRho0InAVacuumExpansion) {
  // The EOS itself, at the density the run reaches: finite, and the ideal-gas limit a rho u.
  const double rho = 1e-6 * kIceRho0, u = 3e7;
  const json st = eos_state(rho, u);
  ASSERT_TRUE(st.contains("pressure")) << st.dump();
  EXPECT_EQ(st["regime"], "expanded");
  EXPECT_NEAR(st["pressure"].get<double>() / (0.3 * rho * u), 1.0, 1e-9);
  EXPECT_GT(st["sound_speed"].get<double>(), 0.0);

  const auto r = run_extreme("eos-vacuum-expansion");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto snaps = checked_snapshots(r.out);
  // Summed densities at t = 0: rho0 inside, less at the faces and corners (kernels reach out).
  EXPECT_NEAR(max_of(snaps.front().density), kIceRho0, 1e-2 * kIceRho0);
  const double rho_end = max_of(snaps.back().density);
  record("max_density_at_end_over_rho0", rho_end / kIceRho0);  // measured 1.1e-7
  EXPECT_LT(rho_end, 1e-6 * kIceRho0) << "the whole cube must have expanded below 1e-6 rho0";
  // Above the floor m / h_max^3 (h_max = 1000 km): the density is the gas's, not the floor's.
  const double floor = snaps.back().mass[0] / std::pow(1000e3, 3);
  EXPECT_GT(min_of(snaps.back().density), 10 * floor);
  for (double p : snaps.back().pressure) EXPECT_GE(p, 0.0);
  expect_hydro_conservation(r, snaps);
}

TEST(Extremes, TillotsonUpTo20Rho0InACompressedCube) {
  const double rho = 20 * kIceRho0, u = 2.26e8;
  const json st = eos_state(rho, u);
  ASSERT_TRUE(st.contains("pressure")) << st.dump();
  EXPECT_EQ(st["regime"], "compressed");
  // The isentrope from (rho0, 0) reaches 5.23 TPa at 20 rho0 (integrated with the EOS's P_c).
  EXPECT_NEAR(st["pressure"].get<double>(), 5.23e12, 0.02e12);

  const auto r = run_extreme("eos-compressed-20rho0");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto snaps = checked_snapshots(r.out);
  EXPECT_NEAR(max_of(snaps.front().density), 20 * kIceRho0, 1e-9 * kIceRho0);
  EXPECT_NEAR(max_of(snaps.front().pressure), st["pressure"].get<double>(), 1e-9 * st["pressure"].get<double>());
  const double rho_end = max_of(snaps.back().density);
  record("max_density_at_end_over_rho0", rho_end / kIceRho0);  // measured 13.4
  EXPECT_LT(rho_end, 15 * kIceRho0) << "the cube decompresses";
  EXPECT_LT(min_of(snaps.back().density), 1.1 * kIceRho0) << "its outer nodes down to about rho0";
  // The release runs down the isentrope it started on: no node's u may go below 0 (measured
  // 2e5 J/kg at the least; a cold term without its energy would drive u negative).
  for (const auto& snap : snaps) EXPECT_GE(min_of(snap.internal_energy), 0.0) << snap.path;
  expect_hydro_conservation(r, snaps);
}

TEST(Extremes, InternalEnergyUpTo1000UcvBlowsABallApart) {
  const json st = eos_state(kIceRho0, 1000 * kIceUcv);
  ASSERT_TRUE(st.contains("pressure")) << st.dump();
  EXPECT_TRUE(std::isfinite(st["pressure"].get<double>()));

  const auto r = run_extreme("hot-1000-ucv");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto snaps = checked_snapshots(r.out);
  EXPECT_NEAR(max_of(snaps.front().internal_energy), 1000 * kIceUcv, 1e-6 * kIceUcv);
  // Adiabatic expansion turns internal into kinetic energy: the ball must have blown apart.
  const Drifts d = drifts_of(r.out);
  const auto diag = verification::read_diagnostics(r.out / "diagnostics.csv");
  EXPECT_GT(diag.column("e_kin").back(), 0.1 * d.e_int0);  // measured 0.22 after 1 s
  expect_hydro_conservation(r, snaps);
  // h and the density stay within their caps (h_max = 4 node spacings, the A4 floor).
  const auto& s = snaps.back();
  const double h_max = 4.0 * s.scene.spacing;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_LE(s.smoothing_length[i], h_max * (1 + 1e-12));
    EXPECT_GE(s.density[i], s.mass[i] / std::pow(h_max, 3) * (1 - 1e-12));
  }
}

// ---------------------------------------------------------------------------------------------
// The smallest scenes.

TEST(Extremes, ASingleParticleMovesInAStraightLine) {
  const auto r = run_extreme("single-particle");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto snaps = checked_snapshots(r.out);
  ASSERT_EQ(snaps.front().size(), 1u);
  const auto &a = snaps.front(), &b = snaps.back();
  EXPECT_EQ(b.time, 100.0);
  // No neighbour, no force: uniform motion, to the round-off of the sum of the steps.
  EXPECT_NEAR(b.position[0][0] - a.position[0][0], 1e3 * 100.0, 1e-9 * 1e5);
  EXPECT_EQ(b.position[1][0], a.position[1][0]);
  EXPECT_EQ(b.velocity[0][0], 1e3);
  EXPECT_EQ(b.density[0], a.density[0]) << "a lone node keeps its continuity density";
  EXPECT_EQ(b.internal_energy[0], a.internal_energy[0]);
  EXPECT_EQ(b.smoothing_length[0], a.smoothing_length[0]);
}

TEST(Extremes, TwoParticlesBounceAndConserve) {
  const auto r = run_extreme("two-particles");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto snaps = checked_snapshots(r.out);
  ASSERT_EQ(snaps.front().size(), 2u);
  const auto& s = snaps.back();
  const double dx = s.position[0][1] - s.position[0][0], dv = s.velocity[0][1] - s.velocity[0][0];
  EXPECT_GT(dx * dv, 0.0) << "the pair must be separating at the end (it bounced): dx = " << dx << ", dv = " << dv;
  const Drifts d = drifts_of(r.out);
  ASSERT_GT(d.e_kin0, 0.0);
  record("energy_drift_over_kinetic_energy", d.energy / d.e_kin0);
  // Measured 3.9e-4 (the bounce turns most of the kinetic energy into internal energy: 72 % is
  // left as heat by the viscosity); 2e-3 catches a pressure force that does not match du/dt.
  EXPECT_LT(d.energy / d.e_kin0, 2e-3);
  // One pair: every force is exactly antisymmetric (the tree has one leaf: a direct sum), so
  // momentum and angular momentum stay to round-off of sum m |v|.
  const double scale = momentum_scale(snaps.front());
  EXPECT_LT(d.momentum, 1e-12 * scale);
  EXPECT_LT(d.angular_momentum, 1e-12 * scale * 20e3);
}

// ---------------------------------------------------------------------------------------------
// Accuracy knobs at their limits.

TEST(Extremes, CourantFactor1e3TakesTinyStepsWithoutAccumulatingRoundOff) {
  const auto r = run_extreme("courant-1e-3");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto m = measure_impact(r);
  const Drifts d = drifts_of(r.out);
  record("steps", static_cast<double>(d.rows - 1));
  EXPECT_GT(d.rows, 400u) << "a Courant factor of 1e-3 must mean many steps (measured 460)";
  // Measured 4.3e-7 of the impact's kinetic energy and 4.4e-8 of sum m |v|: with tiny steps what
  // is left is the tree's error, and round-off does not pile up; 2e-5 and 1e-5 would catch it.
  EXPECT_LT(m.energy_drift, 2e-5);
  EXPECT_LT(m.momentum_drift, 1e-5);
}

TEST(Extremes, CourantFactor1IsStableButLessAccurate) {
  const auto r = run_extreme("courant-1");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto m = measure_impact(r);
  // Larger steps cost accuracy, not stability: measured 2.2e-3 of the impact's kinetic energy
  // (1.3e-5 at 0.3 in 3 times the steps) and 4.7e-6 of sum m |v|. 2e-2 and 1e-4: a blow-up
  // would not stay within them.
  EXPECT_LT(m.energy_drift, 2e-2);
  EXPECT_LT(m.momentum_drift, 1e-4);
}

TEST(Extremes, OctreeThetaZeroIsRefusedAtItsKey) {
  const auto r = run_extreme("octree-theta-0");
  EXPECT_EQ(r.result.exit_code, 2) << show(r.result);
  // The error points at the key: file:line:column of `theta: 0`.
  const fs::path file = source_path("tests/extremes/octree-theta-0.yaml");
  const std::string text = read_text(file);
  const auto at = text.find("theta: 0");
  ASSERT_NE(at, std::string::npos);
  const auto line = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n') + 1;
  EXPECT_NE(r.result.err.find(file.string() + ":" + std::to_string(line) + ":"), std::string::npos) << r.result.err;
  EXPECT_NE(r.result.err.find("theta"), std::string::npos) << r.result.err;
  EXPECT_FALSE(fs::exists(r.out)) << "nothing runs, nothing is written";
}

TEST(Extremes, OctreeWithTheSmallestThetaIsTheDirectSum) {
  // theta = 1e-6 opens every node: the octree's forces are the direct sum's, to round-off.
  const fs::path dir = scratch_dir();
  const auto octree = run_extreme("octree-theta-0", {"physics.gravity.theta=1e-6", "physics.gravity.inverse_sqrt=exact", "run.max_steps=0"}, dir / "octree");
  ASSERT_EQ(octree.result.exit_code, 0) << show(octree.result);
  const auto direct =
      run_extreme("octree-theta-0", {"physics.gravity={solver: direct}", "run.max_steps=0"}, dir / "direct");
  ASSERT_EQ(direct.result.exit_code, 0) << show(direct.result);
  const auto a = verification::read_snapshot(octree.out / "snapshot_0000.h5");
  const auto b = verification::read_snapshot(direct.out / "snapshot_0000.h5");
  ASSERT_EQ(a.size(), b.size());
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(a.potential[i] - b.potential[i]));
    scale = std::max(scale, std::abs(b.potential[i]));
  }
  record("potential_difference_over_max", worst / scale);
  EXPECT_LT(worst, 1e-12 * scale) << "a different summation order only";  // measured 3e-16
}

TEST(Extremes, OctreeTheta15IsStableButLessAccurate) {
  const auto r = run_extreme("octree-theta-1.5");
  ASSERT_NO_FATAL_FAILURE(expect_finished(r));
  const auto m = measure_impact(r);
  // Measured 5.9e-4 of the impact's kinetic energy, 8.2e-5 of sum m |v| and 1.1e-3 of the
  // angular momentum, against 5.7e-4, 4.4e-6 and 7.7e-5 for the same run at theta = 0.5: a
  // coarse tree costs accuracy (its forces are not antisymmetric), not stability.
  EXPECT_LT(m.energy_drift, 5e-3);
  EXPECT_LT(m.momentum_drift, 1e-3);
  EXPECT_LT(m.angular_drift, 1e-2);
}

// ---------------------------------------------------------------------------------------------
// The per-step guard. A hydro solver wrapping the real SPH (hydro.sph) that, at step
// `fault_step`, after the SPH has computed its rates, sets one value of one particle: a field
// (or a rate, whose closing kick carries it into the evolved field) to nan, 0 or -1. The run
// goes in-process with the CLI's sinks, so the manifest, diagnostics and snapshots are those a
// run would leave.

namespace {

class FaultyHydro final : public sdk::Hydro {
 public:
  FaultyHydro(std::shared_ptr<sdk::Hydro> inner, std::string field, std::int64_t index, std::int64_t step, double value)
      : inner_(std::move(inner)), field_(std::move(field)), index_(index), step_(step), value_(value) {}
  void bind(sdk::HydroBindings b) override { inner_->bind(std::move(b)); }
  std::vector<sdk::EvolvedField> evolved_fields() const override { return inner_->evolved_fields(); }
  void declare_fields(sdk::ParticleStore& s) override { inner_->declare_fields(s); }
  void check_fields(const sdk::ParticleStore& s) const override { inner_->check_fields(s); }
  void setup(sdk::ParticleStore& s, const sdk::SceneInfo& scene) override { inner_->setup(s, scene); }
  void constrain(sdk::ParticleStore& s) override { inner_->constrain(s); }
  double smoothing_length() const override { return inner_->smoothing_length(); }
  std::string drift_velocity() const override { return inner_->drift_velocity(); }
  void compute(sdk::ParticleStore& store, const sdk::StepInfo& step) override {
    inner_->compute(store, step);
    if (step.step != step_) return;
    const auto i = static_cast<std::size_t>(index_);
    if (field_ == sdk::field::acceleration.name) {
      const auto a = store.vec3(field_);
      a.x[i] = a.y[i] = a.z[i] = value_;
    } else {
      store.real(field_)[i] = value_;
    }
  }

 private:
  std::shared_ptr<sdk::Hydro> inner_;
  std::string field_;
  std::int64_t index_, step_;
  double value_;
};

// Registers hydro "faulty" (hydro.sph's parameters plus the fault's) into the loader's registry.
void register_faulty_hydro(core::PluginLoader& loader) {
  ASSERT_TRUE(loader.ensure("hydro", "sph"));
  core::Registry& registry = loader.registry();
  sdk::ParameterSchema schema = registry.require("hydro", "sph").info.schema;
  schema.choice("fault_field", {"acceleration", "mass", "density", "smoothing_length", "density_rate",
                                "internal_energy_rate"},
                "The field to break").required();
  schema.integer("fault_index", "The particle index").required();
  schema.integer("fault_step", "The step whose rates are broken").required();
  schema.choice("fault_value", {"nan", "zero", "minus-one"}, "The value written").required();
  registry.add_component({"hydro", "faulty", "1.0.0", "SPH with one broken value (test)", schema},
                         [&registry](const sdk::Parameters& p) -> std::unique_ptr<sdk::Component> {
                           const std::string& v = p.string("fault_value");
                           const double value = v == "nan"    ? std::numeric_limits<double>::quiet_NaN()
                                                : v == "zero" ? 0.0
                                                              : -1.0;
                           return std::make_unique<FaultyHydro>(registry.create<sdk::Hydro>("sph", p),
                                                                p.string("fault_field"), p.integer("fault_index"),
                                                                p.integer("fault_step"), value);
                         });
}

// A 136-node ball of warm ice (u = 1e6 J/kg) at fixed steps of 1 ms, snapshots every 2 ms: the
// snapshots of steps 0, 2, 4 are on disk when a fault at step 5 stops the run.
const char* kFaultyBall = R"(schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  ball: {material: ice, radius: 10 km, placer: grid, nodes_across: 6, internal_energy: 1e6 J/kg}
physics:
  hydro: {solver: faulty, fault_field: density, fault_index: 7, fault_step: 5, fault_value: nan}
timestep: {dt_max: 1 ms}
run: {end_time: 20 ms}
output: {snapshot_every: 2 ms}
)";

struct GuardRun {
  fs::path out;
  std::string error;         // the RuntimeError's message; empty: the run finished
  std::int64_t id_at_index = -1;  // ParticleIDs of the faulty index, from the first snapshot
};

// Runs kFaultyBall with the given overrides in this process, with the sinks the CLI attaches.
GuardRun run_faulty(const std::vector<std::string>& sets) {
  GuardRun g;
  const fs::path dir = scratch_dir();
  g.out = dir / "out";
  const fs::path file = dir / "ball.yaml";
  std::ofstream(file) << kFaultyBall;
  core::Registry registry;
  core::PluginLoader loader(registry);
  register_faulty_hydro(loader);
  core::ScenarioOptions options;
  options.overrides = sets;
  options.overrides.push_back("output.directory=" + g.out.string());
  core::Scenario scenario = core::load_scenario(file, options, loader);
  core::Simulation sim(std::move(scenario), loader);
  fs::create_directories(g.out);
  io::RunContext ctx{"test_extremes", file.string(), 1, false};
  io::Sinks sinks = io::attach_sinks(sim, ctx);
  core::Scheduler scheduler(sim);
  scheduler.set_run_context(ctx);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);  // as the CLI does for run.threads: ctest runs two tests at once
  try {
    scheduler.run();
  } catch (const sdk::RuntimeError& e) {
    g.error = e.what();
  }
  omp_set_num_threads(threads);
  if (fs::exists(g.out / "snapshot_0000.h5"))
    g.id_at_index = verification::read_snapshot(g.out / "snapshot_0000.h5").id.at(7);
  return g;
}

// What a stopped run leaves: the snapshots up to the last good one (each complete and finite,
// none after it, no temporary file), diagnostics.csv with every good step, and the manifest
// "failed" with the message as its reason.
void expect_stopped_at_step_5(const GuardRun& g) {
  EXPECT_TRUE(fs::exists(g.out / "snapshot_0002.h5"));
  EXPECT_FALSE(fs::exists(g.out / "snapshot_0003.h5")) << "the bad state is not written as a snapshot";
  for (const auto& e : fs::directory_iterator(g.out))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  const auto last = verification::read_snapshot(g.out / "snapshot_0002.h5");
  EXPECT_EQ(last.step, 4);
  EXPECT_EQ(last.size(), 136u);
  EXPECT_TRUE(all_finite(last.density) && all_finite(last.smoothing_length) && all_finite(last.velocity[1]));
  const auto diag = verification::read_diagnostics(g.out / "diagnostics.csv");
  const auto steps = diag.column("step");
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.back(), 4.0) << "diagnostics.csv is flushed with every good step";
  const json m = manifest_of(g.out);
  EXPECT_EQ(m["status"], "failed");
  EXPECT_EQ(m["end"]["reason"], g.error);
  EXPECT_EQ(m["end"]["step"], 5);
}

// The guard's message for index 7 at step 5 (t = 5 ms), the last good snapshot that of step 4.
std::string expected_message(const GuardRun& g, const std::string& what, const std::string& value) {
  return what + " of particle " + std::to_string(g.id_at_index) + " (index 7) at step 5, t = 0.005 s: " + value +
         "; the run stops here; the last good snapshot, snapshot_0002.h5 (step 4, t = 0.004 s), is kept";
}

}  // namespace

TEST(Extremes, GuardNamesANonFiniteDensityAndKeepsTheLastGoodSnapshot) {
  // A NaN density rate: the closing kick makes the density NaN (the A4 floor, a max(), keeps
  // NaN), and with it h. The guard names the density, the cause, not h.
  const auto g = run_faulty({"physics.hydro.fault_field=density_rate"});
  EXPECT_EQ(g.error, expected_message(g, "non-finite density", "nan kg m^-3"));
  expect_stopped_at_step_5(g);
}

TEST(Extremes, GuardNamesANonFiniteVelocityFromABrokenAcceleration) {
  const auto g = run_faulty({"physics.hydro.fault_field=acceleration"});
  EXPECT_EQ(g.error, expected_message(g, "non-finite velocity", "(nan, nan, nan) m s^-1"));
  expect_stopped_at_step_5(g);
}

TEST(Extremes, GuardNamesANonFiniteInternalEnergy) {
  const auto g = run_faulty({"physics.hydro.fault_field=internal_energy_rate"});
  EXPECT_EQ(g.error, expected_message(g, "non-finite internal_energy", "nan m^2 s^-2"));
  expect_stopped_at_step_5(g);
}

TEST(Extremes, GuardNamesANegativeMass) {
  // m = -1 kg: the SPH then ties h to cbrt(m / rho) < 0, clamped to 0; the mass comes first.
  const auto g = run_faulty({"physics.hydro.fault_field=mass", "physics.hydro.fault_value=minus-one"});
  EXPECT_EQ(g.error, expected_message(g, "non-physical mass", "-1 kg (a mass must be >= 0)"));
  expect_stopped_at_step_5(g);
}

TEST(Extremes, GuardNamesANegativeDensity) {
  // With summation density nothing after compute() touches rho: -1 reaches the guard as is.
  const auto g = run_faulty({"physics.hydro.density=summation", "physics.hydro.fault_value=minus-one"});
  EXPECT_EQ(g.error, expected_message(g, "non-physical density", "-1 kg m^-3 (a density must be > 0)"));
  expect_stopped_at_step_5(g);
}

TEST(Extremes, GuardNamesAZeroSmoothingLength) {
  const auto g = run_faulty({"physics.hydro.density=summation", "physics.hydro.fault_field=smoothing_length",
                             "physics.hydro.fault_value=zero"});
  EXPECT_EQ(g.error, expected_message(g, "non-physical smoothing_length", "0 m (a smoothing length must be > 0)"));
  expect_stopped_at_step_5(g);
}

TEST(Extremes, GuardChecksTheInitialStateBeforeTheFirstSnapshot) {
  const auto g = run_faulty({"physics.hydro.fault_step=0", "physics.hydro.fault_field=acceleration"});
  // Before the first kick the broken acceleration itself is what the guard sees.
  EXPECT_NE(g.error.find("non-finite acceleration of particle "), std::string::npos) << g.error;
  EXPECT_NE(g.error.find(" (index 7) at step 0, t = 0 s: (nan, nan, nan) m s^-2; the run stops here; no snapshot "
                         "was written before it"),
            std::string::npos)
      << g.error;
  EXPECT_FALSE(fs::exists(g.out / "snapshot_0000.h5"));
  EXPECT_EQ(manifest_of(g.out)["status"], "failed");
}

TEST(Extremes, GuardLetsAGoodRunFinish) {
  // The same scene with the fault past the end: it runs to the end, and the guard's time is in
  // the manifest's timings (its share is measured, not asserted here: a wall-clock ratio of a
  // few microseconds would flake on a loaded machine; 0.04-0.09 % of the quickstart's run).
  const auto g = run_faulty({"physics.hydro.fault_step=1000"});
  EXPECT_EQ(g.error, "");
  const json m = manifest_of(g.out);
  EXPECT_EQ(m["status"], "finished");
  const json& t = m["timings_s"];
  ASSERT_TRUE(t.contains("guard")) << t.dump();
  EXPECT_GE(t["guard"].get<double>(), 0.0);
  EXPECT_EQ(m["end"]["step"], 20) << "20 steps of 1 ms";
}

TEST(Extremes, AnOverflowingDriftStopsTheCliRunKeepingTheLastGoodSnapshot) {
  // Through the CLI: a node thrown at 1e300 m/s overflows its position to inf in the first
  // 1e10 s step. Exit 1, the message on stderr and in the manifest, snapshot_0000.h5 kept.
  const fs::path dir = scratch_dir();
  const fs::path file = dir / "thrown.yaml";
  std::ofstream(file) << R"(schema_version: 1
bodies:
  rock: {radius: 10 km, density: 3000 kg/m^3, placer: grid, count: 1, velocity: [1e300 m/s, 0, 0]}
timestep: {dt_max: 1e10 s}
run: {end_time: 1e11 s}
output: {snapshot_every: 1e10 s}
)";
  const auto r = run_cli({"run", file.string(), "--out", (dir / "out").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << show(r);
  const std::string message =
      "non-finite position of particle 1 (index 0) at step 1, t = 1e+10 s: (inf, 0, 0) m; the run stops here; the "
      "last good snapshot, snapshot_0000.h5 (step 0, t = 0 s), is kept";
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  const json m = manifest_of(dir / "out");
  EXPECT_EQ(m["status"], "failed");
  EXPECT_NE(m["end"]["reason"].get<std::string>().find(message), std::string::npos) << m.dump(2);
  // The scheduler's report, naming the failing step, is what the manifest keeps: the CLI does
  // not write it again with an empty step.
  EXPECT_EQ(m["end"]["step"], 1) << m.dump(2);
  EXPECT_EQ(m["end"]["time"], 1e10) << m.dump(2);
  EXPECT_TRUE(fs::exists(dir / "out" / "snapshot_0000.h5"));
  EXPECT_FALSE(fs::exists(dir / "out" / "snapshot_0001.h5"));
  const auto s = verification::read_snapshot(dir / "out" / "snapshot_0000.h5");
  EXPECT_EQ(s.velocity[0].at(0), 1e300);
}

// ---------------------------------------------------------------------------------------------
// The same extremes with tensor smoothing (hydro.asph, issue 21).

TEST(Extremes, EveryHydroExtremeRunsWithAsphFiniteAndConservingAsSphDoes) {
  // Each hydro scenario above, run with sph and with --set physics.hydro.solver=asph: the asph
  // run must finish with every field finite (the tensors too: SmoothingLengths = det(H)^(-1/3)
  // > 0) and drift in energy and momentum no more than `factor` times the sph run does, or
  // below round-off. Energy against |K0| + |U0| + |W0|, momentum against the larger sum m |v|
  // of the first and last snapshots (scenes that start at rest have none at t = 0).
  // ASPH's pair forces are antisymmetric, so its momentum drift is the tree's, as sph's. Its
  // energy drift is larger where H jumps to the ideal H at each step's end (no Hamiltonian has
  // that term). Measured, asph / sph: 0.15 (courant-1e-3) to 1.6 on most, 2.8 on the vacuum
  // expansion, 3.9 on the grazing pass, 11 on the two-particle bounce (its one neighbour makes
  // the moment singular). `factor` 20 holds those and catches a term lost.
  const char* cases[] = {"courant-1",        "courant-1e-3",  "eos-compressed-20rho0", "eos-vacuum-expansion",
                         "escape-1000-radii", "grazing-80deg", "hot-1000-ucv",          "impact-100kms",
                         "impact-50kms",      "octree-theta-1.5", "single-particle",    "touching-at-rest",
                         "two-particles"};
  constexpr double factor = 20.0;
  const fs::path base = scratch_dir();
  struct Drift {
    double energy, momentum;
  };
  auto measure = [&](const char* name, const std::string& solver) -> Drift {
    const auto r = run_extreme(name, {"physics.hydro.solver=" + solver}, base / (std::string(name) + "-" + solver));
    expect_finished(r);
    const auto snaps = checked_snapshots(r.out);
    if (snaps.empty()) return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    const Drifts d = drifts_of(r.out);
    const double e_scale = std::abs(d.e_kin0) + std::abs(d.e_int0) + std::abs(d.e_pot0);
    const double p_scale = std::max(momentum_scale(snaps.front()), momentum_scale(snaps.back()));
    return {e_scale > 0 ? d.energy / e_scale : d.energy, p_scale > 0 ? d.momentum / p_scale : d.momentum};
  };
  for (const char* name : cases) {
    SCOPED_TRACE(name);
    const Drift s = measure(name, "sph"), a = measure(name, "asph");
    std::printf("%-22s energy drift sph %.2e asph %.2e (x%.2g), momentum drift sph %.2e asph %.2e\n", name, s.energy,
                a.energy, s.energy > 0 ? a.energy / s.energy : 0.0, s.momentum, a.momentum);
    EXPECT_LE(a.energy, std::max(factor * s.energy, 1e-12));
    EXPECT_LE(a.momentum, std::max(factor * s.momentum, 1e-12));
  }
}
