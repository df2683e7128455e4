# A value that is not one of the allowed choices.
# expect: tests/errors/wrong_choice.yaml:7:52: error: physics.gravity.criterion: expected one of geometric, relative, got 'relativ'; did you mean 'relative'?
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: octree, theta: 0.5, criterion: relativ}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
