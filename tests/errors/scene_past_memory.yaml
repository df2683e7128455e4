# A scene whose nodes cannot fit in any machine's memory (about 5e14 nodes: 2e8 GiB for their
# fields and tree alone) is refused before a node is placed, at the body to shrink, with the
# estimate (it used to end in a bare std::bad_alloc after minutes of placing).
# expect: tests/errors/scene_past_memory.yaml:9:11: error: bodies.sphere: the scene needs at least
# expect: GiB (about 5.24e+14 nodes x 400 bytes, its fields and tree alone), more than the
# expect: this machine has available now; lower bodies.sphere.nodes_across (or count)
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 100000}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run:
  end_time: 1 s
