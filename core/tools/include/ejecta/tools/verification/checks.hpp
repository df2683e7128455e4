#pragma once
// Verification checks: each reads a finished run's output folder (resolved.yaml, the snapshots,
// diagnostics.csv), compares it with an independent reference solution and returns named
// metrics with thresholds. `ejecta verify PROBLEM RUN_DIR` prints them.
//
//   sod       Sod shock tube: bodies `left` and `right` (boxes, one ideal-gas material); the last
//             snapshot against the exact Riemann solution (riemann.hpp) at its time, over the
//             particles within half_width of the interface x0 = left.position.x + left.size.x/2:
//             density_l1 = mean |rho_i - rho_exact(x_i)| [kg/m^3] (threshold 1.5e-2), and the
//             same for pressure (pressure_l1 [Pa]) and v_x (velocity_l1 [m/s]), for information.
//   sedov     Sedov-Taylor blast: the first body (blast_energy E, density rho, centred on its
//             position; nearest image in a periodic box): shock_radius_rel_error = |R - R_exact| /
//             R_exact, R measured from the binned density peak (sedov.hpp) of the last snapshot,
//             R_exact = xi0 (E t^2/rho)^(1/5) (threshold 0.03); energy_drift = max |e_tot -
//             e_tot[0]| / |e_tot[0]| over diagnostics.csv (threshold 5e-4); for an ideal gas,
//             density_l1 = sum V_i |rho_i - rho_exact(r_i)| / sum V_i [kg/m^3] (V_i = m_i / rho_i:
//             the L1 norm over the volume) against the self-similar profile (sedov.hpp:
//             SedovProfile) over the particles within l1_radius (1.5) R_exact, for information.
//   static    A body that should stay at rest: max_speed_over_sound_speed = max |v| / max c_s in the
//             last snapshot (threshold 1e-12); max_density_deviation = max |rho/rho_first - 1|
//             against the first snapshot, particle by particle (by ParticleIDs), for information.
//   shock     Symmetric planar impact: bodies `left` and `right` of one material moving at +u_p and
//             -u_p; the Rankine-Hugoniot state (hugoniot.hpp) of the material's EOS at (density,
//             internal_energy, u_p). Each shock has travelled D = (U_s - u_p) t from x0; on the
//             plateau 0.25 D < |x - x0| < 0.75 D the median density and pressure are compared with
//             rho1 and P1: plateau_density_rel_error, plateau_pressure_rel_error (threshold 0.05
//             each); the measured shock position (where the binned density crosses (rho0 + rho1)/2,
//             both sides averaged) against D, for information.
//   momentum  Conservation from diagnostics.csv: linear_momentum_drift = max |p(t) - p(0)| /
//             sum_i m_i |v_i| and angular_momentum_drift = max |l(t) - l(0)| / sum_i m_i |x_i| |v_i|,
//             the sums over the first snapshot (the last when everything starts at rest);
//             threshold 1e-12 each. In a periodic domain angular momentum is not conserved
//             (positions wrap), so there its drift is for information unless a threshold is given.
//   kepler    Two point masses (exactly two bodies of one node each, gravity only): a, e and the
//             period P = 2 pi sqrt(a^3 / (G (m1 + m2))) from the initial separation r and relative
//             velocity v in resolved.yaml (vis-viva: 1/a = 2/|r| - |v|^2 / (G (m1 + m2))); the run must
//             end after a whole number of periods (within period_tolerance) with its last snapshot at
//             run.end_time. closure_error = |r(t_end) - r(0)| / a (threshold 3e-3);
//             energy_drift = max |e_tot - e_tot[0]| / (G m1 m2 / 2a) (threshold 1.5e-4) and
//             angular_momentum_drift = max |l - l[0]| / (m1 m2 / (m1 + m2) |r x v|) (threshold 1e-12)
//             over diagnostics.csv; semi_major_axis_change |a_end - a| / a and eccentricity_change
//             |e_end - e| from the last snapshot, for information. The thresholds sit above
//             scenarios/verification/kepler.yaml (fixed step P/1000: closure 2.25e-3, energy 1.05e-4,
//             both falling as dt^2): they pass for dt <= P/866 and fail at P/500.
//   sphere-potential  One uniform sphere (the one body of several nodes; any other body must be a
//             single-node probe): the first snapshot's Potentials (t = 0) against
//             phi = -G M (3 R^2 - r^2) / (2 R^3) inside R and -G M / r outside (M the sphere's mass as
//             placed, R its radius, r from its centre), plus -G m_p / |x - x_p| for every probe p.
//             rms_rel_error and max_rel_error of |phi - phi_exact| / |phi_exact| over the sphere's
//             nodes (thresholds 1e-2, 1.2e-2), probe_max_rel_error over the probes (threshold 1e-3);
//             mean_rel_offset (signed) for information. The thresholds sit above
//             scenarios/verification/sphere_potential.yaml (20 nodes across: rms 6.9e-3, max 8.5e-3,
//             probes 5.7e-4 at 1.5 R); the interior error is an offset of about 0.7 (d/R)^2 (the lattice
//             sum lacks each node's own mass), so a coarser sphere needs larger thresholds.
//   evrard    Evrard (1988) collapse: one sphere of ideal gas with rho ~ 1/r (profile: power-law,
//             profile_exponent: 1), at rest, with physics.gravity and physics.hydro, run to its
//             run.end_time (the last snapshot's time; a run that stopped early is refused):
//             energy_error = max_t |E_tot(t) - E_tot(0)| / |E_pot(0)| over diagnostics.csv
//             (threshold 2e-3). For information: t_over_t_ff (the time reached in free-fall times
//             of the mean density), kinetic_energy_peak = max E_kin / |E_pot(0)|,
//             thermal_energy_gain = max E_int / E_int(0), potential_energy_initial [J],
//             internal_energy_over_gm_r = u / (G M / R) (0.05 in Evrard's setup) and gamma.
//
// Every threshold, and each problem's parameters (sod: half_width; sedov: bin_width, xi0;
// shock: bin_width), can be overridden by name (Tolerances; `--tolerance NAME=VALUE`). A metric
// whose threshold is +inf is reported for information and always passes.
//
// Bad input (a missing folder, resolved.yaml or snapshot, a scenario that is not the problem's
// setup, an unknown tolerance name) throws sdk::InputError naming the path or key.
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace ejecta::core {
class PluginLoader;
}

namespace ejecta::core::verification {

struct Metric {
  std::string name;
  double value = 0.0;
  double threshold = std::numeric_limits<double>::infinity();  // +inf: for information
  bool passed = true;  // threshold is +inf, or value <= threshold (a NaN value fails)
  bool informational() const { return threshold == std::numeric_limits<double>::infinity(); }
};

struct CheckResult {
  std::string name;                 // the problem: "sod", ...
  std::filesystem::path run_dir;
  std::filesystem::path snapshot;   // the snapshot compared (the last one)
  double time = 0.0;                // its time [s]
  std::vector<Metric> metrics;
  bool passed() const;              // every metric passed
};

// A threshold or a parameter of a problem, settable by name.
struct CheckSetting {
  std::string name;
  double default_value = 0.0;
  bool threshold = true;  // false: a parameter of the check (half_width, bin_width, xi0)
  std::string doc;
};

struct VerificationProblem {
  std::string name, doc;
  std::vector<CheckSetting> settings;
};

// Every problem described above (sod, sedov, ..., kepler, sphere-potential), with its settings.
const std::vector<VerificationProblem>& verification_problems();
std::vector<std::string> verification_problem_names();

// Overrides of thresholds and parameters by setting name (SI values).
using Tolerances = std::map<std::string, double, std::less<>>;

// The scenario is read from RUN_DIR/resolved.yaml through `loader` (its EOS plugins are needed).
CheckResult check_sod(const std::filesystem::path& run_dir, PluginLoader& loader, const Tolerances& tolerances = {});
CheckResult check_sedov(const std::filesystem::path& run_dir, PluginLoader& loader, const Tolerances& tolerances = {});
CheckResult check_static(const std::filesystem::path& run_dir, PluginLoader& loader, const Tolerances& tolerances = {});
CheckResult check_shock(const std::filesystem::path& run_dir, PluginLoader& loader, const Tolerances& tolerances = {});
CheckResult check_momentum(const std::filesystem::path& run_dir, PluginLoader& loader,
                           const Tolerances& tolerances = {});
CheckResult check_kepler(const std::filesystem::path& run_dir, PluginLoader& loader, const Tolerances& tolerances = {});
CheckResult check_sphere_potential(const std::filesystem::path& run_dir, PluginLoader& loader,
                                   const Tolerances& tolerances = {});
CheckResult check_evrard(const std::filesystem::path& run_dir, PluginLoader& loader, const Tolerances& tolerances = {});

// Dispatches by problem name; an unknown name throws sdk::InputError with a did-you-mean.
CheckResult run_check(std::string_view problem, const std::filesystem::path& run_dir, PluginLoader& loader,
                      const Tolerances& tolerances = {});

}  // namespace ejecta::core::verification
