#pragma once
// A scenario: the YAML file a user writes, validated against every declared parameter schema
// before anything runs, with all defaults made explicit (resolved.yaml). A Scenario is data: the
// loader validates and resolves, and creates no component and solves nothing. What follows from
// the bodies' materials (a density from the EOS, a hydrostatic structure, the scene units
// t_grav and t_ff, the impact geometry) is added by the initial-conditions stage
// (initial_conditions.hpp), which the Simulation runs.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ejecta/core/hydrostatic.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/radial_profile.hpp"
#include "ejecta/sdk/domain.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "ejecta/sdk/placer.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::core {

class PluginLoader;

struct ComponentChoice {
  std::string kind, name;
  sdk::Parameters params;
};

struct MaterialSpec {
  std::string name;
  ComponentChoice eos;
  SourceLocation where;  // the material's map, for errors of its EOS
};

struct BodySpec {
  std::string name;
  SourceLocation where;  // the body's map, for errors found while building it
  int material = -1;  // index into Scenario::materials, -1 for none
  sdk::BodyShape shape = sdk::BodyShape::sphere;
  double radius = 0.0, density = 0.0, internal_energy = 0.0;  // density: the mean density
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box edges
  // Radial density profile of a sphere (radial_profile.hpp); `density` stays the mean, so the
  // mass is density x volume whatever the profile.
  ProfileKind profile = ProfileKind::uniform;
  double profile_exponent = 1.0;  // power-law: rho ~ r^-n
  double scale_radius = 0.0;      // plummer: a [m]
  // Hydrostatic bodies (bodies.NAME.hydrostatic) carry their solved structure; `profile` is then
  // `tabulated` and `density` the structure's mean density.
  HydrostaticMethod hydrostatic = HydrostaticMethod::none;
  SourceLocation hydrostatic_where;  // of the `hydrostatic` key, for errors solving the structure
  // Filled by the initial-conditions stage: the solved structure, and it as a density profile.
  std::shared_ptr<const HydrostaticProfile> structure;
  std::shared_ptr<const DensityProfile> table;
  // No `density` in the file: the initial-conditions stage takes the material's reference
  // density (0 until then).
  bool density_from_material = false;

  DensityProfile density_profile() const {
    return table ? *table : DensityProfile{profile, radius, density, profile_exponent, scale_radius};
  }
  bool cold = false;  // internal_energy_profile: cold (u = 0)
  // Settling alone before the run (bodies.NAME.relax): `relax` clock times with dv/dt = -v/tau,
  // tau = relax_damping clock times.
  double relax = 0.0, relax_damping = 0.25;
  bool relax_sound_clock = false;  // relax_clock: sound-crossing (else gravity)
  double blast_energy = 0.0, blast_radius = 0.0;   // point explosion (0: none / nearest node)
  std::int64_t nodes_across = 0, count = 0;
  std::uint64_t seed = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), velocity = Eigen::Vector3d::Zero();
  ComponentChoice placer;
  double volume() const;
  double mass() const { return density * volume(); }  // any profile: density is the mean
};

// The impact block: two bodies placed for a collision (Scenario::impact). The loader sets the
// bodies' positions and velocities from it; the Simulation matches the impactor's node mass.
struct ImpactSpec {
  int target = -1, impactor = -1;  // indices into Scenario::bodies
  double speed = 0.0, angle = 0.0, offset_angle = 0.0, separation = 0.0;
  double node_mass_ratio_limit = 1.1;
  bool centre_of_momentum = true;
  bool match_node_mass = false;  // the impactor gave no resolution: choose its count
  SourceLocation where;  // the `impact:` section, for errors found while placing nodes
};

struct AnalysisSpec {
  ComponentChoice pass;
  std::string at;  // none, start, end, both
  std::int64_t every_steps = 0;
  double every_time = 0.0;  // 0: not on a time cadence
  // Stop condition: the run ends when value `stop_when_steady` of this pass changed by less
  // than steady_tolerance over the last steady_over seconds ("" : none).
  std::string stop_when_steady;
  double steady_tolerance = 1e-3, steady_over = 0.0;
  SourceLocation where;  // of stop_when_steady, for the check against the pass's value names
};

struct Scenario {
  std::filesystem::path source;
  int schema_version = 1;
  std::vector<std::string> plugin_paths;
  sdk::Domain domain;  // open space unless `domain.periodic` says otherwise
  std::vector<MaterialSpec> materials;
  std::vector<BodySpec> bodies;
  std::optional<ImpactSpec> impact;
  std::optional<ComponentChoice> gravity, hydro;
  std::string hydro_kernel;  // physics.hydro.kernel
  // physics.gravity.softening_kernel as written (auto, plummer or a kernel name); the
  // Simulation resolves `auto`.
  std::string gravity_softening_kernel = "auto";
  // The softening law in effect: `plummer` or a kernel name (`auto` resolved: the hydro kernel
  // with hydro, cubic-spline without).
  std::string softening_law() const {
    if (gravity_softening_kernel != "auto") return gravity_softening_kernel;
    return hydro ? hydro_kernel : std::string("cubic-spline");
  }
  std::vector<ComponentChoice> timestep_criteria;
  sdk::Parameters timestep;  // dt_max, dt_min_fraction
  sdk::Parameters run;       // end_time, max_steps, checkpoint_every, threads, restart
  sdk::Parameters output;    // directory, snapshot_every, diagnostics_every, ...
  std::vector<AnalysisSpec> analyses;
  sdk::UnitTable scene_units;  // t_grav, t_ff of the reference body
  int reference_body = -1;     // the impact's target, else the most massive body
  std::string resolved_yaml;   // every default explicit, SI values; loads back to the same
  // What the scenario was read from, so that the initial-conditions stage can resolve it again
  // with the bodies' densities known (values in t_grav and t_ff, resolved.yaml).
  std::string source_text;
  std::vector<std::string> overrides;
  // False until the initial-conditions stage has resolved the bodies: densities from the
  // materials, hydrostatic structures, scene units, the impact's positions and velocities.
  // Before that, values written in t_grav or t_ff are placeholders and resolved_yaml is empty.
  bool bodies_resolved = false;
};

struct ScenarioOptions {
  std::vector<std::string> overrides;  // "run.end_time=2 t_grav" (--set); CLI flags map here too
};

// The bodies' densities [kg/m^3] by body name, as the initial-conditions stage found them (from
// the material's reference density or the hydrostatic structure): a second reading of the
// scenario with them resolves the scene units and resolved.yaml.
using BodyDensities = std::map<std::string, double, std::less<>>;

// Throws ScenarioError listing every problem found (unknown keys, missing keys, wrong types,
// out of range, wrong dimension, unknown component names), each with file:line:column.
Scenario load_scenario(const std::filesystem::path& file, const ScenarioOptions& options,
                       PluginLoader& loader);
Scenario load_scenario_text(const std::string& text, const std::string& display_name,
                            const ScenarioOptions& options, PluginLoader& loader,
                            const BodyDensities* densities = nullptr);

// Validates one component's parameters, given as the text of a YAML map ("{preset: ice}"),
// against its schema exactly as a scenario would (units, ranges, did-you-mean, defaults filled
// in). `source` names the text in messages ("--set", a file name); `path` prefixes keys
// ("materials.ice"). Throws ScenarioError listing every problem.
sdk::Parameters resolve_parameters(const sdk::ParameterSchema& schema, const std::string& yaml_map_text,
                                   const std::string& source, const std::string& path,
                                   const sdk::UnitTable* scene_units = nullptr);

// The schemas of the core's own sections (for validation, `ejecta describe` and the docs).
struct CoreSection {
  std::string path;  // "run", "output", "timestep", "bodies.NAME", "analysis.NAME"
  std::string doc;
  sdk::ParameterSchema schema;
};
const std::vector<CoreSection>& core_sections();

// A bare SI number as YAML writes it ("1e6", "+2", ".inf", "-.inf"); nullopt if the text is not
// one (it may then be a quantity with units: sdk::parse_quantity).
std::optional<double> parse_plain_number(const std::string& text);
// "a length [m]", "a plain number": how messages name what a key expects.
std::string describe_dimension(const sdk::Dimension& d);

// Exact, round-trippable text of a double ("1e+06", "0.1", ".inf").
std::string format_real(double v);

}  // namespace ejecta::core
