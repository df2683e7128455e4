# Extreme: two particles. Two single nodes of cold ice (count: 1 each, the mass of a 10 km ice
# ball, 3.8e15 kg) start 20 km apart, inside each other's kernel (h = 19 km), approaching at
# 2 x 100 m/s, with self-gravity (octree) and SPH. Their continuity densities rise, the
# Tillotson pressure pushes them apart again, and gravity (escape speed 7 m/s) cannot hold them.
# Expected: finishes; every field finite; the pair bounces (separating at the end); energy
# conserved to 2e-3 of the initial kinetic energy; momentum and angular momentum to 1e-12
# (a pair force is exactly antisymmetric) (tests/integration/test_extremes.cpp, Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  a: {material: ice, radius: 10 km, placer: grid, count: 1, position: [-10 km, 0, 0], velocity: [100 m/s, 0, 0]}
  b: {material: ice, radius: 10 km, placer: grid, count: 1, position: [10 km, 0, 0], velocity: [-100 m/s, 0, 0]}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 400 s
output:
  snapshot_every: 100 s
