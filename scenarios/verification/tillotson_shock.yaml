# A planar shock in basalt (Tillotson, Benz & Asphaug 1999 preset): two slabs collide head on at
# 2 x 500 m/s, so each side is shocked to particle speed u_p = 500 m/s in the frame of the
# interface. The post-shock density and pressure must match the Rankine-Hugoniot jump computed
# from the EOS (within 5 %):
#   ejecta run scenarios/verification/tillotson_shock.yaml && ejecta verify shock output/tillotson_shock
# Periodic across the slabs (y, z), open along x; 50 nodes per 0.5 m slab in this short form
# (CI), 100 in the long form (--set bodies.left.nodes_across=100 --set bodies.right.nodes_across=100).
schema_version: 1
domain:
  periodic: yz
  lower: [-1 m, -0.025 m, -0.025 m]
  upper: [1 m, 0.025 m, 0.025 m]
materials:
  basalt: {eos: tillotson, preset: basalt}
bodies:
  left:
    material: basalt
    shape: box
    size: [0.5 m, 0.05 m, 0.05 m]
    position: [-0.25 m, 0, 0]
    velocity: [500 m/s, 0, 0]
    placer: grid
    nodes_across: 50
  right:
    material: basalt
    shape: box
    size: [0.5 m, 0.05 m, 0.05 m]
    position: [0.25 m, 0, 0]
    velocity: [-500 m/s, 0, 0]
    placer: grid
    nodes_across: 50
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
run:
  end_time: 6e-5 s
