# Infinite values where finite ones are meant are refused where they are written (every real key
# is finite unless its declaration allows infinity, as timestep.dt_max does), not as a failure
# later in the run.
# expect: tests/errors/infinite_end_time_and_speed.yaml:16:10: error: impact.speed = .inf km/s is out of range: expected speed > 0, finite
# expect: tests/errors/infinite_end_time_and_speed.yaml:21:12: error: physics.hydro.alpha = .inf is out of range: expected alpha >= 0, finite
# expect: tests/errors/infinite_end_time_and_speed.yaml:25:13: error: run.end_time = .inf is out of range: expected end_time > 0, finite
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target: {material: ice, radius: 500 km, placer: hcp, nodes_across: 8, hydrostatic: exact, internal_energy_profile: cold}
  impactor: {material: ice, radius: 150 km, placer: hcp, hydrostatic: exact, internal_energy_profile: cold}
impact:
  target: target
  impactor: impactor
  speed: .inf km/s
physics:
  gravity: {solver: octree}
  hydro:
    solver: sph
    alpha: .inf
timestep:
  courant: {factor: 0.3}
run:
  end_time: .inf
