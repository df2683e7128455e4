# A periodic domain without its corners lower and upper.
# expect: tests/errors/domain_periodic_without_corners.yaml:4:9: error: domain: a periodic box needs 'lower' and 'upper' (its corners, e.g. lower: [-1 m, -0.05 m, -0.05 m], upper: [1 m, 0.05 m, 0.05 m])
schema_version: 1
domain: {periodic: xyz}
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  cube: {material: gas, shape: box, size: [2, 2, 2], density: 1, internal_energy: 1, placer: grid, nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1, max_steps: 3}
