# Extreme: two bodies touching at zero relative speed. A 500 km and a 250 km ice moon (cold
# Tillotson ice, exact hydrostatic structures, HCP at the same 125 km node spacing: 8 and 4 nodes
# across) start with their surfaces touching and both at rest. The `impact:` block needs a
# positive speed, so the bodies are placed by hand: centres 750 km apart, on the x axis. Gravity
# alone then pulls them together, at speeds up to their mutual escape speed (310 m/s) and with
# no shock to speak of: in one gravity time their centres close from 750 to about 560 km.
# Expected: finishes; every field finite; the bodies close in; energy conserved to 1e-4 of
# |E_pot(0)|, momentum to 1e-3 of M_small v_esc (tests/integration/test_extremes.cpp, Extremes.*).
schema_version: 1
materials:
  ice: {eos: tillotson, preset: ice}
bodies:
  big: {material: ice, radius: 500 km, placer: hcp, nodes_across: 8, hydrostatic: exact,
        internal_energy_profile: cold}
  small: {material: ice, radius: 250 km, placer: hcp, nodes_across: 4, hydrostatic: exact,
          internal_energy_profile: cold, position: [750 km, 0, 0]}
physics:
  gravity: {solver: octree}
  hydro: {solver: sph}
timestep:
  courant: {factor: 0.3}
  acceleration: {fraction: 0.25}
run:
  end_time: 1 t_grav
output:
  snapshot_every: 0.5 t_grav
