# A box body given a radial density profile (profiles are for spheres).
# expect: tests/errors/box_with_profile.yaml:8:75: error: bodies.cube.profile: a box body is uniform; `profile: power-law` needs a sphere (`shape: sphere` with `radius`)
schema_version: 1
domain: {periodic: xyz, lower: [-1, -1, -1], upper: [1, 1, 1]}
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  cube: {material: gas, shape: box, size: [2, 2, 2], density: 1, profile: power-law, placer: grid, nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1, max_steps: 3}
