# The seed's question for its own case (SI, section "Calculating the gravitationally bound
# mass" and the LS12 comparison): a 1000 km radius ice target hit head-on by a 200 km radius ice
# impactor. The seed finds catastrophic disruption (half the mass bound) at about 13 km/s in its
# SPH runs, where the LS12 scaling law predicts about 40 km/s.
#
# One impact, to "a few gravity times post-impact" (seed): bound-mass runs every 0.1 t_grav and
# stops the run once the bound fraction has changed by less than 0.002 over 1 t_grav (at most
# 4 t_grav; t_grav = (G rho)^-1/2 = 4,000 s of the target). The speed sweep of docs/results.md:
#   ejecta sweep scenarios/seed-disruption.yaml --vary impact.speed=6km/s,8km/s,10km/s,13km/s,16km/s,20km/s,25km/s
# and at a finer resolution with --set bodies.target.nodes_across=24 (the seed: 60, ~160,000
# nodes). As written: 16 nodes across the target (3,012 nodes; the impactor 24), about a
# minute on one core.
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target:
    material: ice
    radius: 1000 km
    placer: hcp
    nodes_across: 16
    hydrostatic: exact
    internal_energy_profile: cold
    relax: 1                    # t_grav of settling alone before the impact
  impactor:
    material: ice
    radius: 200 km
    placer: hcp                 # node count matched to the target's node mass
    hydrostatic: exact
    internal_energy_profile: cold
impact:
  target: target
  impactor: impactor
  speed: 13 km/s
  angle: 0 deg
  offset_angle: 3 deg
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 4 t_grav
analysis:
  bound-mass:
    at: both
    every_time: 0.1 t_grav
    stop_when_steady: bound_fraction
    steady_tolerance: 0.002
    steady_over: 1 t_grav
  conservation: {at: end, every_time: 0.5 t_grav}
  clumps: {at: end}
  radial-profile: {at: end}
output:
  snapshot_every: 0.5 t_grav
