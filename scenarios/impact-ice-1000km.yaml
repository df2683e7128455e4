# A head-on impact on a mid-sized icy moon (the seed's set-up, Appendix A point 3): a 1000 km
# radius ice target in hydrostatic equilibrium, on a hexagonal close packing, hit by a 200 km
# ice impactor at 13 km/s. Both bodies are cold Benz & Asphaug (1999) ice (Tillotson) with the
# exact hydrostatic structure (central pressure 119 MPa in the target), nodes moved radially to
# it; the impactor's node count is chosen so its node mass matches the target's; the impactor
# starts touching the target, 3 degrees off the axis (impact.offset_angle) to break the lattice
# symmetry; the run is in the centre-of-momentum frame.
#
# As written it runs at a test resolution (16 nodes across the target: 3,012 nodes, with a
# 24-node impactor) in about 20 s on 2 cores, most of it the target's settling:
#   ejecta run scenarios/impact-ice-1000km.yaml
# At the seed's resolution (60 across: ~160,000 target nodes, ~1,300 impactor nodes):
#   ejecta run scenarios/impact-ice-1000km.yaml --set bodies.target.nodes_across=60 --set run.end_time="2 t_grav"
# The target first settles alone for 2 of its gravity times (t_grav = (G rho)^-1/2 = 4,000 s;
# bodies.target.relax), written to <output>/relax/target.
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target:
    material: ice
    radius: 1000 km
    placer: hcp
    nodes_across: 16
    hydrostatic: exact
    internal_energy_profile: cold
    relax: 2
  impactor:
    material: ice
    radius: 200 km
    placer: hcp                 # no nodes_across/count: matched to the target's node mass
    hydrostatic: exact
    internal_energy_profile: cold
impact:
  target: target
  impactor: impactor
  speed: 13 km/s
  angle: 0 deg
  offset_angle: 3 deg
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 0.25 t_grav
output:
  snapshot_every: 0.05 t_grav
