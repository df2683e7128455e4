# A sphere body (the default shape) given the edge lengths of a box.
# expect: tests/errors/sphere_with_size.yaml:5:35: error: bodies.sphere.size: only `shape: box` takes 'size' (here shape is sphere); set shape: box or remove size
schema_version: 1
bodies:
  sphere: {radius: 1000 km, size: [1000 km, 1000 km, 1000 km], density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
