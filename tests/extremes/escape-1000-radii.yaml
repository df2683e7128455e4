# Extreme: particles escaping to 1000 target radii. A 100 km ice moon (Tillotson ice at rho0 on
# HCP, 6 nodes across, self-gravity by octree and SPH) holds u = 2e9 J/kg = 660 u_cv throughout,
# the specific energy a 100 km/s impact leaves in its debris (tests/extremes/impact-100kms.yaml):
# it blows apart at up to ~35 km/s, 500 times its escape speed, and its outer shell passes 1000
# radii (1e5 km) before the end, with the octree and the neighbour grid spanning a scene 2500
# radii wide. As the cloud thins, each node's smoothing length grows to h_max and its density
# falls to the seed's floor rho_min = m / h_max^3 (A4); both caps must then hold however far the
# node goes. h_max is 2 node spacings (the seed's "a few times the initial separation"; at the
# default 4 the nodes lose their neighbours, and a node alone keeps its continuity density,
# before reaching the caps).
# Expected: finishes; every field finite; at the end some nodes beyond 1000 radii, h <= h_max and
# rho >= m / h_max^3 for every node (a third of them exactly at both caps); energy
# conserved to 5e-3 of the initial internal energy (tests/integration/test_extremes.cpp,
# Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  moon: {material: ice, radius: 100 km, placer: hcp, nodes_across: 6, internal_energy: 2e9 J/kg}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph, h_max_factor: 2}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 3000 s
output:
  snapshot_every: 1500 s
