schema_version: 1
	bodies: {}
