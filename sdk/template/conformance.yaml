# EOS conformance data for eos.murnaghan with the `water` preset (Tait's water, Cole 1948):
# rho0 = 1000 kg/m^3, n = 7.15, K0 = 7.15 x 304.7 MPa = 2.178605 GPa, no tension.
#   P = K0/n ((rho/rho0)^n - 1) = 304.7 MPa ((rho/rho0)^7.15 - 1),  c_s = sqrt(K0/rho0 (rho/rho0)^6.15)
# Run it (after building into ./build):  ejecta eos-conformance conformance.yaml
# The reference states were computed by hand from the formulas above, not by the plugin.
eos: murnaghan
plugin_paths: [build]
parameters: {preset: water}
reference_states:
  # At rho0: P = 0; c_s = sqrt(2.178605e6) = 1476.0098 m/s (water's measured sound speed is
  # about 1480 m/s at 20 C: the preset is a fair fit).
  - {rho: 1000, u: 0, pressure: 0, sound_speed: 1476.0098238155463, rel_tol: 1e-12, regime: compressed}
  # 10 % compression: 1.1^7.15 = 1.976790, P = 304.7 MPa x 0.976790 = 297.62 MPa.
  - {rho: 1100, u: 0, pressure: 2.9762397896961224e8, sound_speed: 1978.6626451475954, rel_tol: 1e-12}
  # The internal energy does not enter (a cold EOS).
  - {rho: 1100, u: 1e7, pressure: 2.9762397896961224e8, sound_speed: 1978.6626451475954, rel_tol: 1e-12}
  # Doubled density: 2^7.15 = 142.0258, P = 304.7 MPa x 141.0258 = 42.97 GPa.
  - {rho: 2000, u: 0, pressure: 4.297028472180128e10, sound_speed: 12438.16989675087, rel_tol: 1e-12}
  # Below rho0 the formula's tension (-161 MPa at 900 kg/m^3) is clamped to min_pressure = 0;
  # the sound speed stays the formula's, sqrt(K0/rho0 0.9^6.15).
  - {rho: 900, u: 0, pressure: 0, sound_speed: 1067.5419856959334, rel_tol: 1e-12, regime: floor}
grid: {rho: [1e-6 rho0, 20 rho0, 200, log], u: [0, 1e8, 21]}
checks:
  zero_pressure_at_reference: true
  positive_sound_speed_squared: true
  continuity_at_regime_switches: true
  monotone_in_density_compressed: true
