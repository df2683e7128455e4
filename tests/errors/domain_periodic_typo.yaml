# A misspelt list of periodic axes.
# expect: tests/errors/domain_periodic_typo.yaml:4:20: error: domain.periodic: expected one of none, x, y, z, xy, xz, yz, xyz, got 'xyzz'; did you mean 'xyz'?
schema_version: 1
domain: {periodic: xyzz, lower: [-1, -1, -1], upper: [1, 1, 1]}
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  cube: {material: gas, shape: box, size: [2, 2, 2], density: 1, internal_energy: 1, placer: grid, nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1, max_steps: 3}
