# A Kepler two-body orbit: two point masses on an eccentric orbit (e = 0.5) for exactly 10
# periods, after which the relative separation vector must come back to where it started.
#   ejecta run scenarios/verification/kepler.yaml && ejecta verify kepler output/kepler
#
# Each body is one node: `count: 1` makes the grid placer put a single node at the body's centre
# carrying the body's whole mass, density x 4/3 pi radius^3 (the radius and density only set the
# mass: 3.351e19 kg for `primary`, as a 200 km icy moon; 4.189e18 kg for `secondary`,
# m2 / (m1 + m2) = 1/9).
#
# The orbit, with G M = 6.6743e-11 x 3.770e19 kg: the bodies start at apoapsis, 2700 km apart
# along x, with the relative speed sqrt(G M / a x (1 - e) / (1 + e)) = 21.586 m/s along y; the
# centre of mass is at the origin and at rest. a = 1800 km, periapsis 900 km, period
# P = 2 pi sqrt(a^3 / (G M)) = 302496.396043 s (84.0 h); run.end_time = 10 P. `ejecta verify
# kepler` recomputes a, e and P from resolved.yaml and refuses a run whose end time is not a
# whole number of periods.
#
# Softening is irrelevant: eps = 100 m, 2 eps = 200 m against a closest approach of 900 km (the
# cubic-spline softened force is exactly Newtonian beyond 2 eps; Plummer softening would change
# the force by 1.5 (eps/r)^2 < 2e-8).
#
# The step is fixed (timestep.dt_max alone, no criterion): P / 1000. The kick-drift-kick leapfrog
# with a fixed step is symplectic and time-reversible, so energy and the orbit's shape do not
# drift (e_tot at each return to apoapsis stays within 3e-14 of its start; a and e at 10 P
# within 1e-13) and the error is a phase error, the orbit running slightly ahead, that falls as
# dt^2. An adaptive step breaks that: timestep.acceleration with a fixed length (fraction 0.0085,
# length 1000 km: 9,361 steps, shorter ones at periapsis) closes better after 10 P (1.3e-4) but
# its energy drifts secularly, -2e-7 per orbit, and a by 2e-6 over the run. Measured closure
# error |r(10 P) - r(0)| / a, which falls as dt^2 (order 2.00 at every halving):
#   dt = P/250: 3.6e-2, P/500: 9.0e-3, P/1000: 2.25e-3, P/2000: 5.6e-4, P/4000: 1.4e-4;
# energy drift (max over the run, at periapsis) / (G m1 m2 / 2a) = 0.047 x the closure error
# (1.05e-4 at P/1000); angular momentum is kept to round-off (< 1e-13) at any step. The check's
# thresholds, closure 3e-3 and energy 1.5e-4, pass for dt <= P/866 and fail at P/500.
# Two particles do not parallelise: one thread (0.4 s; OpenMP's fork per step costs more than
# the step).
schema_version: 1
bodies:
  primary:
    radius: 200 km
    density: 1000 kg/m^3
    placer: grid
    count: 1
    position: [-300 km, 0 km, 0 km]
    velocity: [0, -2.39844095726 m/s, 0]
  secondary:
    radius: 100 km
    density: 1000 kg/m^3
    placer: grid
    count: 1
    position: [2400 km, 0 km, 0 km]
    velocity: [0, 19.1875276581 m/s, 0]
physics:
  gravity: {solver: direct, softening: 100 m}
timestep:
  dt_max: 302.496396043 s       # P / 1000
run:
  end_time: 3024963.96043 s     # 10 P
  max_steps: 100000
  threads: 1
output:
  snapshot_every: 302496.396043 s   # one snapshot per period: the orbit in ParaView
