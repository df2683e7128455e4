# Sod (1978) shock tube in 3D: gamma = 1.4, (rho, P) = (1, 1) on the left and (0.125, 0.1) on
# the right, at rest, compared at t = 0.2 with the exact Riemann solution (Toro 2009, ch. 4):
#   ejecta run scenarios/verification/sod.yaml && ejecta verify sod output/sod
# A tube periodic in x, y and z: the interface at x = 0 is the one compared; the second one, at
# x = +-1, sends its waves into |x| > 0.6, outside the compared region |x| < 0.5. Equal-mass
# particles: the lattice spacing doubles across the interface (density ratio 8).
# 100 particles per unit length on the left ("~100 per half-length"). eta = 1.5 (113
# neighbours): behind the rarefaction the lattice is stretched twofold along x only, and with
# the cubic spline's usual eta = 1.2 an x neighbour pair then barely overlaps, biasing the
# density of the star region high by 10 % (density L1 0.029; 0.0083 at eta = 1.5). Resolution
# studies scale bodies.*.nodes_across and the tube's cross-section (16 left spacings) together:
# tests/integration/test_verification.cpp does so at 16 and 32 per unit length.
schema_version: 1
domain:
  periodic: xyz
  lower: [-1, -0.08, -0.08]
  upper: [1, 0.08, 0.08]
materials:
  gas: {eos: ideal-gas, gamma: 1.4}
bodies:
  left:
    material: gas
    shape: box
    size: [1, 0.16, 0.16]
    position: [-0.5, 0, 0]
    density: 1
    internal_energy: 2.5   # P = (gamma - 1) rho u = 1
    placer: grid
    nodes_across: 100
  right:
    material: gas
    shape: box
    size: [1, 0.16, 0.16]
    position: [0.5, 0, 0]
    density: 0.125
    internal_energy: 2     # P = 0.1
    placer: grid
    nodes_across: 50
physics:
  hydro: {solver: sph, density: summation, eta: 1.5}
timestep:
  courant: {factor: 0.3}
run:
  end_time: 0.2
output:
  snapshot_every: 0.1
