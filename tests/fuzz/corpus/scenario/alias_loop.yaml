schema_version: 1
x: &a [*a, *a]
bodies: *a
