# A misspelt SPH kernel.
# expect: tests/errors/unknown_kernel.yaml:10:32: error: physics.hydro.kernel: unknown kernel 'cubic-splin'; did you mean 'cubic-spline'?
schema_version: 1
domain: {periodic: xyz, lower: [-1, -1, -1], upper: [1, 1, 1]}
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  cube: {material: gas, shape: box, size: [2, 2, 2], density: 1, internal_energy: 1, placer: grid, nodes_across: 6}
physics:
  hydro: {solver: sph, kernel: cubic-splin}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1, max_steps: 3}
