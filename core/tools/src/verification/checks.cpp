// The verification checks of `ejecta verify` (checks.hpp has what each one measures).
#include "ejecta/tools/verification/checks.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <unordered_map>

#include "ejecta/tools/placement_quality.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/initial_conditions.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/tools/verification/hugoniot.hpp"
#include "ejecta/tools/verification/riemann.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "ejecta/tools/verification/sedov.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"

namespace ejecta::core::verification {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------------
// Settings

const VerificationProblem& problem(std::string_view name) {
  for (const auto& p : verification_problems())
    if (p.name == name) return p;
  throw sdk::InputError("verify: " + unknown_name("verification problem", name, verification_problem_names()));
}

// The problem's settings with the overrides applied; an unknown name is an error.
class Settings {
 public:
  Settings(const VerificationProblem& p, const Tolerances& overrides) : problem_(p.name) {
    std::vector<std::string> known;
    for (const auto& s : p.settings) {
      values_[s.name] = s.default_value;
      known.push_back(s.name);
    }
    for (const auto& [name, value] : overrides) {
      if (!values_.contains(name))
        throw sdk::InputError("verify " + p.name + ": " + unknown_name("setting", name, known));
      if (std::isnan(value)) throw sdk::InputError("verify " + p.name + ": " + name + " must be a number, got NaN");
      values_[name] = value;
      given_.push_back(name);
    }
  }
  double operator[](const std::string& name) const { return values_.at(name); }
  bool given(const std::string& name) const { return std::find(given_.begin(), given_.end(), name) != given_.end(); }
  const std::string& problem() const { return problem_; }

 private:
  std::string problem_;
  std::unordered_map<std::string, double> values_;
  std::vector<std::string> given_;
};

Metric metric(const std::string& name, double value, double threshold) {
  return {name, value, threshold, threshold == kInf || value <= threshold};
}
Metric thresholded(const Settings& s, const std::string& name, double value) { return metric(name, value, s[name]); }
Metric info(const std::string& name, double value) { return metric(name, value, kInf); }

// ---------------------------------------------------------------------------------------------
// The run

struct Run {
  fs::path dir;
  Scenario scenario;  // as it ran: bodies resolved (initial_conditions.hpp)
  std::vector<std::shared_ptr<sdk::Eos>> eos;  // one per material
  std::vector<fs::path> snapshots;
};

[[noreturn]] void bad(const Settings& s, const std::string& what) {
  throw sdk::InputError("verify " + s.problem() + ": " + what);
}

Run open_run(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  Run run;
  run.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    bad(s, "run folder '" + dir.string() + "' " + (fs::exists(dir, ec) ? "is not a folder" : "does not exist"));
  const fs::path resolved = dir / "resolved.yaml";
  if (!fs::is_regular_file(resolved, ec))
    bad(s, "'" + resolved.string() + "' does not exist: is '" + dir.string() + "' the output folder of `ejecta run`?");
  const Scenario loaded = load_scenario(resolved, {}, loader);
  run.eos = create_materials(loaded, loader);
  run.scenario = resolve_bodies(loaded, run.eos, loader);
  try {
    run.snapshots = snapshot_files(dir);
  } catch (const sdk::InputError& e) {
    bad(s, e.what());
  }
  return run;
}

// The last snapshot, which must be later than t = 0.
Snapshot last_snapshot(const Run& run, const Settings& s) {
  Snapshot snap = read_snapshot(run.snapshots.back());
  if (!(snap.time > 0.0))
    bad(s, "the last snapshot '" + snap.path.string() + "' is at t = " + format_real(snap.time) +
               " s; the check needs one after the start");
  return snap;
}

const BodySpec& body(const Run& run, const Settings& s, const std::string& name) {
  std::vector<std::string> names;
  for (const auto& b : run.scenario.bodies) {
    if (b.name == name) return b;
    names.push_back(b.name);
  }
  bad(s, "the run (" + (run.dir / "resolved.yaml").string() + ") needs a body named '" + name + "': " +
             unknown_name("body", name, names, "the scenario has no bodies"));
}

int body_index(const Run& run, const BodySpec& b) { return static_cast<int>(&b - run.scenario.bodies.data()); }

const MaterialSpec& material_of(const Run& run, const Settings& s, const BodySpec& b) {
  if (b.material < 0 || b.material >= static_cast<int>(run.scenario.materials.size()))
    bad(s, "body '" + b.name + "' has no material");
  return run.scenario.materials[static_cast<std::size_t>(b.material)];
}

void require_box(const Settings& s, const BodySpec& b) {
  if (b.shape != sdk::BodyShape::box) bad(s, "body '" + b.name + "' must be a box (shape: box)");
}

// The initial particle spacing of a body, (V / N)^(1/3) with N its particles in the snapshot
// (BodyIDs), or all particles when the snapshot has no BodyIDs.
double initial_spacing(const Run& run, const BodySpec& b, const Snapshot& snap) {
  std::size_t n = snap.size();
  if (!snap.body.empty()) n = static_cast<std::size_t>(std::count(snap.body.begin(), snap.body.end(), body_index(run, b)));
  if (n == 0 || !(b.volume() > 0.0)) return 0.0;
  return std::cbrt(b.volume() / static_cast<double>(n));
}

// The separation of a particle from a point along axis k, nearest image in a periodic box.
double separation(const Run& run, const Snapshot& snap, std::size_t i, int k, double from) {
  return run.scenario.domain.nearest(snap.position[static_cast<std::size_t>(k)][i] - from, k);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

CheckResult result_for(const Run& run, const Settings& s, const Snapshot* snap) {
  CheckResult r;
  r.name = s.problem();
  r.run_dir = run.dir;
  if (snap) {
    r.snapshot = snap->path;
    r.time = snap->time;
  }
  return r;
}

// The two bodies of a planar problem, `left` and `right`, boxes of one material, left below
// right along x; returns the interface x0 = left.position.x + left.size.x / 2.
double planar_interface(const Run& run, const Settings& s, const BodySpec& left, const BodySpec& right) {
  require_box(s, left);
  require_box(s, right);
  if (left.material != right.material)
    bad(s, "bodies 'left' and 'right' must be of one material, got '" + material_of(run, s, left).name + "' and '" +
               material_of(run, s, right).name + "'");
  if (!(left.position.x() < right.position.x()))
    bad(s, "body 'left' (x = " + format_real(left.position.x()) + " m) must lie below body 'right' (x = " +
               format_real(right.position.x()) + " m) along x");
  return left.position.x() + 0.5 * left.size.x();
}

// Where the mean density, binned in distance d from the interface with width w and walked
// outward from the bin holding `start`, first falls below `level`: linear interpolation between
// the last bin centre at or above it and the first below. NaN when it never does, or when the
// start bin is already below.
double front_position(const std::vector<double>& d, const std::vector<double>& rho, double w, double level,
                      double start) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (d.empty() || !(w > 0.0)) return nan;
  const RadialProfile p = radial_density_profile(d, rho, w);
  std::size_t k = std::min(static_cast<std::size_t>(std::max(0.0, start) / w), p.mean_density.size() - 1);
  while (k < p.count.size() && p.count[k] == 0) ++k;
  if (k >= p.count.size() || p.mean_density[k] < level) return nan;
  std::size_t last = k;
  for (++k; k < p.count.size(); ++k) {
    if (p.count[k] == 0) continue;
    if (p.mean_density[k] < level) {
      const double a = p.mean_density[last], b = p.mean_density[k];
      return p.centre(last) + (a - level) / (a - b) * (p.centre(k) - p.centre(last));
    }
    last = k;
  }
  return nan;
}

// ---------------------------------------------------------------------------------------------
// The checks

CheckResult sod(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  const Run run = open_run(dir, loader, s);
  const BodySpec& left = body(run, s, "left");
  const BodySpec& right = body(run, s, "right");
  const double x0 = planar_interface(run, s, left, right);
  const MaterialSpec& m = material_of(run, s, left);
  if (m.eos.name != "ideal-gas")
    bad(s, "material '" + m.name + "' must be an ideal gas (eos: ideal-gas), got eos '" + m.eos.name + "'");
  const double gamma = m.eos.params.real("gamma");
  auto state = [&](const BodySpec& b) -> GasState {
    return {b.density, b.velocity.x(), (gamma - 1.0) * b.density * b.internal_energy};
  };
  const ExactRiemann exact(state(left), state(right), gamma);

  const Snapshot snap = last_snapshot(run, s);
  require_dataset(snap, snap.density, "Densities");
  require_dataset(snap, snap.pressure, "Pressures");
  require_dataset(snap, snap.velocity[0], "Velocities");
  const double half_width = s["half_width"];
  double l1_rho = 0.0, l1_p = 0.0, l1_u = 0.0;
  // The density error on each side of the contact (xi = u*): the left wave's side (for Sod the
  // rarefaction and the left plateau, where the gas expands) and the right wave's (the right
  // plateau and the shock). Schemes differ between the two: an ASPH kernel stretches with
  // nodes pulled apart along x and shrinks with nodes pushed together (docs/asph.md).
  double l1_left = 0.0, l1_right = 0.0;
  std::size_t n = 0, n_left = 0;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const double dx = separation(run, snap, i, 0, x0);
    if (!(std::abs(dx) < half_width)) continue;
    const double xi = dx / snap.time;
    const GasState w = exact.sample(xi);
    const double e = std::abs(snap.density[i] - w.rho);
    l1_rho += e;
    l1_p += std::abs(snap.pressure[i] - w.p);
    l1_u += std::abs(snap.velocity[0][i] - w.u);
    ++n;
    if (xi < exact.star_velocity()) {
      l1_left += e;
      ++n_left;
    } else {
      l1_right += e;
    }
  }
  if (n == 0)
    bad(s, "no particle of '" + snap.path.string() + "' lies within half_width = " + format_real(half_width) +
               " m of the interface x0 = " + format_real(x0) + " m");
  CheckResult r = result_for(run, s, &snap);
  r.metrics.push_back(thresholded(s, "density_l1", l1_rho / n));
  r.metrics.push_back(thresholded(s, "pressure_l1", l1_p / n));
  r.metrics.push_back(thresholded(s, "velocity_l1", l1_u / n));
  r.metrics.push_back(info("density_l1_left_of_contact", n_left ? l1_left / double(n_left) : kNaN));
  r.metrics.push_back(info("density_l1_right_of_contact", n > n_left ? l1_right / double(n - n_left) : kNaN));
  r.metrics.push_back(info("particles_compared", static_cast<double>(n)));
  return r;
}

// max_r |e_tot[r] - e_tot[0]| / |e_tot[0]| from diagnostics.csv.
double energy_drift(const Run& run, const Settings& s) {
  const Diagnostics d = read_diagnostics(run.dir / "diagnostics.csv");
  const std::vector<double> e = d.column("e_tot");
  if (!(e[0] != 0.0) || !std::isfinite(e[0]))
    bad(s, "'" + d.path.string() + "' starts with e_tot = " + format_real(e[0]) + " J: nothing to normalise by");
  double worst = 0.0;
  for (double v : e) worst = std::max(worst, std::isfinite(v) ? std::abs(v - e[0]) / std::abs(e[0]) : kInf);
  return worst;
}

CheckResult sedov(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  const Run run = open_run(dir, loader, s);
  if (run.scenario.bodies.empty()) bad(s, "the run has no bodies");
  const BodySpec& b = run.scenario.bodies.front();
  if (!(b.blast_energy > 0.0)) bad(s, "body '" + b.name + "' has no blast_energy");
  const MaterialSpec& m = material_of(run, s, b);
  if (m.eos.name == "ideal-gas" && !s.given("xi0")) {
    const double gamma = m.eos.params.real("gamma");
    if (std::abs(gamma - 5.0 / 3.0) > 1e-9)
      bad(s, "xi0 = " + format_real(s["xi0"]) + " is the Sedov constant for gamma = 5/3; material '" + m.name +
                 "' has gamma = " + format_real(gamma) + ": give --tolerance xi0=VALUE");
  }
  const Snapshot snap = last_snapshot(run, s);
  require_dataset(snap, snap.density, "Densities");
  double w = s["bin_width"];
  if (!(w > 0.0)) w = initial_spacing(run, b, read_snapshot(run.snapshots.front()));
  if (!(w > 0.0)) bad(s, "cannot tell the initial spacing of body '" + b.name + "': give --tolerance bin_width=VALUE");

  std::vector<double> radius(snap.size());
  for (std::size_t i = 0; i < snap.size(); ++i) {
    double dx = snap.position[0][i] - b.position.x(), dy = snap.position[1][i] - b.position.y(),
           dz = snap.position[2][i] - b.position.z();
    run.scenario.domain.nearest_image(dx, dy, dz);
    radius[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  const ShockRadius measured = measure_shock_radius(radius, snap.density, w);
  const double expected = sedov_shock_radius(b.blast_energy, b.density, snap.time, s["xi0"]);
  CheckResult r = result_for(run, s, &snap);
  r.metrics.push_back(thresholded(s, "shock_radius_rel_error", std::abs(measured.radius - expected) / expected));
  r.metrics.push_back(thresholded(s, "energy_drift", energy_drift(run, s)));
  r.metrics.push_back(info("shock_radius", measured.radius));
  r.metrics.push_back(info("shock_radius_exact", expected));
  r.metrics.push_back(info("bin_width", w));
  // The density against the self-similar profile (ideal gas only: the profile is a gamma law's),
  // as the L1 norm over the sphere of l1_radius R_exact: each particle's error weighted by its
  // volume m / rho, so that the compressed shell (where most of the mass, and so most of the
  // particles, sits) counts by the space it fills.
  if (m.eos.name == "ideal-gas") {
    const double gamma = m.eos.params.real("gamma");
    if (gamma > 1.0 && gamma < 2.0) {
      const SedovProfile profile(gamma);
      const double r_max = s["l1_radius"] * expected;
      double sum = 0.0, volume = 0.0;
      std::size_t n = 0;
      for (std::size_t i = 0; i < snap.size(); ++i) {
        if (!(radius[i] < r_max) || !(snap.density[i] > 0.0)) continue;
        const double v = snap.mass[i] / snap.density[i];
        sum += v * std::abs(snap.density[i] - b.density * profile.density_ratio(radius[i] / expected));
        volume += v;
        ++n;
      }
      r.metrics.push_back(thresholded(s, "density_l1", volume > 0.0 ? sum / volume : kInf));
      r.metrics.push_back(info("particles_compared", static_cast<double>(n)));
    }
  }
  return r;
}

CheckResult static_body(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  const Run run = open_run(dir, loader, s);
  const Snapshot first = read_snapshot(run.snapshots.front());
  const Snapshot last = read_snapshot(run.snapshots.back());
  require_dataset(last, last.velocity[0], "Velocities");
  require_dataset(last, last.sound_speed, "SoundSpeeds");
  require_dataset(last, last.density, "Densities");
  require_dataset(first, first.density, "Densities");
  double v_max = 0.0, c_max = 0.0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    const double v2 = last.velocity[0][i] * last.velocity[0][i] + last.velocity[1][i] * last.velocity[1][i] +
                      last.velocity[2][i] * last.velocity[2][i];
    v_max = std::max(v_max, std::isfinite(v2) ? std::sqrt(v2) : kInf);
    c_max = std::max(c_max, last.sound_speed[i]);
  }
  if (!(c_max > 0.0)) bad(s, "every sound speed in '" + last.path.string() + "' is zero: nothing to compare |v| with");

  // Density against the first snapshot, particle by particle: matched by ParticleIDs, since the
  // store may be reordered (Morton order) between snapshots.
  std::unordered_map<std::int64_t, double> rho0;
  const bool by_id = !first.id.empty() && !last.id.empty();
  if (by_id)
    for (std::size_t i = 0; i < first.size(); ++i) rho0[first.id[i]] = first.density[i];
  else if (first.size() != last.size())
    bad(s, "the first and last snapshots hold different particle counts and no ParticleIDs");
  double deviation = 0.0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    double ref = 0.0;
    if (by_id) {
      const auto it = rho0.find(last.id[i]);
      if (it == rho0.end()) bad(s, "particle " + std::to_string(last.id[i]) + " of '" + last.path.string() +
                                       "' is not in the first snapshot");
      ref = it->second;
    } else {
      ref = first.density[i];
    }
    deviation = std::max(deviation, std::abs(last.density[i] / ref - 1.0));
  }
  CheckResult r = result_for(run, s, &last);
  r.metrics.push_back(thresholded(s, "max_speed_over_sound_speed", v_max / c_max));
  r.metrics.push_back(thresholded(s, "max_density_deviation", deviation));
  r.metrics.push_back(info("max_speed", v_max));
  return r;
}

CheckResult shock(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  const Run run = open_run(dir, loader, s);
  const BodySpec& left = body(run, s, "left");
  const BodySpec& right = body(run, s, "right");
  const double x0 = planar_interface(run, s, left, right);
  const MaterialSpec& m = material_of(run, s, left);
  const sdk::Eos* eos = run.eos.at(static_cast<std::size_t>(left.material)).get();
  if (!eos) bad(s, "material '" + m.name + "' has no equation of state");
  const double up = 0.5 * (left.velocity.x() - right.velocity.x());
  if (!(up > 0.0) || std::abs(left.velocity.x() + right.velocity.x()) > 1e-9 * up)
    bad(s, "bodies 'left' and 'right' must meet at +u_p and -u_p along x (a symmetric impact), got v_x = " +
               format_real(left.velocity.x()) + " and " + format_real(right.velocity.x()) + " m/s");
  if (std::abs(left.density - right.density) > 1e-12 * left.density ||
      std::abs(left.internal_energy - right.internal_energy) > 1e-12 * std::abs(left.internal_energy))
    bad(s, "bodies 'left' and 'right' must start in one state (density and internal_energy)");
  const double rho0 = left.density;
  const HugoniotState h = hugoniot_jump(*eos, rho0, left.internal_energy, up);

  const Snapshot snap = last_snapshot(run, s);
  require_dataset(snap, snap.density, "Densities");
  require_dataset(snap, snap.pressure, "Pressures");
  const double D = (h.shock_speed - up) * snap.time;
  std::vector<double> rho_plateau, p_plateau;
  std::vector<double> d_left, rho_left, d_right, rho_right;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const double dx = separation(run, snap, i, 0, x0);
    const double d = std::abs(dx);
    if (d > 0.25 * D && d < 0.75 * D) {
      rho_plateau.push_back(snap.density[i]);
      p_plateau.push_back(snap.pressure[i]);
    }
    (dx < 0 ? d_left : d_right).push_back(d);
    (dx < 0 ? rho_left : rho_right).push_back(snap.density[i]);
  }
  if (rho_plateau.empty())
    bad(s, "no particle of '" + snap.path.string() + "' lies on the plateau 0.25 D < |x - x0| < 0.75 D (D = " +
               format_real(D) + " m, x0 = " + format_real(x0) + " m): the last snapshot is too early");
  const double rho_med = median(rho_plateau), p_med = median(p_plateau);

  double w = s["bin_width"];
  if (!(w > 0.0)) w = initial_spacing(run, left, read_snapshot(run.snapshots.front()));
  const double level = 0.5 * (rho0 + h.rho1);
  const double front = 0.5 * (front_position(d_left, rho_left, w, level, 0.5 * D) +
                              front_position(d_right, rho_right, w, level, 0.5 * D));

  CheckResult r = result_for(run, s, &snap);
  r.metrics.push_back(thresholded(s, "plateau_density_rel_error", std::abs(rho_med - h.rho1) / h.rho1));
  r.metrics.push_back(thresholded(s, "plateau_pressure_rel_error", std::abs(p_med - h.p1) / std::abs(h.p1)));
  r.metrics.push_back(thresholded(s, "shock_position_rel_error", std::abs(front - D) / D));
  r.metrics.push_back(info("plateau_density", rho_med));
  r.metrics.push_back(info("hugoniot_density", h.rho1));
  r.metrics.push_back(info("plateau_pressure", p_med));
  r.metrics.push_back(info("hugoniot_pressure", h.p1));
  r.metrics.push_back(info("shock_position", front));
  r.metrics.push_back(info("shock_position_exact", D));
  r.metrics.push_back(info("shock_speed", h.shock_speed));
  return r;
}

// The Evrard (1988) collapse: one sphere of ideal gas with rho ~ 1/r (profile: power-law,
// profile_exponent: 1), at rest, under self-gravity and SPH; total energy against diagnostics.csv.
CheckResult evrard(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  const Run run = open_run(dir, loader, s);
  const Scenario& sc = run.scenario;
  const std::string setup = " (the Evrard collapse: one gas sphere with rho ~ 1/r, at rest, under self-gravity and hydro)";
  if (!sc.gravity) bad(s, "the run has no self-gravity (physics.gravity)" + setup);
  if (!sc.hydro) bad(s, "the run has no hydrodynamics (physics.hydro)" + setup);
  if (sc.bodies.size() != 1) bad(s, "the run has " + std::to_string(sc.bodies.size()) + " bodies, not one" + setup);
  const BodySpec& b = sc.bodies.front();
  if (b.shape != sdk::BodyShape::sphere) bad(s, "body '" + b.name + "' must be a sphere" + setup);
  if (b.profile != ProfileKind::power_law || b.profile_exponent != 1.0)
    bad(s, "body '" + b.name + "' must have `profile: power-law` with `profile_exponent: 1` (rho ~ 1/r), got profile " +
               std::string(profile_name(b.profile)) +
               (b.profile == ProfileKind::power_law ? " with exponent " + format_real(b.profile_exponent) : std::string{}));
  const MaterialSpec& m = material_of(run, s, b);
  if (m.eos.name != "ideal-gas")
    bad(s, "material '" + m.name + "' must be an ideal gas (eos: ideal-gas), got eos '" + m.eos.name + "'");
  if (b.velocity.norm() != 0.0) bad(s, "body '" + b.name + "' must start at rest" + setup);

  // The run must have reached run.end_time: the last snapshot is written at the end.
  const Snapshot last = read_snapshot(run.snapshots.back());
  const double end_time = sc.run.real("end_time");
  const auto t_ff_unit = sc.scene_units.find("t_ff");
  const double t_ff = t_ff_unit != sc.scene_units.end() ? t_ff_unit->second.value : 0.0;
  if (!(t_ff > 0.0)) bad(s, "the scenario defines no free-fall time t_ff");
  if (!(last.time >= end_time * (1.0 - 1e-9)))
    bad(s, "the run stopped at t = " + format_real(last.time) + " s = " + format_real(last.time / t_ff) +
               " t_ff (the last snapshot, '" + last.path.filename().string() + "'), before run.end_time = " +
               format_real(end_time) + " s = " + format_real(end_time / t_ff) +
               " t_ff; run it to the end (raise run.max_steps?)");

  const Diagnostics d = read_diagnostics(run.dir / "diagnostics.csv");
  const std::vector<double> e_kin = d.column("e_kin"), e_int = d.column("e_int"), e_pot = d.column("e_pot"),
                            e_tot = d.column("e_tot");
  if (!(e_pot[0] < 0.0) || !std::isfinite(e_pot[0]))
    bad(s, "'" + d.path.string() + "' starts with e_pot = " + format_real(e_pot[0]) +
               " J: a self-gravitating sphere has a negative potential energy");
  const double w0 = std::abs(e_pot[0]);
  double error = 0.0, kin_peak = 0.0, int_peak = 0.0;
  for (std::size_t r = 0; r < e_tot.size(); ++r) {
    error = std::max(error, std::isfinite(e_tot[r]) ? std::abs(e_tot[r] - e_tot[0]) / w0 : kInf);
    kin_peak = std::max(kin_peak, e_kin[r]);
    int_peak = std::max(int_peak, e_int[r]);
  }
  const double gm_over_r = sdk::constants::G * b.mass() / b.radius;

  CheckResult r = result_for(run, s, &last);
  r.metrics.push_back(thresholded(s, "energy_error", error));
  r.metrics.push_back(info("t_over_t_ff", last.time / t_ff));
  r.metrics.push_back(info("kinetic_energy_peak", kin_peak / w0));  // max E_kin / |E_pot(0)|
  r.metrics.push_back(info("thermal_energy_gain", e_int[0] > 0.0 ? int_peak / e_int[0] : kInf));  // max E_int / E_int(0)
  r.metrics.push_back(info("potential_energy_initial", e_pot[0]));  // J; -(2/3) G M^2 / R unsoftened
  r.metrics.push_back(info("internal_energy_over_gm_r", b.internal_energy / gm_over_r));  // 0.05 for Evrard
  r.metrics.push_back(info("gamma", m.eos.params.has("gamma") ? m.eos.params.real("gamma") : 0.0));
  return r;
}

// A settled hydrostatic body (bodies.NAME.hydrostatic, usually with relax) left alone under
// self-gravity and hydro must sit still: v_rms / v_esc and the drift of its mass-weighted rms
// radius between the first and the last snapshot (placement_quality.hpp, settling()).
CheckResult settled(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  const Run run = open_run(dir, loader, s);
  const Scenario& sc = run.scenario;
  const std::string setup = " (a settled body: one sphere under self-gravity and hydro, at rest)";
  if (!sc.gravity) bad(s, "the run has no self-gravity (physics.gravity)" + setup);
  if (!sc.hydro) bad(s, "the run has no hydrodynamics (physics.hydro)" + setup);
  if (sc.bodies.size() != 1) bad(s, "the run has " + std::to_string(sc.bodies.size()) + " bodies, not one" + setup);
  const BodySpec& b = sc.bodies.front();
  if (b.shape != sdk::BodyShape::sphere) bad(s, "body '" + b.name + "' must be a sphere" + setup);
  if (b.velocity.norm() != 0.0) bad(s, "body '" + b.name + "' must start at rest" + setup);
  const Snapshot first = read_snapshot(run.snapshots.front());
  const Snapshot last = read_snapshot(run.snapshots.back());
  const double end_time = sc.run.real("end_time");
  if (!(last.time >= end_time * (1.0 - 1e-9)))
    bad(s, "the run stopped at t = " + format_real(last.time) + " s (the last snapshot, '" +
               last.path.filename().string() + "'), before run.end_time = " + format_real(end_time) +
               " s; run it to the end (raise run.max_steps?)");
  for (const Snapshot* snap : {&first, &last}) require_dataset(*snap, snap->velocity[0], "Velocities");
  auto state = [](const Snapshot& snap) {
    return BodyState{sdk::ConstVec3Span(snap.position[0].data(), snap.position[1].data(), snap.position[2].data(), snap.size()),
                     sdk::ConstVec3Span(snap.velocity[0].data(), snap.velocity[1].data(), snap.velocity[2].data(), snap.size()),
                     snap.mass};
  };
  const SettlingMetrics m = settling(state(first), state(last), b.radius);
  const auto t_grav = sc.scene_units.find("t_grav");
  CheckResult r = result_for(run, s, &last);
  r.metrics.push_back(thresholded(s, "v_rms_over_v_esc", m.v_rms_over_v_esc));
  r.metrics.push_back(thresholded(s, "radius_drift", std::abs(m.radius_drift)));
  r.metrics.push_back(info("r90_drift", m.r90_drift));
  r.metrics.push_back(info("v_rms_initial_over_v_esc", m.v_rms_initial / m.v_esc));
  r.metrics.push_back(info("v_esc", m.v_esc));
  if (t_grav != sc.scene_units.end()) r.metrics.push_back(info("t_over_t_grav", last.time / t_grav->second.value));
  if (b.structure) r.metrics.push_back(info("central_pressure_structure", b.structure->central_pressure));
  return r;
}

// sum_i m_i |v_i| and sum_i m_i |x_i| |v_i| of a snapshot.
std::pair<double, double> momentum_scales(const Snapshot& snap) {
  double p = 0.0, l = 0.0;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const double v = std::hypot(snap.velocity[0][i], snap.velocity[1][i], snap.velocity[2][i]);
    const double x = std::hypot(snap.position[0][i], snap.position[1][i], snap.position[2][i]);
    p += snap.mass[i] * v;
    l += snap.mass[i] * x * v;
  }
  return {p, l};
}

CheckResult momentum(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  const Run run = open_run(dir, loader, s);
  const Diagnostics d = read_diagnostics(run.dir / "diagnostics.csv");
  Snapshot snap = read_snapshot(run.snapshots.front());
  require_dataset(snap, snap.velocity[0], "Velocities");
  auto [p_scale, l_scale] = momentum_scales(snap);
  if (!(p_scale > 0.0) || !(l_scale > 0.0)) {  // starts at rest (a collapse): scale by the end
    snap = read_snapshot(run.snapshots.back());
    require_dataset(snap, snap.velocity[0], "Velocities");
    std::tie(p_scale, l_scale) = momentum_scales(snap);
  }
  if (!(p_scale > 0.0) || !(l_scale > 0.0))
    bad(s, "no particle moves in the first or the last snapshot: nothing to normalise the momenta by");
  auto drift = [&](const char* a, const char* b, const char* c) {
    const std::vector<double> x = d.column(a), y = d.column(b), z = d.column(c);
    double worst = 0.0;
    for (std::size_t r = 0; r < x.size(); ++r) {
      const double v = std::hypot(x[r] - x[0], y[r] - y[0], z[r] - z[0]);
      worst = std::max(worst, std::isfinite(v) ? v : kInf);
    }
    return worst;
  };
  CheckResult r = result_for(run, s, nullptr);
  r.snapshot = snap.path;
  r.time = d.column("time").back();
  r.metrics.push_back(thresholded(s, "linear_momentum_drift", drift("px", "py", "pz") / p_scale));
  // In a periodic box angular momentum is not conserved (positions wrap, forces act between
  // nearest images): there it is reported for information unless a threshold is given.
  const double l_drift = drift("lx", "ly", "lz") / l_scale;
  if (run.scenario.domain.any_periodic() && !s.given("angular_momentum_drift"))
    r.metrics.push_back(info("angular_momentum_drift", l_drift));
  else
    r.metrics.push_back(thresholded(s, "angular_momentum_drift", l_drift));
  r.metrics.push_back(info("momentum_scale", p_scale));
  r.metrics.push_back(info("angular_momentum_scale", l_scale));
  return r;
}

// ---------------------------------------------------------------------------------------------
// Gravity: the Kepler two-body orbit and the potential of a uniform sphere

// G of the run's gravity solver (its `G` parameter; the SI value for a solver without one).
double gravitational_constant(const Run& run, const Settings& s) {
  if (!run.scenario.gravity)
    bad(s, "the run (" + (run.dir / "resolved.yaml").string() +
               ") has no physics.gravity: the check needs self-gravity (physics: {gravity: {solver: direct}})");
  const sdk::Parameters& p = run.scenario.gravity->params;
  return p.has("G") ? p.real("G") : sdk::constants::G;
}

// The snapshot's particles of each body, by BodyIDs.
std::vector<std::vector<std::size_t>> particles_by_body(const Run& run, const Settings& s, const Snapshot& snap) {
  if (snap.body.empty() && snap.size() > 0)
    bad(s, "snapshot '" + snap.path.string() + "' has no BodyIDs dataset: cannot tell the bodies' particles apart");
  std::vector<std::vector<std::size_t>> out(run.scenario.bodies.size());
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const std::int64_t b = snap.body[i];
    if (b < 0 || b >= static_cast<std::int64_t>(out.size()))
      bad(s, "particle " + std::to_string(i) + " of '" + snap.path.string() + "' has BodyIDs = " + std::to_string(b) +
                 ", but the run has " + std::to_string(out.size()) + " bodies");
    out[static_cast<std::size_t>(b)].push_back(i);
  }
  return out;
}

Eigen::Vector3d position_of(const Snapshot& snap, std::size_t i) {
  return {snap.position[0][i], snap.position[1][i], snap.position[2][i]};
}
Eigen::Vector3d velocity_of(const Snapshot& snap, std::size_t i) {
  return {snap.velocity[0][i], snap.velocity[1][i], snap.velocity[2][i]};
}

// A relative two-body orbit: gm = G (m1 + m2), r and v the separation and relative velocity.
struct Orbit {
  double a = 0.0, e = 0.0, period = 0.0;
};
Orbit orbit_from(double gm, const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
  Orbit o;
  const double energy = 0.5 * v.squaredNorm() - gm / r.norm();  // per reduced mass
  o.a = -gm / (2.0 * energy);                                     // vis-viva; <= 0 when unbound
  const Eigen::Vector3d e_vec = ((v.squaredNorm() - gm / r.norm()) * r - r.dot(v) * v) / gm;
  o.e = e_vec.norm();
  o.period = o.a > 0.0 ? 2.0 * sdk::constants::pi * std::sqrt(o.a * o.a * o.a / gm) : kInf;
  return o;
}

std::string body_names(const Run& run) {
  std::vector<std::string> names;
  for (const auto& b : run.scenario.bodies) names.push_back("'" + b.name + "'");
  return names.empty() ? "none" : join(names);
}

CheckResult kepler(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  const Run run = open_run(dir, loader, s);
  const std::string resolved = (run.dir / "resolved.yaml").string();
  const auto& bodies = run.scenario.bodies;
  if (bodies.size() != 2)
    bad(s, "a Kepler run has two bodies, each a point mass (count: 1); " + resolved + " has " +
               std::to_string(bodies.size()) + " (" + body_names(run) + ")");
  if (run.scenario.hydro)
    bad(s, "a Kepler run is gravity only; " + resolved + " has physics.hydro (solver: " + run.scenario.hydro->name +
               "): remove it, and the bodies' materials");
  const double G = gravitational_constant(run, s);

  const Snapshot first = read_snapshot(run.snapshots.front());
  require_dataset(first, first.velocity[0], "Velocities");
  const auto members = particles_by_body(run, s, first);
  for (std::size_t b = 0; b < 2; ++b)
    if (members[b].size() != 1)
      bad(s, "body '" + bodies[b].name + "' has " + std::to_string(members[b].size()) + " nodes in '" +
                 first.path.string() + "'; a point mass is one node: set bodies." + bodies[b].name + ".count: 1");

  // The analytic orbit, from the scenario as it ran.
  const double m1 = bodies[0].mass(), m2 = bodies[1].mass(), gm = G * (m1 + m2);
  const Eigen::Vector3d r0 = bodies[1].position - bodies[0].position, v0 = bodies[1].velocity - bodies[0].velocity;
  if (!(r0.norm() > 0.0)) bad(s, "bodies '" + bodies[0].name + "' and '" + bodies[1].name + "' start at one position");
  const Orbit orbit = orbit_from(gm, r0, v0);
  if (!(orbit.a > 0.0) || !(orbit.e < 1.0))
    bad(s, "bodies '" + bodies[0].name + "' and '" + bodies[1].name + "' are not bound (relative speed " +
               format_real(v0.norm()) + " m/s at " + format_real(r0.norm()) + " m, escape speed " +
               format_real(std::sqrt(2.0 * gm / r0.norm())) + " m/s): the orbit does not close");
  const double end_time = run.scenario.run.real("end_time");
  const double periods = end_time / orbit.period;
  const double whole = std::max(1.0, std::round(periods));
  if (!(std::abs(periods - whole) <= s["period_tolerance"]))
    bad(s, "run.end_time = " + format_real(end_time) + " s is " + sdk::format_number(periods) +
               " periods of the orbit (P = 2 pi sqrt(a^3 / (G (m1 + m2))) = " + format_real(orbit.period) + " s, a = " +
               sdk::format_number(orbit.a) + " m, e = " + sdk::format_number(orbit.e) +
               "); the orbit closes only after a whole number of periods: set run.end_time = " +
               format_real(whole * orbit.period) + " s (" + sdk::format_number(whole) + " P)");

  const Snapshot last = read_snapshot(run.snapshots.back());
  require_dataset(last, last.velocity[0], "Velocities");
  if (!(std::abs(last.time - end_time) <= 1e-9 * end_time))
    bad(s, "the last snapshot '" + last.path.string() + "' is at t = " + format_real(last.time) +
               " s, not at run.end_time = " + format_real(end_time) + " s: did the run stop early (run.max_steps)?");
  const auto at_end = particles_by_body(run, s, last);
  if (at_end[0].size() != 1 || at_end[1].size() != 1)
    bad(s, "the last snapshot '" + last.path.string() + "' does not hold one node per body");
  const std::size_t i1 = at_end[0][0], i2 = at_end[1][0];
  const Eigen::Vector3d r1 = position_of(last, i2) - position_of(last, i1);
  const Eigen::Vector3d v1 = velocity_of(last, i2) - velocity_of(last, i1);
  const Orbit end_orbit = orbit_from(gm, r1, v1);

  // Conservation over diagnostics.csv, against the orbit's own energy G m1 m2 / (2 a) and angular
  // momentum m1 m2 / (m1 + m2) |r x v| (the centre of mass's share is constant either way).
  const Diagnostics d = read_diagnostics(run.dir / "diagnostics.csv");
  const double e_scale = G * m1 * m2 / (2.0 * orbit.a);
  const double l_scale = m1 * m2 / (m1 + m2) * r0.cross(v0).norm();
  const std::vector<double> e = d.column("e_tot"), lx = d.column("lx"), ly = d.column("ly"), lz = d.column("lz");
  double e_drift = 0.0, l_drift = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double de = std::abs(e[k] - e[0]) / e_scale;
    const double dl = std::hypot(lx[k] - lx[0], ly[k] - ly[0], lz[k] - lz[0]) / l_scale;
    e_drift = std::max(e_drift, std::isfinite(de) ? de : kInf);
    l_drift = std::max(l_drift, std::isfinite(dl) ? dl : kInf);
  }

  CheckResult r = result_for(run, s, &last);
  r.metrics.push_back(thresholded(s, "closure_error", (r1 - r0).norm() / orbit.a));
  r.metrics.push_back(thresholded(s, "energy_drift", e_drift));
  r.metrics.push_back(thresholded(s, "angular_momentum_drift", l_drift));
  r.metrics.push_back(thresholded(s, "semi_major_axis_change", std::abs(end_orbit.a - orbit.a) / orbit.a));
  r.metrics.push_back(thresholded(s, "eccentricity_change", std::abs(end_orbit.e - orbit.e)));
  r.metrics.push_back(info("semi_major_axis", orbit.a));
  r.metrics.push_back(info("eccentricity", orbit.e));
  r.metrics.push_back(info("period", orbit.period));
  r.metrics.push_back(info("periods", whole));
  return r;
}

// The potential of a uniform sphere of mass M and radius R at distance r from its centre:
// -G M (3 R^2 - r^2) / (2 R^3) inside, -G M / r outside.
double uniform_sphere_potential(double G, double M, double R, double r) {
  return r < R ? -G * M * (3.0 * R * R - r * r) / (2.0 * R * R * R) : -G * M / r;
}

CheckResult sphere_potential(const fs::path& dir, PluginLoader& loader, const Settings& s) {
  const Run run = open_run(dir, loader, s);
  const std::string resolved = (run.dir / "resolved.yaml").string();
  const double G = gravitational_constant(run, s);
  const Snapshot snap = read_snapshot(run.snapshots.front());
  require_dataset(snap, snap.potential, "Potentials");
  const auto members = particles_by_body(run, s, snap);

  // The sphere is the one body of several nodes; the others are single-node probes.
  const auto& bodies = run.scenario.bodies;
  int sphere = -1;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (members[b].size() <= 1) continue;
    if (sphere >= 0)
      bad(s, "the check compares one uniform sphere, but bodies '" + bodies[static_cast<std::size_t>(sphere)].name +
                 "' and '" + bodies[b].name + "' both have several nodes; other bodies may only be point-mass probes (count: 1)");
    sphere = static_cast<int>(b);
  }
  if (sphere < 0) bad(s, resolved + " has no body of more than one node (bodies: " + body_names(run) + ")");
  const BodySpec& body = bodies[static_cast<std::size_t>(sphere)];
  if (body.shape != sdk::BodyShape::sphere) bad(s, "body '" + body.name + "' must be a sphere (shape: sphere)");
  if (body.profile != ProfileKind::uniform)
    bad(s, "body '" + body.name + "' has a density profile (bodies." + body.name +
               ".profile); the check's reference is a uniform sphere (profile: uniform)");
  if (snap.time != 0.0)
    bad(s, "the first snapshot '" + snap.path.string() + "' is at t = " + format_real(snap.time) +
               " s; the check compares the sphere as placed, at t = 0");

  // The reference at each particle: the sphere's potential (its mass as placed, its radius)
  // plus the point-mass potential of every probe but the particle itself.
  const std::vector<std::size_t>& inside = members[static_cast<std::size_t>(sphere)];
  double M = 0.0;
  for (std::size_t i : inside) M += snap.mass[i];
  std::vector<std::size_t> probes;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (static_cast<int>(b) != sphere) probes.insert(probes.end(), members[b].begin(), members[b].end());
  auto exact = [&](std::size_t i) {
    const Eigen::Vector3d x = position_of(snap, i);
    double phi = uniform_sphere_potential(G, M, body.radius, (x - body.position).norm());
    for (std::size_t p : probes)
      if (p != i) phi -= G * snap.mass[p] / (x - position_of(snap, p)).norm();
    return phi;
  };
  auto rel_error = [&](std::size_t i) {
    const double ref = exact(i);
    const double err = std::abs(snap.potential[i] - ref) / std::abs(ref);
    return std::isfinite(err) ? err : kInf;
  };
  double sum2 = 0.0, worst = 0.0, mean = 0.0;
  for (std::size_t i : inside) {
    const double err = rel_error(i);
    sum2 += err * err;
    worst = std::max(worst, err);
    mean += (snap.potential[i] - exact(i)) / std::abs(exact(i));
  }
  double probe_worst = 0.0;
  for (std::size_t p : probes) probe_worst = std::max(probe_worst, rel_error(p));

  CheckResult r = result_for(run, s, &snap);
  const double n = static_cast<double>(inside.size());
  r.metrics.push_back(thresholded(s, "rms_rel_error", std::sqrt(sum2 / n)));
  r.metrics.push_back(thresholded(s, "max_rel_error", worst));
  if (!probes.empty()) r.metrics.push_back(thresholded(s, "probe_max_rel_error", probe_worst));
  r.metrics.push_back(info("mean_rel_offset", mean / n));
  r.metrics.push_back(info("sphere_nodes", n));
  r.metrics.push_back(info("probes", static_cast<double>(probes.size())));
  r.metrics.push_back(info("central_potential_exact", uniform_sphere_potential(G, M, body.radius, 0.0)));
  return r;
}

}  // namespace

bool CheckResult::passed() const {
  return std::all_of(metrics.begin(), metrics.end(), [](const Metric& m) { return m.passed; });
}

const std::vector<VerificationProblem>& verification_problems() {
  static const std::vector<VerificationProblem> list{
      {"sod",
       "Sod shock tube: the last snapshot against the exact Riemann solution (Toro ch. 4)",
       {{"density_l1", 1.5e-2, true, "mean |rho - rho_exact| within half_width of the interface [kg/m^3]"},
        {"pressure_l1", kInf, true, "mean |P - P_exact| [Pa] (for information unless given)"},
        {"velocity_l1", kInf, true, "mean |v_x - u_exact| [m/s] (for information unless given)"},
        {"half_width", 0.5, false, "particles with |x - x0| below this are compared [m]"}}},
      {"sedov",
       "Sedov-Taylor blast: shock radius against xi0 (E t^2/rho)^(1/5), and total-energy conservation",
       {{"shock_radius_rel_error", 0.03, true, "|R - R_exact| / R_exact"},
        {"energy_drift", 5e-4, true, "max |e_tot - e_tot[0]| / |e_tot[0]| (diagnostics.csv)"},
        {"bin_width", 0.0, false, "radial bin width [m]; 0: the initial spacing (V/N)^(1/3)"},
        {"xi0", kSedovXi0Gamma5Over3, false, "Sedov constant (1.15167: gamma = 5/3, 3D)"},
        {"density_l1", kInf, true,
         "sum V_i |rho_i - rho_exact(r_i)| / sum V_i [kg/m^3], V_i = m_i / rho_i, against the self-similar profile, "
         "over the particles within l1_radius R_exact (ideal gas, 1 < gamma < 2; for information unless given)"},
        {"l1_radius", 1.5, false, "density_l1 compares the particles within this many R_exact of the centre"}}},
      {"static",
       "A body at rest stays at rest: max |v| / max c_s in the last snapshot",
       {{"max_speed_over_sound_speed", 1e-12, true, "max |v| / max c_s"},
        {"max_density_deviation", kInf, true, "max |rho / rho_first - 1| (for information unless given)"}}},
      {"shock",
       "Symmetric planar impact: the shocked plateau against the Rankine-Hugoniot state of the EOS",
       {{"plateau_density_rel_error", 0.05, true, "|median rho - rho1| / rho1 on 0.25 D < |x - x0| < 0.75 D"},
        {"plateau_pressure_rel_error", 0.05, true, "|median P - P1| / P1 on the plateau"},
        {"shock_position_rel_error", kInf, true, "|x_shock - D| / D (for information unless given)"},
        {"bin_width", 0.0, false, "bin width locating the shock [m]; 0: the initial spacing (V/N)^(1/3)"}}},
      {"evrard",
       "Evrard collapse (rho ~ 1/r gas sphere under self-gravity): total-energy conservation to run.end_time",
       {{"energy_error", 2e-3, true, "max |E_tot(t) - E_tot(0)| / |E_pot(0)| (diagnostics.csv)"}}},
      {"settled",
       "A hydrostatic body left alone sits still: v_rms / v_esc at the end and the drift of its rms radius",
       {{"v_rms_over_v_esc", 1e-2, true, "sqrt(sum m |v - v_com|^2 / M) / sqrt(2 G M / R) in the last snapshot"},
        {"radius_drift", 1e-2, true, "|r_rms(end) / r_rms(start) - 1|, r_rms the mass-weighted rms radius about the centre of mass"}}},
      {"momentum",
       "Conservation of linear and angular momentum over diagnostics.csv",
       {{"linear_momentum_drift", 1e-12, true, "max |p(t) - p(0)| / sum m |v|"},
        {"angular_momentum_drift", 1e-12, true,
         "max |l(t) - l(0)| / sum m |x| |v| (for information in a periodic domain unless given)"}}},
      {"kepler",
       "Two point masses on a bound orbit for a whole number of periods: the orbit closes, energy and angular momentum are kept",
       {{"closure_error", 3e-3, true, "|r(t_end) - r(0)| / a of the separation vector r = x2 - x1"},
        {"energy_drift", 1.5e-4, true, "max |e_tot - e_tot[0]| / (G m1 m2 / 2a) (diagnostics.csv)"},
        {"angular_momentum_drift", 1e-12, true, "max |l(t) - l(0)| / (m1 m2 / (m1 + m2) |r x v|) (diagnostics.csv)"},
        {"semi_major_axis_change", kInf, true, "|a(t_end) - a| / a (for information unless given)"},
        {"eccentricity_change", kInf, true, "|e(t_end) - e| (for information unless given)"},
        {"period_tolerance", 1e-6, false, "run.end_time / P may differ from a whole number by this much"}}},
      {"sphere-potential",
       "One uniform sphere (and optional point-mass probes): Potentials at t = 0 against -G M (3 R^2 - r^2) / (2 R^3) "
       "inside, -G M / r outside",
       {{"rms_rel_error", 1e-2, true, "rms over the sphere's nodes of |phi - phi_exact| / |phi_exact|"},
        {"max_rel_error", 1.2e-2, true, "max over the sphere's nodes of |phi - phi_exact| / |phi_exact|"},
        {"probe_max_rel_error", 1e-3, true, "max over the single-node probe bodies of |phi - phi_exact| / |phi_exact|"}}},
  };
  return list;
}

std::vector<std::string> verification_problem_names() {
  std::vector<std::string> names;
  for (const auto& p : verification_problems()) names.push_back(p.name);
  return names;
}

namespace {

// Runs one check, naming the problem in the messages of the readers' errors ("verify sod: snapshot
// '...' has no Pressures dataset"); scenario errors keep their file:line:column form.
using CheckFunction = CheckResult (*)(const fs::path&, PluginLoader&, const Settings&);
CheckResult run_named(const char* name, CheckFunction f, const fs::path& run_dir, PluginLoader& loader,
                      const Tolerances& t) {
  const Settings s(problem(name), t);
  try {
    return f(run_dir, loader, s);
  } catch (const ScenarioError&) {
    throw;
  } catch (const sdk::InputError& e) {
    const std::string msg = e.what();
    if (msg.rfind("verify ", 0) == 0) throw;
    throw sdk::InputError("verify " + s.problem() + ": " + msg);
  }
}

}  // namespace

CheckResult check_sod(const fs::path& run_dir, PluginLoader& loader, const Tolerances& t) {
  return run_named("sod", sod, run_dir, loader, t);
}
CheckResult check_sedov(const fs::path& run_dir, PluginLoader& loader, const Tolerances& t) {
  return run_named("sedov", sedov, run_dir, loader, t);
}
CheckResult check_static(const fs::path& run_dir, PluginLoader& loader, const Tolerances& t) {
  return run_named("static", static_body, run_dir, loader, t);
}
CheckResult check_shock(const fs::path& run_dir, PluginLoader& loader, const Tolerances& t) {
  return run_named("shock", shock, run_dir, loader, t);
}
CheckResult check_momentum(const fs::path& run_dir, PluginLoader& loader, const Tolerances& t) {
  return run_named("momentum", momentum, run_dir, loader, t);
}
CheckResult check_kepler(const fs::path& run_dir, PluginLoader& loader, const Tolerances& t) {
  return run_named("kepler", kepler, run_dir, loader, t);
}
CheckResult check_sphere_potential(const fs::path& run_dir, PluginLoader& loader, const Tolerances& t) {
  return run_named("sphere-potential", sphere_potential, run_dir, loader, t);
}
CheckResult check_evrard(const fs::path& run_dir, PluginLoader& loader, const Tolerances& t) {
  return run_named("evrard", evrard, run_dir, loader, t);
}

CheckResult run_check(std::string_view name, const fs::path& run_dir, PluginLoader& loader, const Tolerances& t) {
  const VerificationProblem& p = problem(name);  // the did-you-mean for an unknown name
  if (p.name == "sod") return check_sod(run_dir, loader, t);
  if (p.name == "sedov") return check_sedov(run_dir, loader, t);
  if (p.name == "static") return check_static(run_dir, loader, t);
  if (p.name == "shock") return check_shock(run_dir, loader, t);
  if (p.name == "kepler") return check_kepler(run_dir, loader, t);
  if (p.name == "sphere-potential") return check_sphere_potential(run_dir, loader, t);
  if (p.name == "evrard") return check_evrard(run_dir, loader, t);
  if (p.name == "settled") return run_named("settled", settled, run_dir, loader, t);
  return check_momentum(run_dir, loader, t);
}

}  // namespace ejecta::core::verification
