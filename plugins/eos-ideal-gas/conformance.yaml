# EOS conformance data: the ideal gas with gamma = 1.4 (Sod's shock tube), P = (gamma - 1) rho u,
# c_s = sqrt(gamma (gamma - 1) u). reference_density keeps its default, 1 kg/m^3.
# Run it: ejecta eos-conformance plugins/eos-ideal-gas/conformance.yaml
eos: ideal-gas
parameters: {gamma: 1.4}
reference_states:
  # Sod's left state: P = 0.4*1*2.5 = 1.0 Pa; c_s = sqrt(1.4*0.4*2.5) = sqrt(1.4) = 1.18322 m/s.
  - {rho: 1, u: 2.5, pressure: 1.0, sound_speed: 1.1832159566199232, rel_tol: 1e-14}
  # Sod's right state: P = 0.4*0.125*2 = 0.1 Pa; c_s = sqrt(1.4*0.4*2) = sqrt(1.12) = 1.05830 m/s.
  - {rho: 0.125, u: 2.0, pressure: 0.1, sound_speed: 1.0583005244258363, rel_tol: 1e-14}
  # A cold gas: P = 0, c_s = 0.
  - {rho: 1, u: 0, pressure: 0, sound_speed: 0}
  # u < 0 is evaluated as u = 0.
  - {rho: 1, u: -5, pressure: 0, sound_speed: 0}
  # Large values stay ordinary: P = 0.4*1e6*1e9 = 4e14 Pa; c_s = sqrt(0.56e9) = 23664.3 m/s.
  - {rho: 1e6, u: 1e9, pressure: 4e14, sound_speed: 23664.319132398465, rel_tol: 1e-14}
checks:
  zero_pressure_at_reference: true
  # u > 0: an ideal gas at u = 0 has c_s = 0 (no floor: a cold gas carries no sound).
  positive_sound_speed_squared: {rho: [1e-6, 1e6, 61, log], u: [1e-6, 1e9, 61, log]}
  continuity_at_regime_switches: true
  monotone_in_density_compressed: true
