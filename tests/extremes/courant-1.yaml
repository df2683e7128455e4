# Extreme: a Courant factor of 1.0, the largest the criterion accepts. The quickstart's impact (a
# 150 km ice impactor on a 500 km ice moon at 3 km/s, cold Tillotson ice, exact hydrostatic
# bodies on HCP, octree + SPH) at 8 nodes across, for half a gravity time, with the Courant
# criterion alone: dt = h / v_sig, at the edge of the leapfrog's stability for SPH.
# Expected: finishes; every field finite; energy conserved to 2e-2 of the impact's kinetic
# energy (large steps cost accuracy, not stability), momentum to 1e-4 of sum m |v|
# (tests/integration/test_extremes.cpp, Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target: {material: ice, radius: 500 km, placer: hcp, nodes_across: 8, hydrostatic: exact,
           internal_energy_profile: cold}
  impactor: {material: ice, radius: 150 km, placer: hcp, hydrostatic: exact, internal_energy_profile: cold}
impact: {target: target, impactor: impactor, speed: 3 km/s}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 1.0}
run:
  end_time: 0.5 t_grav
output:
  snapshot_every: 0.25 t_grav
