# An empty plugin folder: a bare tag (`!build`, a typo for `build`) or "" is no folder name
# (the fuzzer found that this crashed the loader).
# expect: tests/errors/plugin_paths_empty_entry.yaml:5:23: error: plugin_paths[1]: an empty folder name: give a folder, relative to the scenario file or absolute
schema_version: 1
plugin_paths: [build, !build]
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
