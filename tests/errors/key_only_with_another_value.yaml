# A Tillotson ramp bound given while the cold-expanded option is another: it would be ignored.
# expect: tests/errors/key_only_with_another_value.yaml:5:83: error: materials.ice.ramp_eta_low: only `cold_expanded: ramp` takes 'ramp_eta_low' (here cold_expanded is zero-below-eta); set cold_expanded: ramp or remove ramp_eta_low
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice, cold_expanded: zero-below-eta, ramp_eta_low: 0.8}
bodies:
  moon: {material: ice, radius: 100 km, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 0.1 t_ff, max_steps: 3}
