#pragma once
// The EOS conformance tester: one YAML data file per material names an EOS component (in tree or
// out, found through the plugin loader), its parameters, reference states computed by hand and
// the generic checks every EOS must pass (c_s^2 > 0 everywhere in the conformance grid,
// continuity at regime switches: where peer Tillotson codes went wrong). After LAMMPS'
// YAML-driven force-style testers.
//
// Data file:
//   eos: tillotson                       # component name (kind eos)
//   plugin_paths: [build]                # optional: plugin folders, relative to this file
//   parameters: {preset: ice}            # its parameters, validated against its schema
//   units: {u_cv: 3.04e6 J/kg}           # optional: extra units for the values below
//   reference_states:                    # optional
//     - {rho: 926.17, u: 0, pressure: 9.5647e7, sound_speed: 3244.6, rel_tol: 1e-10,
//        abs_tol: 0, regime: compressed}   # pressure / sound_speed / regime each optional
//   grid: {rho: [1e-6 rho0, 20 rho0, 200, log], u: [0, 1000 u_cv, 200]}  # optional
//   checks:
//     zero_pressure_at_reference: true   # |P(rho0, 0)| <= abs_tol (default 1e-12 rho0 c_s^2)
//     positive_sound_speed_squared: {rho: [...], u: [...]}   # or true (uses `grid`)
//     continuity_at_regime_switches: true
//     monotone_in_density_compressed: true
// Values are SI numbers or quantities with units ("917 kg/m^3", "3.04 MJ/kg"); `rho0` is a
// unit equal to the EOS's reference density. A grid axis is [lo, hi, n] (linear) or
// [lo, hi, n, log] (geometric, lo > 0); a grid may also be a list of such maps. Checks given as
// `true` use `grid`, or the grid of positive_sound_speed_squared when there is no `grid`.
//
// The checks (the report has one line per check, "PASS name: ..." or "FAIL name: ...", with the
// worst value found):
//   reference_states[i]            |P - P_ref| <= max(rel_tol |P_ref|, abs_tol), same for c_s;
//                                  regime() equals the one given.
//   zero_pressure_at_reference     P(rho0, u = 0) = 0 to abs_tol.
//   positive_sound_speed_squared   c_s^2 > 0 and P, c_s finite at every grid state.
//   continuity_at_regime_switches  along each grid line (rho at fixed u, u at fixed rho), every
//                                  change of regime() is located by bisection at x*, and P and c_s
//                                  at x*(1 - 1e-9) and x*(1 + 1e-9) may differ by no more than
//                                  rel_tol (default 1e-6) of their size plus 4 times their change
//                                  over the next 2e-9 x* on either side (a kink passes, a jump
//                                  fails).
//   monotone_in_density_compressed P non-decreasing in rho at fixed u over the grid states with
//                                  rho >= rho0.
// A bad data file (missing file, invalid YAML, unknown EOS or key, wrong parameter) throws
// sdk::InputError listing every problem with file:line:column; a failed check is a report line.
#include <filesystem>
#include <string>
#include <vector>

#include "ejecta/core/plugin_loader.hpp"

namespace ejecta::core {

struct ConformanceCheck {
  std::string name;     // "reference_states[2]", "positive_sound_speed_squared", ...
  bool passed = false;
  double worst = 0.0;   // the worst value found (what it measures is in `detail`)
  std::string detail;   // one line: what was measured, the worst value and where
};

struct ConformanceReport {
  bool ok = true;                    // every check passed
  std::vector<std::string> lines;    // "PASS name: detail" / "FAIL name: detail", one per check
  std::vector<ConformanceCheck> checks;
  std::string eos;                   // the component's name
  std::filesystem::path data_file;
};

ConformanceReport run_eos_conformance(const std::filesystem::path& data_file, PluginLoader& loader);

}  // namespace ejecta::core
