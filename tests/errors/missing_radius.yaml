# A body without its required radius.
# expect: tests/errors/missing_radius.yaml:6:5: error: missing required key 'radius' in bodies.sphere (`shape: sphere` needs it)
schema_version: 1
bodies:
  sphere:
    density: 1000 kg/m^3
    placer: grid
    nodes_across: 6
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
