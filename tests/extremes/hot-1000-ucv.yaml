# Extreme: internal energy up to 1000 u_cv. A 10 km ball of Tillotson ice (136 nodes on a grid,
# at rho0) with u = 1000 u_cv = 3.04e9 J/kg everywhere, far into the expanded (vapour) regime
# (P = 0.84 TPa, c_s = 34 km/s), released into vacuum with SPH alone: it blows apart at tens of
# km/s, a fifth of its energy kinetic after 1 s.
# Expected: finishes; every field finite; h <= h_max and rho >= m / h_max^3 throughout; energy
# (kinetic + internal, no gravity) conserved to 5e-3 of the initial internal energy, momentum to
# 1e-12 of sum m |v| (SPH pair forces are antisymmetric) (tests/integration/test_extremes.cpp,
# Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  ball: {material: ice, radius: 10 km, placer: grid, nodes_across: 6, internal_energy: 3.04e9 J/kg}
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run:
  end_time: 1 s
output:
  snapshot_every: 0.5 s
