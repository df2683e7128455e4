# Extreme: impact at 50 km/s, in the LS12 super-catastrophic regime. A 250 km ice impactor hits a
# 500 km ice moon head-on (3 degrees off axis) at 50 km/s: Q_R / Q*_RD = 655, far above the 1.8
# where LS12's super-catastrophic regime begins (`ejecta scaling ls12 --target-radius 500km
# --impactor-radius 250km --density 917 --velocity 50km/s`), and the shock vaporises both bodies
# (every node ends beyond u_iv, most far beyond u_cv = 3.04 MJ/kg). The quickstart's set-up (cold
# Tillotson ice, exact hydrostatic bodies on HCP, octree + SPH, centre-of-momentum frame) at 8
# nodes across (378 + 48 nodes), followed until the impactor has run 4 target diameters.
# Expected: finishes; every field finite; energy conserved to 2e-3 of the impact's kinetic energy
# and momentum to 1e-5 of sum m |v| (tests/integration/test_extremes.cpp, Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target: {material: ice, radius: 500 km, placer: hcp, nodes_across: 8, hydrostatic: exact,
           internal_energy_profile: cold}
  impactor: {material: ice, radius: 250 km, placer: hcp, hydrostatic: exact, internal_energy_profile: cold}
impact: {target: target, impactor: impactor, speed: 50 km/s}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 0.02 t_grav
output:
  snapshot_every: 0.01 t_grav
