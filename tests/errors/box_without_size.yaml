# A box body without its edge lengths.
# expect: tests/errors/box_without_size.yaml:8:9: error: missing required key 'size' in bodies.cube (`shape: box` needs it)
schema_version: 1
domain: {periodic: xyz, lower: [-1, -1, -1], upper: [1, 1, 1]}
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  cube: {material: gas, shape: box, density: 1, internal_energy: 1, placer: grid, nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1, max_steps: 3}
