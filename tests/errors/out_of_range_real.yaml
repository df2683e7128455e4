# A negative softening factor.
# expect: tests/errors/out_of_range_real.yaml:7:47: error: physics.gravity.softening_factor = -1 is out of range: expected softening_factor > 0, finite
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: -1}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
