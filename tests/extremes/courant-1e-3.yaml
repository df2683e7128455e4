# Extreme: a Courant factor of 1e-3. The quickstart's impact (a 150 km ice impactor on a 500 km
# ice moon at 3 km/s, cold Tillotson ice, exact hydrostatic bodies on HCP, octree + SPH) at 8
# nodes across, with dt = 1e-3 h / v_sig (300 times below the usual 0.3) over the first
# 0.001 t_grav of contact: about 450 tiny steps. Round-off must not accumulate into the
# result.
# Expected: finishes; every field finite; energy conserved to 2e-5 of the impact's kinetic energy,
# momentum to 1e-5 of sum m |v| (tests/integration/test_extremes.cpp, Extremes.*).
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
  courant: {factor: 1e-3}
run:
  end_time: 0.001 t_grav
