// The core's own scenario sections, declared like any component's parameters so that the same
// declarations validate input, fill resolved.yaml and generate docs/reference.md.
#include "ejecta/core/limits.hpp"
#include "ejecta/core/scenario.hpp"

namespace ejecta::core {

using sdk::ParameterSchema;
namespace dim = sdk::dim;

namespace {

// One function per section, in the order docs/reference.md lists them.
CoreSection top_level_section() {
  ParameterSchema p;
  p.integer("schema_version", "Version of the scenario format; this ejecta reads 1").required().range(1, 1);
  p.string_list("plugin_paths", "Extra folders to search for plugin libraries (relative to the scenario file); searched first")
      .def(std::vector<std::string>{});
  return {"(top level)", "Sections: schema_version, plugin_paths, domain, materials, bodies, impact, physics, timestep, run, output, analysis.", p};
}

CoreSection domain_section() {
  ParameterSchema p;
  p.choice("periodic", {"none", "x", "y", "z", "xy", "xz", "yz", "xyz"},
           "Axes along which the box from `lower` to `upper` is periodic; none: open space (impacts)")
      .def(std::string{"none"});
  p.vec3("lower", dim::length, "Lower corner of the periodic box");
  p.vec3("upper", dim::length, "Upper corner of the periodic box");
  return {"domain", "Open space by default; a box periodic along some axes for verification problems (no self-gravity there).", p};
}

CoreSection body_section() {
  ParameterSchema p;
  p.string("material", "Name of the body's material (a key of `materials`); optional for gravity-only scenes");
  p.choice("shape", {"sphere", "box"}, "A sphere of `radius` (moons) or a box of edge lengths `size` (verification problems)")
      .def(std::string{"sphere"});
  p.real("radius", dim::length, "Radius of the body (a sphere)").positive();
  p.vec3("size", dim::length, "Edge lengths of the body (a box), centred on `position`");
  p.string("placer", "Node placer that fills the sphere (a placer component: `ejecta plugins`)").required();
  p.integer("nodes_across", "Nodes along a diameter (give this or `count`)").min(2);
  p.integer("count", "Approximate number of nodes (give this or `nodes_across`)").min(1);
  p.real("density", dim::density, "Mean density (the density everywhere unless `profile` is set), so the mass is density x volume; "
         "default: the material's reference density").positive();
  p.choice("profile", {"uniform", "power-law", "plummer"},
           "Radial density profile of a sphere: uniform, power-law rho ~ r^-n (`profile_exponent`; n = 1: the Evrard collapse) "
           "or plummer rho ~ (r^2 + a^2)^(-5/2) truncated at `radius` (`scale_radius`). Placed nodes are moved radially so "
           "that equal-mass nodes follow it; hydro nodes start at its density")
      .def(std::string{"uniform"});
  p.real("profile_exponent", dim::none, "n of profile: power-law, rho ~ r^-n (0 <= n < 3); unset: 1 (Evrard)")
      .min(0.0).max(3.0, true);
  p.real("scale_radius", dim::length, "Scale radius a of profile: plummer (required there)").positive();
  p.vec3("position", dim::length, "Position of the body's centre").def(Eigen::Vector3d::Zero().eval());
  p.vec3("velocity", dim::speed, "Velocity of the body").def(Eigen::Vector3d::Zero().eval());
  p.real("internal_energy", dim::specific_energy, "Initial specific internal energy (hydro scenes)").def(0.0).min(0.0);
  p.real("blast_energy", dim::energy, "Energy added as internal energy to the nodes within `blast_radius` of the body's centre, "
         "shared by mass (a point explosion: the Sedov-Taylor problem)").def(0.0).min(0.0);
  p.real("blast_radius", dim::length, "Radius of the region that receives `blast_energy`; unset: the one node nearest the centre").positive();
  p.integer("seed", "Seed for placers that draw random numbers").def(std::int64_t{0}).min(0);
  p.choice("hydrostatic", {"none", "first-order", "exact"},
           "Start a sphere in hydrostatic equilibrium through its material's EOS: none (uniform density), "
           "first-order (the seed's A3 pressure p(r) = 2 pi/3 G rho_bar^2 (R^2 - r^2) inverted through the EOS) or "
           "exact (dP/dr = -G m(r) rho / r^2 integrated with the EOS, shooting on the mass). The mass then follows "
           "from the EOS: no `density` or `profile`. Nodes are moved radially to the profile")
      .def(std::string{"none"});
  p.choice("internal_energy_profile", {"constant", "cold"},
           "Initial specific internal energy: constant (every node at `internal_energy`) or cold (u = 0, "
           "no `internal_energy`); a hydrostatic profile is built at that u")
      .def(std::string{"constant"});
  p.real("relax", dim::none, "Settle the body alone before the run, for this many of its own clock times "
         "(`relax_clock`), its velocities damped; 0: no settling. The settling run is written to "
         "<output>/relax/NAME").def(0.0).min(0.0);
  p.choice("relax_clock", {"gravity", "sound-crossing"},
           "Clock of `relax` and `relax_damping`: the body's gravity time (G rho_bar)^-1/2 or its sound-crossing "
           "time 2R / c_s (c_s at the mean density)").def(std::string{"gravity"});
  p.real("relax_damping", dim::none, "Damping time of the settling, in clock times: dv/dt = -v / tau")
      .def(0.25).positive();
  // Which keys go together. Giving neither nodes_across nor count is refused by the loader
  // except for the impact's impactor, which depends on another section.
  p.required_with("radius", "shape", {"sphere"});
  p.only_with("radius", "shape", {"sphere"});
  p.required_with("size", "shape", {"box"});
  p.only_with("size", "shape", {"box"});
  p.at_most_one_of({"nodes_across", "count"})
      .because("one is needed; only the impact's impactor may give neither, its count then matching the target's node mass");
  p.only_with("profile_exponent", "profile", {"power-law"});
  p.only_with("scale_radius", "profile", {"plummer"});
  p.required_with("scale_radius", "profile", {"plummer"});
  return {"bodies.NAME", "One entry per body; the placer's own parameters sit beside these keys.", p};
}

CoreSection impact_section() {
  ParameterSchema p;
  p.string("target", "The body that is hit (a key of `bodies`; it stays at the origin before the frame shift)").required();
  p.string("impactor", "The body that hits it (a key of `bodies`); with neither `nodes_across` nor `count` its "
           "node count is chosen to match the target's node mass").required();
  p.real("speed", dim::speed, "Impact speed: the impactor's velocity relative to the target").required().positive();
  p.real("angle", dim::angle, "Impact angle between the line of centres at contact and the velocity; 0: head-on")
      .def(0.0).min(0.0).max(1.5707963267948966, true);
  p.real("offset_angle", dim::angle, "Small tilt of the line of centres out of the impact plane, to break the "
         "lattice symmetry (the seed sets the impactor 'a few degrees above the target')")
      .def(0.05235987755982988).min(0.0).max(0.5235987755982988);
  p.real("separation", dim::length, "Gap between the two surfaces at the start; 0: touching").def(0.0).min(0.0);
  p.real("node_mass_ratio_limit", dim::none, "Largest node-mass ratio between impactor and target accepted "
         "(either way up); raise it to run a mismatched pair anyway").def(1.1).min(1.0);
  p.choice("frame", {"centre-of-momentum", "target"},
           "Frame of the run: the centre of momentum (the whole system at rest at the origin) or the target's rest frame")
      .def(std::string{"centre-of-momentum"});
  return {"impact", "Places two bodies for a collision: the impactor touching the target, moving at `speed`; "
                         "sets their positions and velocities (give neither in `bodies`).", p};
}

CoreSection hydro_section() {
  ParameterSchema p;
  p.string("kernel", "SPH smoothing kernel (a kernel component: `ejecta plugins`)").def(std::string{"cubic-spline"}).names("kernel");
  return {"physics.hydro", "Beside `solver:` and these keys sit the hydro solver's own parameters.", p};
}

CoreSection gravity_section() {
  ParameterSchema p;
  p.string("softening_kernel",
           "Law that softens each particle's gravity: a kernel component (the particle's mass smeared "
           "with the kernel at the softening length, exactly Newtonian beyond its support), `plummer` "
           "(-G m / sqrt(r^2 + eps^2); direct sum only), or `auto`: the hydro kernel in a scene with "
           "hydro (kernel-consistent softening), cubic-spline otherwise")
      .def(std::string{"auto"})
      .names("kernel")
      .or_words({"auto", "plummer"});
  return {"physics.gravity", "Beside `solver:` and these keys sit the gravity solver's own parameters.", p};
}

CoreSection timestep_section() {
  ParameterSchema p;
  p.real("dt_max", dim::time, "Largest step allowed; unset or .inf: no cap").positive().infinite_allowed();
  p.real("dt_min_fraction", dim::none,
         "The run stops with an error when the step falls below this fraction of run.end_time")
      .def(1e-12).positive().max(1.0);
  p.integer("bin_limit",
            "run.timesteps: individual: the largest difference in time bins between hydro neighbours (the Saitoh & "
            "Makino 2009 limiter; 2: steps at most 4x a neighbour's; 0: neighbours share a bin, more accurate and slower)")
      .def(std::int64_t{2}).min(0).max(8);
  return {"timestep", "Beside these keys, one entry per timestep criterion (`acceleration: {fraction: 0.25}`); the step is the smallest vote.", p};
}

CoreSection run_section() {
  ParameterSchema p;
  p.real("end_time", dim::time, "Simulated time at which the run stops (scene units: t_grav, t_ff of the target: the impact's, else the most massive body)")
      .required().positive();
  p.integer("max_steps", "The run stops after this many steps (individual time steps: at the end of the block in which it is reached)").def(std::int64_t{1000000}).min(0);
  p.choice("timesteps", {"global", "individual"},
           "global: every particle takes the smallest step any criterion asks for; individual: each takes its own "
           "in power-of-two time bins (docs/timesteps.md), with only the particles whose step ends computed")
      .def(std::string{"global"});
  p.integer("tree_leaf_size",
            "Largest number of particles in a leaf of the simulation's one octree (shared by hydro's neighbour "
            "search, octree gravity and the analysis passes)")
      .def(std::int64_t{32}).min(1).max(1024);
  p.integer("tree_rebuild_every",
            "Steps between rebuilds of the octree; in between it is refitted (boxes recomputed for the new "
            "positions, order kept). 1: rebuild every step")
      .def(std::int64_t{1}).min(1);
  p.boolean("morton_resort",
            "Re-sort the particle store into the octree's Morton order whenever locality has decayed (more "
            "than a fifth of consecutive tree places far apart in the store), at a step or block boundary; "
            "neighbours then sit close in memory. Snapshots list particles in store order (ParticleIDs name them)")
      .def(true);
  p.integer("checkpoint_every", "Steps between checkpoints; 0: none").def(std::int64_t{0}).min(0);
  p.integer("checkpoint_keep", "How many of the latest checkpoints to keep").def(std::int64_t{2}).min(1);
  p.integer("threads", "OpenMP threads; 0: OpenMP's default (all cores); also --threads").def(std::int64_t{0}).min(0).max(kMaxThreads);
  p.string("restart", "Checkpoint file to continue from (also --restart)");
  return {"run", "The time loop.", p};
}

CoreSection output_section() {
  ParameterSchema p;
  p.string("directory", "Output folder (also --out); default: output/<scenario name>").def(std::string{});
  p.real("snapshot_every", dim::time, "Simulated time between snapshots; unset: first and last only").positive();
  p.integer("diagnostics_every", "Steps between rows of diagnostics.csv").def(std::int64_t{1}).min(1);
  p.real("progress_interval", dim::time, "Wall-clock seconds between progress lines").def(2.0).min(0.0);
  return {"output", "Snapshots (snapshot_NNNN.h5 + .xmf), diagnostics.csv, manifest.json, resolved.yaml.", p};
}

CoreSection analysis_section() {
  ParameterSchema p;
  p.choice("at", {"none", "start", "end", "both"}, "Run the pass at the start, the end, both or neither").def(std::string{"end"});
  p.integer("every_steps", "Also run it every N steps; 0: never").def(std::int64_t{0}).min(0);
  p.real("every_time", dim::time, "Also run it every so much simulated time; unset: never").positive();
  p.string("stop_when_steady",
           "Stop the run when this value of the pass (such as bound_fraction) has changed by less than "
           "steady_tolerance over the last steady_over of simulated time; needs every_time or every_steps. "
           "\"\": never").def(std::string{});
  p.real("steady_tolerance", dim::none, "Largest change of the stop_when_steady value that counts as steady")
      .def(1e-3).positive();
  p.real("steady_over", dim::time, "The interval over which stop_when_steady looks for a change (such as 0.5 t_grav)")
      .positive();
  return {"analysis.NAME", "One entry per analysis pass; the pass's own parameters sit beside these keys.", p};
}

}  // namespace

const std::vector<CoreSection>& core_sections() {
  static const std::vector<CoreSection> sections{top_level_section(), domain_section(),   body_section(),
                                                 impact_section(),    hydro_section(),    gravity_section(),
                                                 timestep_section(),  run_section(),      output_section(),
                                                 analysis_section()};
  return sections;
}

}  // namespace ejecta::core
