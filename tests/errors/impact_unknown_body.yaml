# An impact naming a body the scenario does not have (a typo).
# expect: tests/errors/impact_unknown_body.yaml:9:13: error: bodies.impactor: give exactly one of 'nodes_across' and 'count' (neither is set; only the impact's impactor may leave it to the node-mass match)
# expect: tests/errors/impact_unknown_body.yaml:10:36: error: impact.impactor: unknown body 'impacter'; did you mean 'impactor'? (known: target, impactor)
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target: {material: ice, radius: 1000 km, placer: hcp, nodes_across: 8}
  impactor: {material: ice, radius: 200 km, placer: hcp}
impact: {target: target, impactor: impacter, speed: 13 km/s}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 1 t_grav, max_steps: 3}
