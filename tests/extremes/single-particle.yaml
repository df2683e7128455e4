# Extreme: a single particle. One node of cold ice (count: 1, the mass of a 10 km ice ball)
# moving at 1 km/s, with self-gravity (octree) and SPH: no neighbour, no force. Its density and
# smoothing length must stay as they start (a lone node keeps its continuity density), and it
# must move in a straight line at constant speed.
# Expected: finishes; every field finite; the node ends at x = 1 km/s x 100 s to round-off, with
# its velocity, density and internal energy unchanged (tests/integration/test_extremes.cpp,
# Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  grain: {material: ice, radius: 10 km, placer: grid, count: 1, velocity: [1 km/s, 0, 0]}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 100 s
