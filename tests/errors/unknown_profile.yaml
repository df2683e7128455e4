# A density profile that does not exist.
# expect: tests/errors/unknown_profile.yaml:5:60: error: bodies.sphere.profile: expected one of uniform, power-law, plummer, got 'plumer'; did you mean 'plummer'?
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, profile: plumer, scale_radius: 300 km, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
