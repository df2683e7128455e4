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
//             e_tot[0]| / |e_tot[0]| over diagnostics.csv (threshold 5e-4).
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

// sod, sedov, static, shock, momentum, with their settings.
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

// Dispatches by problem name; an unknown name throws sdk::InputError with a did-you-mean.
CheckResult run_check(std::string_view problem, const std::filesystem::path& run_dir, PluginLoader& loader,
                      const Tolerances& tolerances = {});

}  // namespace ejecta::core::verification
