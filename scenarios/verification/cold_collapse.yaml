# The cold collapse of a uniform, self-gravitating sphere (gravity only).
#
# A sphere of 1000 km radius and 1000 kg/m^3 starts at rest and falls in on itself. For a
# pressureless uniform sphere every shell reaches the centre at the free-fall time
# t_ff = sqrt(3 pi / (32 G rho)) = 2101 s; we stop at 0.8 t_ff, when the radius has shrunk to
# about 0.53 of its start. Total energy must stay within 1e-3 of the initial potential energy
# (tests/integration/test_cold_collapse.cpp checks it). Run it with
#   ejecta run scenarios/verification/cold_collapse.yaml
# and look at output/cold_collapse/ (snapshots, diagnostics.csv, manifest.json, resolved.yaml).
schema_version: 1
bodies:
  sphere:
    radius: 1000 km
    density: 1000 kg/m^3        # no material: a gravity-only body
    placer: grid
    nodes_across: 20            # about 4,200 nodes
physics:
  # Barnes-Hut tree (theta = 0.5, quadrupoles; rms force error ~5e-4), cubic-spline softening
  # with eps = half the node spacing. --set physics.gravity.solver=direct runs the exact sum.
  gravity: {solver: octree, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run:
  end_time: 0.8 t_ff
  max_steps: 100000
  checkpoint_every: 0
output:
  snapshot_every: 0.2 t_ff
