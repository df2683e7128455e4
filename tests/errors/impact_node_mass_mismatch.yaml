# An impactor with a resolution of its own whose node mass is far from the target's.
# expect: tests/errors/impact_node_mass_mismatch.yaml:9:9: error: impact: the impactor's node mass is 0.008 times the target's (744 nodes of 4.13024e+16 kg against 744 of 5.1628e+18 kg); the limit is node_mass_ratio_limit = 1.1; remove bodies.impactor.nodes_across/count to match it automatically, or raise impact.node_mass_ratio_limit
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target: {material: ice, radius: 1000 km, placer: hcp, nodes_across: 10}
  impactor: {material: ice, radius: 200 km, placer: hcp, nodes_across: 10}
impact: {target: target, impactor: impactor, speed: 13 km/s}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 1 t_grav, max_steps: 3}
