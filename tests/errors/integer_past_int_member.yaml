# A value the pass's int member cannot hold: refused at its place, not wrapped by a cast.
# expect: tests/errors/integer_past_int_member.yaml:12:32: error: analysis.bound-mass.max_iterations = 3000000000 is out of range: expected 1 <= max_iterations <= 2147483647
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: octree}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
analysis:
  bound-mass: {max_iterations: 3000000000}
