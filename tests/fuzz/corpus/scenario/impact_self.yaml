schema_version: 1
bodies:
  t: {radius: 1000 km, density: 1000, placer: grid, nodes_across: 4}
impact: {target: t, impactor: t, speed: -1 km/s, angle: 400 deg}
physics: {gravity: {solver: direct}}
run: {end_time: 1 s}
