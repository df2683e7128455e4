# Errors from the command line come first, then the file's in order.
# expect: command line: --set physics.gravity.softening_factor=0: error: physics.gravity.softening_factor = 0 is out of range: expected softening_factor > 0, finite
# expect: tests/errors/set_and_file_errors.yaml:13:17: error: run.end_time: expected a time [s], got '3 km' (a length [m])
# expect: 2 errors; nothing was run.
# set: physics.gravity.softening_factor=0
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 3 km, max_steps: 3}
