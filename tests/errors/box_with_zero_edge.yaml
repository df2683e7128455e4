# A box body with an edge of length zero.
# expect: tests/errors/box_with_zero_edge.yaml:8:43: error: bodies.cube.size: every edge must be > 0, got 0 m for edge y
schema_version: 1
domain: {periodic: xyz, lower: [-1, -1, -1], upper: [1, 1, 1]}
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  cube: {material: gas, shape: box, size: [2, 0, 2], density: 1, internal_energy: 1, placer: grid, nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1, max_steps: 3}
