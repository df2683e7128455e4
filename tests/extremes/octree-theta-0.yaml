# Extreme: octree opening angle theta = 0, i.e. "never use a node as a multipole". The
# quickstart's impact at 8 nodes across (as octree-theta-1.5.yaml). gravity.octree accepts
# 0 < theta <= 1.5 only: l / theta is infinite at 0, and the exact sum it would stand for is
# gravity.direct.
# Expected: refused before anything runs (exit 2), with file, line and column of the theta key
# and no output folder. The same scene with the smallest theta tried (1e-6: every leaf opened,
# inverse_sqrt: exact) and with solver: direct both run, and give the same potentials at t = 0
# to 1e-12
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
  gravity: {solver: octree, theta: 0}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 0.05 t_grav
output:
  snapshot_every: 0.05 t_grav
