# The core is three libraries, each in its own folder (docs/architecture.md, "The pieces"):
#   runtime/  libejecta_core   the small core plugins link: particles, registry and plugin loader,
#                              parameters and units, scenario loading, initial conditions,
#                              simulation, scheduler, spatial indexes, the I/O bus;
#   tools/    libejecta_tools  applications built on the runtime: verification problems,
#                              bombardment Monte Carlo, size sampling, EOS conformance, placement
#                              quality, plots, reference docs;
#   cli/      the `ejecta` program, linking both.
# The rule: runtime includes and links nothing of tools or cli; plugins link only the runtime
# (tests/integration/test_layout.cpp checks both).
add_subdirectory(runtime)
add_subdirectory(tools)
add_subdirectory(cli)
