# An exponent and a scale radius given to profiles that have none.
# expect: tests/errors/profile_exponent_without_power_law.yaml:6:69: error: bodies.sphere.profile_exponent: only `profile: power-law` takes 'profile_exponent' (here profile is uniform); set profile: power-law or remove profile_exponent
# expect: tests/errors/profile_exponent_without_power_law.yaml:7:81: error: bodies.moon.scale_radius: only `profile: plummer` takes 'scale_radius' (here profile is power-law); set profile: plummer or remove scale_radius
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, profile_exponent: 2, placer: grid, nodes_across: 6}
  moon: {radius: 200 km, density: 900 kg/m^3, profile: power-law, scale_radius: 50 km, placer: grid, nodes_across: 6,
         position: [3000 km, 0, 0]}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
