# The template plugin at work: a 100 km water body hits a 300 km water world (both Tait's water,
# eos.murnaghan `preset: water`) at 2 km/s. Self-gravity by octree, SPH, hydrostatic bodies on
# hexagonal close packings; about 1,300 nodes, a few seconds on 2 cores. After building the
# plugin into ./build (README.md):
#   ejecta run scenario.yaml --out output/water-world
# plugin_paths is relative to this file, so the run finds the plugin without EJECTA_PLUGIN_PATH.
schema_version: 1
plugin_paths: [build]
materials:
  water: {eos: murnaghan, preset: water}
bodies:
  target:
    material: water
    radius: 300 km
    placer: hcp
    nodes_across: 12
    hydrostatic: exact
    internal_energy_profile: cold
  impactor:
    material: water
    radius: 100 km
    placer: hcp               # node count matched to the target's node mass
    hydrostatic: exact
    internal_energy_profile: cold
impact:
  target: target
  impactor: impactor
  speed: 2 km/s
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 0.2 t_grav
output:
  snapshot_every: 0.1 t_grav
analysis:
  bound-mass: {at: end}
