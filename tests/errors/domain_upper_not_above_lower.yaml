# A periodic box of zero length along y (upper = lower).
# expect: tests/errors/domain_upper_not_above_lower.yaml:4:53: error: domain.upper: along y the box must have upper > lower, got -1 m to -1 m
schema_version: 1
domain: {periodic: xyz, lower: [-1, -1, -1], upper: [1, -1, 1]}
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  cube: {material: gas, shape: box, size: [2, 2, 2], density: 1, internal_energy: 1, placer: grid, nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1, max_steps: 3}
