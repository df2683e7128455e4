# The gravitational potential of a uniform sphere, inside and out. No step is taken
# (run.max_steps: 0): the one snapshot at t = 0 holds the direct-sum Potentials of the placed
# nodes, which `ejecta verify sphere-potential` compares with the analytic potential
#   phi(r) = -G M (3 R^2 - r^2) / (2 R^3) inside R,   -G M / r outside.
#   ejecta run scenarios/verification/sphere_potential.yaml && ejecta verify sphere-potential output/sphere_potential
#
# The sphere is the quickstart's (1000 km, 1000 kg/m^3, 20 nodes across: 4,224 nodes, spacing
# d = 100 km). Three probes, point masses of one node each (count: 1), sit outside it at 1.5, 2
# and 4 R; their potential is -G M / r plus the other probes' (each probe's mass is in the
# reference too, as a point mass). The probes would make the scene's node spacing theirs, so the
# softening is given as a length: eps = 50 km, the quickstart's 0.5 d.
#
# Measured (cubic-spline softening): relative error rms 6.9e-3, max 8.5e-3 over the sphere's
# nodes, nearly all a uniform offset (the potential is shallower than the continuum's by about
# 0.7 (d/R)^2: the sum over the other nodes lacks each node's own mass), with a spread of 1.4e-3
# in the outer tenth where the lattice's surface is jagged. At eps = 0.5 d the kernel's support,
# 2 eps, ends at the nearest neighbour, so softening does not enter; at eps = d the rms is 7.7e-3,
# at 2 d 1.6e-2 (the centre gets shallower). The probes: 5.7e-4, 1.7e-4 and 9.6e-6 at 1.5, 2 and
# 4 R, falling as r^-4 (the cubic lattice's l = 4 moment; the monopole is exact). At 40 nodes
# across (eps 25 km): rms 1.6e-3, probes 6.6e-5. The check's thresholds: rms 1e-2, max 1.2e-2,
# probes 1e-3.
schema_version: 1
bodies:
  sphere:
    radius: 1000 km
    density: 1000 kg/m^3
    placer: grid
    nodes_across: 20
  probe_x:
    radius: 1 km
    density: 1000 kg/m^3
    placer: grid
    count: 1
    position: [1500 km, 0 km, 0 km]
  probe_y:
    radius: 1 km
    density: 1000 kg/m^3
    placer: grid
    count: 1
    position: [0 km, 2000 km, 0 km]
  probe_z:
    radius: 1 km
    density: 1000 kg/m^3
    placer: grid
    count: 1
    position: [0 km, 0 km, 4000 km]
physics:
  gravity: {solver: direct, softening: 50 km}
run:
  end_time: 1 s         # required, but no step is taken
  max_steps: 0
