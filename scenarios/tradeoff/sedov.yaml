# Speed against accuracy for a verification problem with an analytic solution: the Sedov-Taylor
# blast of scenarios/verification/sedov.yaml (gamma = 5/3, uniform gas of density 1, E = 1 in the
# nodes within 0.06 of the centre, a periodic unit box, to t = 0.05). The error is against the
# self-similar solution: `ejecta verify sedov`'s density_l1, the L1 norm of rho - rho_exact over
# the sphere of 1.5 shock radii (particles weighted by their volume m / rho), and its shock
# radius error, over resolution x the SPH kernel (each at its recommended eta):
#
#   ejecta sweep scenarios/tradeoff/sedov.yaml \
#       --vary bodies.gas.nodes_across=16,24,32,40 \
#       --vary physics.hydro.kernel=cubic-spline,wendland-c2,wendland-c4 \
#       --verify sedov --jobs 2 --threads 1 --out output/tradeoff-sedov
#
# It writes sweep.csv, sweep.md, sweep.json, sweep.png and pareto.png into the folder;
# docs/tradeoffs.md has the table and plots, the machine they ran on, and what they say.
# Everything but the comments is scenarios/verification/sedov.yaml's.
schema_version: 1
domain:
  periodic: xyz
  lower: [-0.5, -0.5, -0.5]
  upper: [0.5, 0.5, 0.5]
materials:
  gas: {eos: ideal-gas, gamma: 1.6666666666666667}
bodies:
  gas:
    material: gas
    shape: box
    size: [1, 1, 1]
    density: 1
    internal_energy: 1.5e-5   # P = 1e-5
    blast_energy: 1
    blast_radius: 0.06
    placer: grid
    nodes_across: 32
physics:
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.2}
run:
  end_time: 0.05
output:
  snapshot_every: 0.025
