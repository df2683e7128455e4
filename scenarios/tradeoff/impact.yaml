# Speed against accuracy for an impact: the quickstart (scenarios/quickstart.yaml, the impact of
# the initial-conditions issue) as a sweep scenario. A 150 km ice impactor hits a 500 km radius
# ice moon head-on at 3 km/s; octree gravity, SPH with the continuity density, to 0.5 t_grav.
# The measured value is the bound fraction (analysis.bound-mass, the seed's method) at the end;
# its error is the difference from the finest affordable run (32 nodes across the target, 24,246
# + 192 nodes, theta = 0.3), over target resolution x the octree's opening angle theta:
#
#   ejecta sweep scenarios/tradeoff/impact.yaml \
#       --vary bodies.target.nodes_across=8,12,16,24 --vary physics.gravity.theta=0.3,0.5,0.8 \
#       --reference bodies.target.nodes_across=32,physics.gravity.theta=0.3 \
#       --jobs 2 --threads 1 --out output/tradeoff-impact
#
# and over resolution x the Courant factor, which limits nearly every step here (the reference:
# 32 across at the scenario's factor 0.3 and theta 0.5):
#
#   ejecta sweep scenarios/tradeoff/impact.yaml \
#       --vary bodies.target.nodes_across=8,12,16,24 --vary timestep.courant.factor=0.15,0.3,0.6 \
#       --reference bodies.target.nodes_across=32 \
#       --jobs 2 --threads 1 --out output/tradeoff-impact-courant
#
# Each writes sweep.csv, sweep.md, sweep.json, sweep.png and pareto.png into its folder;
# docs/tradeoffs.md has the tables and plots, the machine they ran on, and what they say.
# Everything but the comments and the snapshot cadence is the quickstart's.
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target:
    material: ice
    radius: 500 km
    placer: hcp
    nodes_across: 16
    hydrostatic: exact
    internal_energy_profile: cold
  impactor:
    material: ice
    radius: 150 km
    placer: hcp               # node count matched to the target's node mass
    hydrostatic: exact
    internal_energy_profile: cold
impact:
  target: target
  impactor: impactor
  speed: 3 km/s
physics:
  gravity: {solver: octree}   # theta = 0.5, quadrupoles, kernel softening
  hydro: {solver: sph}        # continuity density, Monaghan viscosity, cubic spline
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 0.5 t_grav
output:
  snapshot_every: 0.5 t_grav  # the first and the last snapshot only: a sweep needs the analysis
analysis:
  bound-mass: {at: end}
