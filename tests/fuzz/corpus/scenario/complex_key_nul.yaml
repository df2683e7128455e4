schema_version: 1
? [complex, key]
: value
bodies: {"\u0000": {radius: 1}}
