# A Plummer profile needs its scale radius.
# expect: tests/errors/plummer_without_scale_radius.yaml:5:11: error: missing required key 'scale_radius' in bodies.sphere (`profile: plummer` needs it)
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, profile: plummer, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
