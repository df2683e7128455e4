# An infinite adiabatic index: above its lower bound, but not a number a gas can have.
# expect: tests/errors/not_finite.yaml:5:32: error: materials.gas.gamma = .inf is out of range: expected gamma > 1, finite
schema_version: 1
materials:
  gas: {eos: ideal-gas, gamma: .inf}
bodies:
  cube: {material: gas, shape: box, size: [2, 2, 2], density: 1, internal_energy: 1, placer: grid, nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1, max_steps: 3}
