# Extreme: Tillotson density up to 20 rho0. A 6 km cube of ice (216 nodes on a grid) starts at
# 20 rho0 = 18,340 kg/m^3 with u = 2.26e8 J/kg, the energy of the isentrope from (rho0, u = 0) to
# 20 rho0 (P = 5.2 TPa), and is released into vacuum with SPH alone (continuity density: every
# node starts at exactly 20 rho0): the compressed form at mu = 19, then the way down towards rho0
# as the cube decompresses at ~20 km/s. Nodes that fly apart lose their neighbours while still
# compressed and keep that density (continuity density), so the densest end near 13 rho0.
# Expected: finishes; every field finite; density 20 rho0 at t = 0 and below 15 rho0 at the end,
# internal energy never negative; energy (kinetic + internal) conserved to 5e-3 of the initial
# internal energy, momentum to 1e-12 of sum m |v| (tests/integration/test_extremes.cpp,
# Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  cube: {material: ice, shape: box, size: [6 km, 6 km, 6 km], placer: grid, nodes_across: 6,
         density: 18340 kg/m^3, internal_energy: 2.26e8 J/kg}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run:
  end_time: 0.5 s
output:
  snapshot_every: 0.25 s
