schema_version: 1
bodies:
  a: {radius: "1e400 km", density: -0, placer: grid, nodes_across: 99999999999999999999}
