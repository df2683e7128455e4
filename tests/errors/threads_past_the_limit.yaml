# A thread count past what any machine has (OpenMP's runtime crashes on such counts; the low
# 32 bits of this one are 1) is refused before anything runs.
# expect: tests/errors/threads_past_the_limit.yaml:13:12: error: run.threads = 4294967297 is out of range: expected 0 <= threads <= 1024
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run:
  end_time: 1 s
  threads: 4294967297
