# Evrard (1988) collapse: a self-gravitating sphere of cold ideal gas (gamma = 5/3) with
# rho ~ 1/r, i.e. rho(r) = M / (2 pi R^2 r), at rest with u = 0.05 G M / R, falls in, bounces
# and sends a shock outward. Self-gravity and SPH exchange potential, kinetic and thermal energy;
# the total must stay within 2e-3 of the initial potential energy up to t = 0.8 t_ff:
#   ejecta run scenarios/verification/evrard.yaml && ejecta verify evrard output/evrard
# A moon-sized sphere in SI units (those of the quickstart): R = 1000 km, mean density
# 1000 kg/m^3, so M = 4.189e21 kg, G M / R = 2.796e5 J/kg and the scene unit
# t_ff = sqrt(3 pi / (32 G rho_bar)) = 2101 s = 1.111 sqrt(R^3 / (G M)); 0.8 t_ff is t = 0.889
# in Evrard's units (G = M = R = 1), near the end of the infall (E_kin ~ 0.5 |E_pot(0)|).
# The grid placer fills a uniform sphere with 27 nodes across (10,395 nodes); `profile:
# power-law` then moves them radially so that equal-mass nodes follow rho ~ r^-1
# (r = R (r0/R)^(3/2)) and starts each at the profile's density.
# Gravity: the octree (theta = 0.5, quadrupoles) with a fixed softening length, eps = 50 km
# (0.05 R, cubic-spline softening: Newtonian beyond 100 km, inside which lies 1 % of the mass).
# A fixed eps keeps the potential energy consistent with the forces; an eps that follows h
# (adaptive_softening: true) changes the potential with no matching force unless the solver
# adds the correction terms for it (1.7e-2 energy error at 16 across).
# Measured on the 2-core EPYC: octree energy error 8.1e-5 in 329 steps (19 s on 2 threads,
# gravity 8.9 s of it); with --set physics.gravity.solver=direct 4.3e-5 (51 s on one thread);
# 9.7e-5 (direct) and 1.1e-4 (octree) at 16 across (2,176 nodes, 157 steps, 2-3 s).
schema_version: 1
materials:
  gas: {eos: ideal-gas, gamma: 1.6666666666666667}
bodies:
  gas:
    material: gas
    radius: 1000 km
    density: 1000 kg/m^3          # the mean density: rho(r) = (2/3) rho_bar R / r
    profile: power-law
    profile_exponent: 1
    internal_energy: 13978.62 J/kg  # 0.05 G M / R
    placer: grid
    nodes_across: 27
physics:
  gravity: {solver: octree, softening: 50 km}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.05}
run:
  end_time: 0.8 t_ff
output:
  snapshot_every: 0.2 t_ff
