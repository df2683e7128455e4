# A stop condition on a pass that only runs at the end, and without the interval to judge it by.
# expect: tests/errors/stop_when_steady_without_cadence.yaml:15:23: error: analysis.bound-mass.stop_when_steady needs the pass on a cadence: set analysis.bound-mass.every_time (such as 0.1 t_grav) or analysis.bound-mass.every_steps
# expect: tests/errors/stop_when_steady_without_cadence.yaml:15:23: error: analysis.bound-mass.stop_when_steady needs analysis.bound-mass.steady_over, the interval over which the value must be steady (such as 0.5 t_grav)
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
analysis:
  bound-mass:
    at: end
    stop_when_steady: bound_fraction
