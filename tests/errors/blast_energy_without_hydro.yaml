# A point explosion (blast_energy) in a gravity-only scene.
# expect: tests/errors/blast_energy_without_hydro.yaml:5:96: error: bodies.sphere.blast_energy: a blast heats the gas, so it needs physics.hydro
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6, blast_energy: 1e20 J}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
