# EOS conformance data: Tillotson with the Benz & Asphaug (1999) Table II basalt preset, every
# option at its default (cold_expanded: none, pressure_floor: 0 Pa, sound_speed_floor: 0.01).
# Run it: ejecta eos-conformance plugins/eos-tillotson/conformance-basalt.yaml
#
# Constants: rho0 = 2700 kg/m^3, A = B = 2.67e10 Pa, u0 = 4.87e8 J/kg, u_iv = 4.72e6 J/kg,
# u_cv = 1.82e7 J/kg, a = 0.5, b = 1.5, alpha = 5, beta = 5; c0 = sqrt(A/rho0) = 3144.66 m/s.
# Notation and formulas as in conformance-ice.yaml.
eos: tillotson
parameters: {preset: basalt}
units: {u_cv: 1.82e7 J/kg}
reference_states:
  # eta = 1.01, u = 0: P = 2.67e10*0.01 + 2.67e10*1e-4 = 2.67e8 + 2.67e6 = 2.6967e8 Pa.
  - {rho: 2727, u: 0, pressure: 2.6967e8, sound_speed: 3206.9369255481849, rel_tol: 1e-10, regime: compressed}
  # The reference state: P = 0, c_s = c0 = sqrt(2.67e10/2700) = 3144.66 m/s.
  - {rho: 2700, u: 0, pressure: 0, sound_speed: 3144.6603773522013, rel_tol: 1e-10, regime: compressed}
  # eta = 2, u = u0: omega = 1.25, a + b/omega = 0.5 + 1.2 = 1.7, rho u = 5400*4.87e8 = 2.6298e12;
  #   P = 1.7*2.6298e12 + 2.67e10 + 2.67e10 = 4.47066e12 + 5.34e10 = 4.52406e12 Pa.
  - {rho: 5400, u: 4.87e8, pressure: 4.52406e12, sound_speed: 48109.234502790048, rel_tol: 1e-10, regime: compressed}
  # Expanded: eta = 0.5, z = 1, u = 1e8: omega = 1 + 1e8/(4.87e8*0.25) = 1.8213552, rho u = 1.35e11;
  #   P = 0.5*1.35e11 + [1.5*1.35e11/1.8213552 + 2.67e10*(-0.5)*e^-5] e^-5
  #     = 6.75e10 + [1.11180947e11 - 8.9951592e7]*6.7379470e-3 = 6.75e10 + 7.48525239e8
  #     = 6.8248525239e10 Pa.
  - {rho: 1350, u: 1e8, pressure: 68248525239.215361, sound_speed: 9357.9845327641483, rel_tol: 1e-10, regime: expanded}
  # Hybrid: eta = 0.9, u = 1e7, rho u = 2.43e10, omega = 1 + 1e7/(4.87e8*0.81) = 1.0253505, z = 1/9;
  #   P_c = (0.5 + 1.5/1.0253505)*2.43e10 + 2.67e10*(-0.1) + 2.67e10*0.01
  #       = 1.9629144*2.43e10 - 2.403e9 = 4.5295821e10 Pa,
  #   P_e = 0.5*2.43e10 + [3.5548821e10 + 2.67e10*(-0.1)*e^(-5/9)] e^(-5/81)
  #       = 1.215e10 + [3.5548821e10 - 1.5319216e9]*0.9401382 = 4.4130586e10 Pa,
  #   P = [(1e7 - 4.72e6) P_e + (1.82e7 - 1e7) P_c]/(1.82e7 - 4.72e6)
  #     = 0.3916914*4.4130586e10 + 0.6083086*4.5295821e10 = 4.4839408e10 Pa.
  - {rho: 2430, u: 1e7, pressure: 44839408353.030213, sound_speed: 8180.116063345887, rel_tol: 1e-10, regime: hybrid}
  # Cold expanded: eta = 0.9, u = 0: P_c = -2.67e9 + 2.67e8 = -2.403e9 Pa -> floor 0;
  #   c_s^2 = 0.8*2.67e10/2700 + (-2.403e9/2430)*(0.5 + 1.5) = 7.911111e6 - 1.977778e6
  #   = 5.933333e6 -> c_s = 2435.84 m/s.
  - {rho: 2430, u: 0, pressure: 0, sound_speed: 2435.8434541926814, rel_tol: 1e-10, regime: cold-expanded}
  # The extremes: rho = 1000 rho0, u = 1000 u_cv = 1.82e10: omega = 1 + 1.82e10/(4.87e8*1e6),
  #   P = (0.5 + 1.5/omega)*2.7e6*1.82e10 + 2.67e10*999 + 2.67e10*999^2 = 1.2495055e17 Pa.
  - {rho: 2.7e6, u: 1000 u_cv, pressure: 1.2495054543764484e17, sound_speed: 385641.90700696207, rel_tol: 1e-10, regime: compressed}
checks:
  zero_pressure_at_reference: true
  positive_sound_speed_squared:
    - {rho: [1e-6 rho0, 20 rho0, 241, log], u: [0, 4 u_cv, 161]}
    - {rho: [1e-6 rho0, 20 rho0, 241, log], u: [1 J/kg, 1000 u_cv, 61, log]}
  continuity_at_regime_switches: true
  monotone_in_density_compressed: true
