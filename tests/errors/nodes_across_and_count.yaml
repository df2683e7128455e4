# Both ways of giving the resolution.
# expect: tests/errors/nodes_across_and_count.yaml:5:89: error: bodies.sphere.count: give only one of 'nodes_across' and 'count' (both are set)
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6, count: 100}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
