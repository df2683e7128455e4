# Node placement compared: one 1000 km radius cold ice sphere (Benz & Asphaug 1999 Tillotson
# ice) in exact hydrostatic equilibrium, with self-gravity (octree) and SPH, built in turn by every
# node placer (grid, hcp, shells, random) and left alone for a few gravity times:
#   ejecta compare-placers scenarios/placer-comparison.yaml --out output/placer-comparison
# prints a table and writes output/placer-comparison/placers.{md,csv,json,png}, with each run in
# output/placer-comparison/<placer>/ (snapshots, diagnostics.csv, manifest.json).
#
# What it measures (core/tools/include/ejecta/tools/placement_quality.hpp):
#   - on the nodes as placed: nearest-neighbour spacing (mean, coefficient of variation),
#     neighbours within each node's kernel support, and the SPH summation density
#     rho_i = sum_j m_j W(r_ij, h_i) against the hydrostatic profile density the node starts with:
#     bias (mean of rho_sph / rho_profile - 1) and scatter (rms about it) in the bulk (r < 0.7 R)
#     and in the outermost smoothing length, and a radial profile (placers.png);
#   - after `--gravity-times T` (default 2; t_grav = (G rho)^-1/2 = 4,044 s here): v_rms / v_esc
#     (v_esc = 716 m/s) and the drift of the mass-weighted rms radius. The structure is in exact
#     hydrostatic equilibrium, so what moves is the placement's own noise: the density scatter
#     turns into pressure noise and the lattice into its own arrangement.
#   `--gravity-times 0` measures the placements alone (seconds).
# The body is built from `count` nodes, so every placer puts the same number of nodes in the
# sphere (equal cost; hcp at equal `nodes_across` would hold sqrt(2) times as many as grid).
# Resolution: --set bodies.target.count=32000 (twice as many across); to compare at equal
# spacing instead: --set bodies.target.count=~ --set bodies.target.nodes_across=60. No `relax`
# here: a settling run before the comparison would measure the settled state, not the placement.
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  target:
    material: ice
    radius: 1000 km
    placer: grid               # replaced by each placer in turn
    count: 4000
    hydrostatic: exact
    internal_energy_profile: cold
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 2 t_grav           # compare-placers sets it from --gravity-times
output:
  snapshot_every: 1 t_grav
