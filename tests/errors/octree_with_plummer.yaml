# The octree needs a softening with compact support; Plummer's has none.
# expect: tests/errors/octree_with_plummer.yaml:7:47: error: physics.gravity: gravity.octree: Plummer softening has no compact support
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: octree, softening_kernel: plummer}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
