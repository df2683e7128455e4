# A misspelt parameter of a component (the direct gravity solver).
# expect: tests/errors/unknown_key_in_component.yaml:9:5: error: unknown key 'softening_factr' in physics.gravity; did you mean 'softening_factor'? (allowed: solver, softening_kernel, G, softening, softening_factor, adaptive_softening)
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity:
    solver: direct
    softening_factr: 0.5
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
