# A key given twice in one map: YAML leaves the meaning to the reader, and the first value used
# to win without a word. Each repeat is refused where it is written, naming the first.
# expect: tests/errors/duplicate_key.yaml:8:76: error: 'radius' is given twice in this map (first on line 8); keep one
# expect: tests/errors/duplicate_key.yaml:15:3: error: 'end_time' is given twice in this map (first on line 14); keep one
schema_version: 1
bodies:
  sphere:
    {radius: 1000 km, density: 1000 kg/m^3, placer: grid, nodes_across: 6, radius: 500 km}
physics:
  gravity: {solver: direct, softening_factor: 0.5}
timestep:
  acceleration: {fraction: 0.05}
run:
  end_time: 1 s
  end_time: 2 s
