# A stop condition naming a value the pass does not give (a typo of bound_fraction).
# expect: tests/errors/stop_when_steady_unknown_value.yaml:14:23: error: analysis.bound-mass.stop_when_steady: unknown bound-mass value 'bound_fracton'; did you mean 'bound_fraction'?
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
    every_time: 0.1 t_ff
    stop_when_steady: bound_fracton
    steady_over: 0.2 t_ff
