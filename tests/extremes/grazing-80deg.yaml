# Extreme: a grazing impact at 80 degrees. The quickstart's bodies (a 150 km ice impactor on a
# 500 km ice moon, cold Tillotson ice, exact hydrostatic bodies on HCP) at 8 nodes across, with
# the impactor at 3 km/s on a line 80 degrees from the line of centres at contact: the impact
# parameter is sin(80 deg) = 0.985 of R_t + R_i, so it only clips the target's limb and carries
# on, taking a large orbital angular momentum past the target. Half a gravity time (as the
# quickstart): the impactor passes and leaves.
# Expected: finishes; every field finite; energy conserved to 2e-3 of the impact's kinetic
# energy, momentum to 1e-4 of sum m |v|, angular momentum to 1e-4 of its initial value
# (tests/integration/test_extremes.cpp, Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target: {material: ice, radius: 500 km, placer: hcp, nodes_across: 8, hydrostatic: exact,
           internal_energy_profile: cold}
  impactor: {material: ice, radius: 150 km, placer: hcp, hydrostatic: exact, internal_energy_profile: cold}
impact: {target: target, impactor: impactor, speed: 3 km/s, angle: 80 deg}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 0.5 t_grav
output:
  snapshot_every: 0.25 t_grav
