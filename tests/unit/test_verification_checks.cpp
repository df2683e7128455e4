// The checks of `ejecta verify` (core/tools/src/verification/checks.cpp) on synthetic run folders:
// resolved.yaml, snapshots written by the real snapshot writer (with a non-zero Shift, so the
// reader must subtract it) and diagnostics.csv, built from the reference solutions themselves.
// Each check must pass on the exact answer and fail on a perturbed one; bad folders are input
// errors naming the path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "../../plugins/eos-ideal-gas/ideal_gas_eos.hpp"
#include "ejecta/core/io/snapshot.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/tools/verification/checks.hpp"
#include "ejecta/tools/verification/hugoniot.hpp"
#include "ejecta/tools/verification/riemann.hpp"
#include "ejecta/tools/verification/sedov.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/particles.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
namespace sdk = ejecta::sdk;
namespace core = ejecta::core;
namespace verification = ejecta::core::verification;
using ejecta::test::scratch_dir;

struct Particle {
  double x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, m = 1, rho = 1, p = 1, c = 1;
  std::int64_t id = 0, body = 0;
};

void write_particles(const fs::path& dir, int index, double time, const std::vector<Particle>& ps) {
  sdk::ParticleStore s;
  for (const sdk::FieldSpec* f : std::initializer_list<const sdk::FieldSpec*>{
           &sdk::field::position, &sdk::field::velocity, &sdk::field::mass, &sdk::field::density, &sdk::field::pressure,
           &sdk::field::sound_speed, &sdk::field::smoothing_length, &sdk::field::id, &sdk::field::body})
    s.declare(*f);
  s.resize(ps.size());
  auto pos = s.vec3("position");
  auto vel = s.vec3("velocity");
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Particle& q = ps[i];
    pos.set(i, {q.x, q.y, q.z});
    vel.set(i, {q.vx, q.vy, q.vz});
    s.real("mass")[i] = q.m;
    s.real("density")[i] = q.rho;
    s.real("pressure")[i] = q.p;
    s.real("sound_speed")[i] = q.c;
    s.real("smoothing_length")[i] = 0.01;
    s.integer("id")[i] = q.id;
    s.integer("body")[i] = q.body;
  }
  ejecta::io::SnapshotInfo info;
  info.time = time;
  info.index = index;
  info.box_size = 10.0;
  info.shift[0] = 3.25;  // the reader must take it off again
  info.shift[1] = 1.5;
  info.shift[2] = -0.75;
  char name[32];
  std::snprintf(name, sizeof name, "snapshot_%04d.h5", index);
  ejecta::io::write_snapshot(dir / name, s, info);
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

// diagnostics.csv rows of (e_tot, p, l); the other columns are zero.
void write_diagnostics(const fs::path& dir, const std::vector<std::array<double, 3>>& rows) {
  std::string csv = "step,time,dt,e_kin,e_int,e_pot,e_tot,px,py,pz,lx,ly,lz,limited_by\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    char line[256];
    std::snprintf(line, sizeof line, "%zu,%.17g,0.1,0,0,0,%.17g,%.17g,0,0,0,0,%.17g,courant\n", r, 0.1 * r,
                  rows[r][0], rows[r][1], rows[r][2]);
    csv += line;
  }
  write_text(dir / "diagnostics.csv", csv);
}

struct Checker {
  core::Registry registry;
  core::PluginLoader loader{registry};
  verification::CheckResult operator()(std::string_view problem, const fs::path& dir,
                                       const verification::Tolerances& t = {}) {
    return verification::run_check(problem, dir, loader, t);
  }
};

const verification::Metric& metric(const verification::CheckResult& r, const std::string& name) {
  for (const auto& m : r.metrics)
    if (m.name == name) return m;
  throw std::runtime_error("no metric " + name);
}

std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// ---------------------------------------------------------------------------------------------
// sod

const char* kSodScenario = R"(schema_version: 1
domain: {periodic: xyz, lower: [-1, -0.05, -0.05], upper: [1, 0.05, 0.05]}
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  left: {material: gas, shape: box, size: [1, 0.1, 0.1], position: [-0.5, 0, 0], density: 1, internal_energy: 2.5, placer: grid, nodes_across: 10}
  right: {material: gas, shape: box, size: [1, 0.1, 0.1], position: [0.5, 0, 0], density: 0.125, internal_energy: 2, placer: grid, nodes_across: 5}
run: {end_time: 0.2}
)";

// A line of particles along x carrying the exact solution at t (plus `drho` on the density).
fs::path sod_run(double drho) {
  const fs::path dir = scratch_dir();
  write_text(dir / "resolved.yaml", kSodScenario);
  const verification::ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  auto line = [&](double t) {
    std::vector<Particle> ps;
    for (int i = 0; i < 2000; ++i) {
      Particle q;
      q.x = -1.0 + (i + 0.5) * 0.001;
      q.id = i;
      const verification::GasState w = t > 0 ? exact.sample(q.x / t) : (q.x < 0 ? exact.sample(-1e9) : exact.sample(1e9));
      q.rho = w.rho + (t > 0 ? drho : 0.0);
      q.p = w.p;
      q.vx = w.u;
      ps.push_back(q);
    }
    return ps;
  };
  write_particles(dir, 0, 0.0, line(0.0));
  write_particles(dir, 1, 0.2, line(0.2));
  return dir;
}

TEST(VerifyChecks, SodPassesOnTheExactSolution) {
  Checker check;
  const auto r = check("sod", sod_run(0.0));
  EXPECT_TRUE(r.passed());
  EXPECT_LT(metric(r, "density_l1").value, 1e-12);
  EXPECT_LT(metric(r, "pressure_l1").value, 1e-12);
  EXPECT_LT(metric(r, "velocity_l1").value, 1e-12);
  EXPECT_EQ(metric(r, "density_l1").threshold, 1.5e-2);
  EXPECT_TRUE(metric(r, "pressure_l1").informational());
  EXPECT_EQ(metric(r, "particles_compared").value, 1000.0);  // |x| < 0.5 of 2000 over [-1, 1]
  EXPECT_DOUBLE_EQ(r.time, 0.2);
}

TEST(VerifyChecks, SodFailsOnAPerturbedDensity) {
  Checker check;
  const fs::path dir = sod_run(0.02);
  const auto r = check("sod", dir);
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(metric(r, "density_l1").value, 0.02, 1e-12);
  EXPECT_FALSE(metric(r, "density_l1").passed);
  // ... and passes again with a looser threshold.
  EXPECT_TRUE(check("sod", dir, {{"density_l1", 0.03}}).passed());
  // A narrower window compares fewer particles.
  EXPECT_EQ(metric(check("sod", dir, {{"half_width", 0.25}}), "particles_compared").value, 500.0);
  // Each side of the contact has the same mean error.
  EXPECT_NEAR(metric(r, "density_l1_left_of_contact").value, 0.02, 1e-12);
  EXPECT_NEAR(metric(r, "density_l1_right_of_contact").value, 0.02, 1e-12);
}

TEST(VerifyChecks, SodSplitsTheDensityErrorAtTheContact) {
  // Perturb only the particles right of the contact (x > u* t): the left side's error is 0.
  Checker check;
  const fs::path dir = sod_run(0.0);
  const verification::ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  std::vector<Particle> ps;
  for (int i = 0; i < 2000; ++i) {
    Particle q;
    q.x = -1.0 + (i + 0.5) * 0.001;
    q.id = i;
    const verification::GasState w = exact.sample(q.x / 0.2);
    q.rho = w.rho + (q.x > exact.star_velocity() * 0.2 ? 0.04 : 0.0);
    q.p = w.p;
    q.vx = w.u;
    ps.push_back(q);
  }
  write_particles(dir, 1, 0.2, ps);
  const auto r = check("sod", dir);
  EXPECT_LT(metric(r, "density_l1_left_of_contact").value, 1e-12);
  EXPECT_NEAR(metric(r, "density_l1_right_of_contact").value, 0.04, 1e-12);
  EXPECT_TRUE(metric(r, "density_l1_right_of_contact").informational());
}

TEST(VerifyChecks, BadInputNamesThePath) {
  Checker check;
  const fs::path missing = scratch_dir() / "nowhere";
  EXPECT_NE(input_error([&] { check("sod", missing); }).find(missing.string() + "' does not exist"), std::string::npos);
  const fs::path no_yaml = scratch_dir();
  EXPECT_NE(input_error([&] { check("sod", no_yaml); }).find("resolved.yaml"), std::string::npos);
  write_text(no_yaml / "resolved.yaml", kSodScenario);
  EXPECT_NE(input_error([&] { check("sod", no_yaml); }).find("holds no snapshot"), std::string::npos);
  EXPECT_NE(input_error([&] { check("sodd", no_yaml); }).find("did you mean 'sod'"), std::string::npos);
  const fs::path dir = sod_run(0.0);
  EXPECT_NE(input_error([&] { check("sod", dir, {{"density_l", 1.0}}); }).find("did you mean 'density_l1'"),
            std::string::npos);
  EXPECT_NE(input_error([&] { check("shock", dir); }).find("+u_p and -u_p"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// sedov

// A lattice filling the periodic box [-1, 1)^3 (spacing 0.05) around a blast centred at
// (0.9, 0, 0): the distances must wrap to the nearest image. Density peaks at `peak`.
fs::path sedov_run(double peak, double e_tot_last) {
  const fs::path dir = scratch_dir();
  write_text(dir / "resolved.yaml", R"(schema_version: 1
domain: {periodic: xyz, lower: [-1, -1, -1], upper: [1, 1, 1]}
materials:
  gas: {eos: ideal-gas, gamma: 1.6666666666666667}
bodies:
  gas: {material: gas, shape: box, size: [2, 2, 2], position: [0.9, 0, 0], density: 1, internal_energy: 1e-5, blast_energy: 1, placer: grid, nodes_across: 40}
physics: {hydro: {solver: sph}}
run: {end_time: 0.05}
)");
  auto lattice = [&](bool shocked) {
    std::vector<Particle> ps;
    const int n = 40;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          Particle q;
          q.x = -1.0 + (i + 0.5) * 0.05, q.y = -1.0 + (j + 0.5) * 0.05, q.z = -1.0 + (k + 0.5) * 0.05;
          q.id = (i * n + j) * n + k;
          double dx = q.x - 0.9;
          if (dx < -1.0) dx += 2.0;
          const double r = std::sqrt(dx * dx + q.y * q.y + q.z * q.z);
          q.rho = shocked ? 1.0 + 3.0 * std::exp(-std::pow((r - peak) / 0.08, 2)) : 1.0;
          ps.push_back(q);
        }
    return ps;
  };
  write_particles(dir, 0, 0.0, lattice(false));
  write_particles(dir, 1, 0.05, lattice(true));
  write_diagnostics(dir, {{{10.0, 0, 0}}, {{10.0 + 1e-4, 0, 0}}, {{e_tot_last, 0, 0}}});
  return dir;
}

TEST(VerifyChecks, SedovPassesWhenThePeakIsAtTheSedovRadius) {
  Checker check;
  const double R = verification::sedov_shock_radius(1.0, 1.0, 0.05);  // 0.3475 m
  const auto r = check("sedov", sedov_run(R, 10.0));
  EXPECT_TRUE(r.passed()) << metric(r, "shock_radius").value << " vs " << R;
  // Bins one spacing (0.05 m) wide: the parabola finds the peak to about a tenth of a bin.
  EXPECT_LT(metric(r, "shock_radius_rel_error").value, 0.02);
  EXPECT_NEAR(metric(r, "shock_radius_exact").value, R, 1e-15);
  EXPECT_NEAR(metric(r, "bin_width").value, 0.05, 1e-12);  // (8 m^3 / 64000)^(1/3)
  EXPECT_NEAR(metric(r, "energy_drift").value, 1e-5, 1e-12);
}

TEST(VerifyChecks, SedovFailsOnAWrongRadiusOrEnergyDrift) {
  Checker check;
  const double R = verification::sedov_shock_radius(1.0, 1.0, 0.05);
  const auto wrong_radius = check("sedov", sedov_run(1.1 * R, 10.0));
  EXPECT_FALSE(metric(wrong_radius, "shock_radius_rel_error").passed);
  EXPECT_NEAR(metric(wrong_radius, "shock_radius_rel_error").value, 0.1, 0.02);
  const auto drift = check("sedov", sedov_run(R, 10.01));
  EXPECT_FALSE(drift.passed());
  EXPECT_NEAR(metric(drift, "energy_drift").value, 1e-3, 1e-12);
  EXPECT_TRUE(metric(drift, "shock_radius_rel_error").passed);
}

// ---------------------------------------------------------------------------------------------
// static and momentum

const char* kOneBody = R"(schema_version: 1
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  blob: {material: gas, shape: box, size: [1, 1, 1], density: 1, internal_energy: 2.5, placer: grid, nodes_across: 4}
run: {end_time: 1}
)";

fs::path static_run(double speed) {
  const fs::path dir = scratch_dir();
  write_text(dir / "resolved.yaml", kOneBody);
  std::vector<Particle> ps;
  for (int i = 0; i < 64; ++i) {
    Particle q;
    q.x = i % 4, q.y = (i / 4) % 4, q.z = i / 16;
    q.id = 1000 + i;
    q.rho = 1.0 + 0.01 * i;  // distinct, so a mismatched order shows
    q.c = 2.0;
    ps.push_back(q);
  }
  write_particles(dir, 0, 0.0, ps);
  std::reverse(ps.begin(), ps.end());  // reordered (as Morton ordering does), same particles
  ps[7].vy = speed;
  write_particles(dir, 1, 1.0, ps);
  return dir;
}

TEST(VerifyChecks, StaticMatchesParticlesByIdAndMeasuresSpeed) {
  Checker check;
  const auto at_rest = check("static", static_run(0.0));
  EXPECT_TRUE(at_rest.passed());
  EXPECT_EQ(metric(at_rest, "max_speed_over_sound_speed").value, 0.0);
  EXPECT_EQ(metric(at_rest, "max_density_deviation").value, 0.0);
  const auto moving = check("static", static_run(2e-9));
  EXPECT_FALSE(moving.passed());
  EXPECT_NEAR(metric(moving, "max_speed_over_sound_speed").value, 1e-9, 1e-24);
}

fs::path momentum_run(double l_last) {
  const fs::path dir = scratch_dir();
  write_text(dir / "resolved.yaml", kOneBody);
  std::vector<Particle> ps(2);
  ps[0].x = 1.0, ps[0].vx = 3.0, ps[0].m = 2.0;  // sum m |v| = 6 + 4 = 10
  ps[1].y = 2.0, ps[1].vz = -4.0, ps[1].id = 1;  // sum m |x| |v| = 6 + 8 = 14
  write_particles(dir, 0, 0.0, ps);
  write_particles(dir, 1, 1.0, ps);
  write_diagnostics(dir, {{{1.0, 2.0, 5.0}}, {{1.0, 2.0 + 1e-14, 5.0}}, {{1.0, 2.0, l_last}}});
  return dir;
}

TEST(VerifyChecks, MomentumDriftIsNormalisedBySumOfMassTimesSpeed) {
  Checker check;
  const auto ok = check("momentum", momentum_run(5.0));
  EXPECT_TRUE(ok.passed());
  EXPECT_NEAR(metric(ok, "linear_momentum_drift").value, 1e-15, 1e-16);  // 2 + 1e-14 is not exact
  EXPECT_EQ(metric(ok, "momentum_scale").value, 10.0);
  EXPECT_EQ(metric(ok, "angular_momentum_scale").value, 14.0);
  const auto bad = check("momentum", momentum_run(5.0 + 1.4e-9));
  EXPECT_FALSE(bad.passed());
  EXPECT_NEAR(metric(bad, "angular_momentum_drift").value, 1e-10, 1e-14);
}

// ---------------------------------------------------------------------------------------------
// shock

// Ideal gas (gamma 5/3, rho0 = 1, P0 = 1) slabs meeting at +-2 m/s at x0 = 0: the shocked slab
// |x| < D carries the Hugoniot state (times `scale` on the density), the rest the initial state.
fs::path shock_run(double scale) {
  const fs::path dir = scratch_dir();
  write_text(dir / "resolved.yaml", R"(schema_version: 1
materials:
  gas: {eos: ideal-gas, gamma: 1.6666666666666667}
bodies:
  left: {material: gas, shape: box, size: [1, 0.1, 0.1], position: [-0.5, 0, 0], velocity: [2, 0, 0], density: 1, internal_energy: 1.5, placer: grid, nodes_across: 1000}
  right: {material: gas, shape: box, size: [1, 0.1, 0.1], position: [0.5, 0, 0], velocity: [-2, 0, 0], density: 1, internal_energy: 1.5, placer: grid, nodes_across: 1000}
run: {end_time: 0.1}
)");
  ejecta::plugins::eos_ideal_gas::IdealGasOptions o;
  o.gamma = 5.0 / 3.0;
  const verification::HugoniotState h =
      verification::hugoniot_jump(ejecta::plugins::eos_ideal_gas::IdealGasEos(o), 1.0, 1.5, 2.0);
  const double t = 0.1, D = (h.shock_speed - 2.0) * t;
  auto line = [&](bool shocked) {
    std::vector<Particle> ps;
    for (int i = 0; i < 2000; ++i) {
      Particle q;
      q.x = -1.0 + (i + 0.5) * 0.001;
      q.id = i;
      q.body = q.x < 0 ? 0 : 1;
      const bool inside = shocked && std::abs(q.x) < D;
      q.rho = inside ? scale * h.rho1 : 1.0;
      q.p = inside ? h.p1 : 1.0;
      q.vx = inside ? 0.0 : (q.x < 0 ? 2.0 : -2.0);
      ps.push_back(q);
    }
    return ps;
  };
  write_particles(dir, 0, 0.0, line(false));
  write_particles(dir, 1, t, line(true));
  return dir;
}

TEST(VerifyChecks, ShockPlateauMatchesTheHugoniotState) {
  Checker check;
  const auto r = check("shock", shock_run(1.0));
  EXPECT_TRUE(r.passed());
  EXPECT_LT(metric(r, "plateau_density_rel_error").value, 1e-12);
  EXPECT_LT(metric(r, "plateau_pressure_rel_error").value, 1e-12);
  // The front is found to within a particle spacing (0.001 m; bin width (V/N)^(1/3) = 0.001 m).
  EXPECT_NEAR(metric(r, "shock_position").value, metric(r, "shock_position_exact").value, 0.0015);
  EXPECT_GT(metric(r, "hugoniot_density").value, 1.0);
}

TEST(VerifyChecks, ShockFailsOnAWrongPlateauDensity) {
  Checker check;
  const auto r = check("shock", shock_run(1.1));
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(metric(r, "plateau_density_rel_error").value, 0.1, 1e-12);
  EXPECT_TRUE(metric(r, "plateau_pressure_rel_error").passed);
}

}  // namespace
