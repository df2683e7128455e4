# A softening law that is neither a kernel component nor one of the words the key accepts.
# expect: tests/errors/unknown_softening_kernel.yaml:7:47: error: physics.gravity.softening_kernel: unknown kernel 'plumer'; did you mean 'plummer'?
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_kernel: plumer}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
