# Extreme: Tillotson density down to 1e-6 rho0. A 6 km cube of ice vapour (216 nodes on a grid,
# rho0 = 917 kg/m^3, u = 3e7 J/kg = 10 u_cv) expands into vacuum with SPH alone until its
# density is below 1e-6 rho0 everywhere: the EOS is evaluated from the compressed form at rho0
# through the expanded form down to its ideal-gas limit P -> a rho u, and (as the gas cools
# below u_cv) into the hybrid regime, where the cold term's tension is floored to P = 0.
# Summation density: a node's continuity density stops changing once it has no neighbour left,
# so a free expansion of a few hundred nodes integrated with it never thins below ~0.05 rho0
# (measured); summed densities follow the cloud. h_max is raised to 1000 km so that the floor
# m / h_max^3 = 1e-9 rho0 sits below the states reached.
# Expected: finishes; every field finite; density below 1e-6 rho0 at the end; energy (kinetic +
# internal) conserved to 5e-3 of the initial internal energy, momentum to 1e-12 of sum m |v|
# (tests/integration/test_extremes.cpp, Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  cube: {material: ice, shape: box, size: [6 km, 6 km, 6 km], placer: grid, nodes_across: 6,
         internal_energy: 3e7 J/kg}
physics:
  hydro: {solver: sph, density: summation, h_max: 1000 km}
timestep:
  courant: {factor: 0.3}
run:
  end_time: 100 s
output:
  snapshot_every: 50 s
