--- !!binary
AAAA
...
--- [1, 2
