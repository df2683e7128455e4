# Extreme: octree opening angle theta = 1.5, the largest gravity.octree accepts (nodes used as
# multipoles from 2/3 of their size away). The quickstart's impact (a 150 km ice impactor on a
# 500 km ice moon at 3 km/s, cold Tillotson ice, exact hydrostatic bodies on HCP, SPH) at 8
# nodes across, for half a gravity time.
# Expected: finishes; every field finite; energy conserved to 5e-3 of the impact's kinetic
# energy, momentum to 1e-3 of sum m |v| and angular momentum to 1e-2: force errors of a few
# percent, and forces that are not antisymmetric, cost accuracy, not stability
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
  gravity: {solver: octree, theta: 1.5}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 0.5 t_grav
output:
  snapshot_every: 0.25 t_grav
