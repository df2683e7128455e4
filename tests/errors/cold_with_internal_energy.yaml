# A cold body (u = 0) given an internal energy.
# expect: tests/errors/cold_with_internal_energy.yaml:7:90: error: bodies.moon.internal_energy: `internal_energy_profile: cold` starts every node at u = 0; remove internal_energy or use internal_energy_profile: constant
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  moon: {material: ice, radius: 1000 km, internal_energy_profile: cold, internal_energy: 1e5 J/kg, placer: hcp,
         nodes_across: 6}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 1 t_grav, max_steps: 3}
