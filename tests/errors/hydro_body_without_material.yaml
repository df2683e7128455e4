# A hydro scene with a body that has no material (so no equation of state).
# expect: tests/errors/hydro_body_without_material.yaml:8:9: error: bodies.cube: a scene with physics.hydro needs a 'material' for every body (its equation of state)
schema_version: 1
domain: {periodic: xyz, lower: [-1, -1, -1], upper: [1, 1, 1]}
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  cube: {shape: box, size: [2, 2, 2], density: 1, internal_energy: 1, placer: grid, nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1, max_steps: 3}
