# A basalt cube at its reference density and zero internal energy (Tillotson, Benz & Asphaug
# 1999 preset): P = 0 everywhere, so nothing may move. 100 steps; the check is that the largest
# speed stays at round-off, |v| < 1e-12 c_s:
#   ejecta run scenarios/verification/tillotson_static.yaml && ejecta verify static output/tillotson_static
# Continuity density (the default, as in the seed) keeps rho = rho0 exactly while v = 0; with
# `--set physics.hydro.density=summation` the free surfaces would pull the edges inwards (the
# kernel sum is short of neighbours there), which is why the seed integrates the continuity
# equation.
schema_version: 1
materials:
  basalt: {eos: tillotson, preset: basalt}
bodies:
  slab:
    material: basalt
    shape: box
    size: [1 m, 1 m, 0.5 m]
    placer: grid
    nodes_across: 20
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run:
  end_time: 1 s
  max_steps: 100
