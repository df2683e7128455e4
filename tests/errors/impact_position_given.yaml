# The impact places both bodies: a position or velocity of their own contradicts it.
# expect: tests/errors/impact_position_given.yaml:9:68: error: bodies.impactor.velocity: set by the impact block (impact.target and impact.impactor are placed from speed and angle); remove it
# expect: tests/errors/impact_position_given.yaml:10:69: error: impact.angle = 95 deg is out of range: expected 0 <= angle < 90 deg
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target: {material: ice, radius: 1000 km, placer: hcp, nodes_across: 8}
  impactor: {material: ice, radius: 200 km, placer: hcp, velocity: [-13 km/s, 0, 0]}
impact: {target: target, impactor: impactor, speed: 13 km/s, angle: 95 deg}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run: {end_time: 1 t_grav, max_steps: 3}
