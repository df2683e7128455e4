# A power law rho ~ r^-3 would have infinite mass.
# expect: tests/errors/profile_exponent_out_of_range.yaml:5:89: error: bodies.sphere.profile_exponent = 3 is out of range: expected 0 <= profile_exponent < 3
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, profile: power-law, profile_exponent: 3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
