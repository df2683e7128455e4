# Self-gravity in a periodic box (no Ewald sums).
# expect: tests/errors/gravity_in_periodic_domain.yaml:8:21: error: physics.gravity.solver: self-gravity in a periodic domain is not supported (no Ewald sums); remove physics.gravity or set domain.periodic: none
schema_version: 1
domain: {periodic: xyz, lower: [-2000 km, -2000 km, -2000 km], upper: [2000 km, 2000 km, 2000 km]}
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
