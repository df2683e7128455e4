schema_version: 1
materials: {ice: {eos: tillotson, preset: ice, rho0: "1 kg/m^3/s^-3^4"}}
bodies: {t: {material: ice, radius: "1 km km", placer: hcp, nodes_across: 4, hydrostatic: exact}}
physics: {hydro: {solver: sph}, gravity: {solver: octree, theta: .nan}}
run: {end_time: "1 t_ff t_grav"}
