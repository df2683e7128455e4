# A hydrostatic body whose density is also given: the structure sets it from the EOS.
# expect: tests/errors/hydrostatic_with_density.yaml:7:51: error: bodies.moon.density: a hydrostatic body's density follows from its equation of state; remove `density` (or set hydrostatic: none)
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  moon: {material: ice, radius: 1000 km, density: 917 kg/m^3, hydrostatic: exact, placer: hcp, nodes_across: 6}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 1 t_grav, max_steps: 3}
