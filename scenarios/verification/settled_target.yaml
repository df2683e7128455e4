# A settled hydrostatic target sits still: a 1000 km radius cold ice sphere (Benz & Asphaug 1999
# Tillotson ice) in exact hydrostatic equilibrium (central pressure 119 MPa), nodes on a
# hexagonal close packing moved radially to the structure, settled alone for 2 gravity times
# with velocity damping (bodies.target.relax), then left alone for 5 gravity times
# (t_grav = (G rho)^-1/2 = 4,044 s). The check: v_rms / v_esc < 1e-2 at the end (v_esc = 716 m/s)
# and the mass-weighted rms radius within 1 % of its start:
#   ejecta run scenarios/verification/settled_target.yaml && ejecta verify settled output/settled_target
# At 16 nodes across (~3,000 nodes). More nodes: --set bodies.target.nodes_across=30.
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
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 5 t_grav
output:
  snapshot_every: 1 t_grav
