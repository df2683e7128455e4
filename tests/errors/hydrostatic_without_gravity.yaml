# Hydrostatic equilibrium balances self-gravity: without physics.gravity it means nothing.
# expect: tests/errors/hydrostatic_without_gravity.yaml:7:55: error: bodies.moon.hydrostatic: hydrostatic equilibrium balances self-gravity; add physics.gravity or set hydrostatic: none
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  moon: {material: ice, radius: 1000 km, hydrostatic: first-order, placer: hcp, nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 1 t_grav, max_steps: 3}
