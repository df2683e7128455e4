# Quickstart: a small impact. A 150 km ice impactor hits a 500 km radius ice moon head-on at
# 3 km/s (a Tethys-sized target; Benz & Asphaug 1999 Tillotson ice, cold). Both bodies start in
# exact hydrostatic equilibrium on hexagonal close packings; the impactor's node count is chosen
# to match the target's node mass; it starts touching the target, 3 degrees off the axis, and
# the run is in the centre-of-momentum frame. About 3,000 nodes, under a minute on 2 cores:
#   ejecta run scenarios/quickstart.yaml
# then look at output/quickstart/ (snapshots for ParaView/yt/h5py, diagnostics.csv,
# manifest.json, resolved.yaml, run.log), and analysis/bound-mass.json for how much stays bound
# (about 87 % of the mass); `ejecta analyze output/quickstart/snapshot_0005.h5 --pass bound-mass
# --json` measures it again on any snapshot. tests/integration/test_quickstart.cpp checks that it
# conserves energy and momentum. The seed's own set-up, at its resolution by a parameter:
# scenarios/impact-ice-1000km.yaml.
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
  # Barnes-Hut tree (theta = 0.5, quadrupoles), softened with the SPH kernel; SPH with the
  # continuity density (the seed's choice) and Monaghan viscosity.
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 0.5 t_grav
output:
  snapshot_every: 0.1 t_grav
analysis:
  bound-mass: {at: end}       # the seed's measurement: analysis/bound-mass.json, BoundFlags
