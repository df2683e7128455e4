# An override of a key the component does not have.
# expect: command line: --set physics.gravity.theta=0.7: error: unknown key 'theta' in physics.gravity (allowed: solver, softening_kernel, G, softening, softening_factor, adaptive_softening)
# set: physics.gravity.theta=0.7
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
