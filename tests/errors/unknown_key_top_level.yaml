# A misspelt top-level section.
# expect: tests/errors/unknown_key_top_level.yaml:11:1: error: unknown key 'bodys' in the scenario; did you mean 'bodies'? (allowed: domain, materials, bodies, impact, physics, timestep, run, output, analysis, schema_version, plugin_paths)
schema_version: 1
bodies:
  sphere: {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run: {end_time: 0.8 t_ff, max_steps: 3}
bodys:
  other: {}
