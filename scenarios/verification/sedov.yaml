# Sedov-Taylor point explosion in 3D: gamma = 5/3, uniform gas of density 1 at (almost) zero
# pressure, E = 1 deposited in the nodes within 0.06 of the centre. The shock radius follows
# R = xi0 (E t^2 / rho)^(1/5) with xi0 = 1.15167 (Sedov 1959; Kamm & Timmes 2007), 0.347 at
# t = 0.05; total energy is conserved.
#   ejecta run scenarios/verification/sedov.yaml && ejecta verify sedov output/sedov
# A periodic unit box of 32^3 nodes; the shock stays well inside it. Density by the continuity
# equation (the default): measured on the 2-core EPYC, shock radius 0.35051 (+0.88 %) and
# energy drift 3.5e-4 at 32^3 (11 s on 2 threads), +0.29 % at 24^3. With summation density the
# kernel sum smooths the thin post-shock shell and its peak trails the front: -4.8 % at 32^3,
# -3.7 % at 48^3, -3.2 % at 64^3.
schema_version: 1
domain:
  periodic: xyz
  lower: [-0.5, -0.5, -0.5]
  upper: [0.5, 0.5, 0.5]
materials:
  gas: {eos: ideal-gas, gamma: 1.6666666666666667}
bodies:
  gas:
    material: gas
    shape: box
    size: [1, 1, 1]
    density: 1
    internal_energy: 1.5e-5   # P = 1e-5
    blast_energy: 1
    blast_radius: 0.06
    placer: grid
    nodes_across: 32
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.2}
run:
  end_time: 0.05
output:
  snapshot_every: 0.025
