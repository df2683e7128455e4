# EOS conformance data: Tillotson with Spheral's "pure ice" (preset pure-ice-spheral: the
# Benz & Asphaug 1999 ice constants but B = 1.33e10 Pa), every option at its default.
# Run it: ejecta eos-conformance plugins/eos-tillotson/conformance-pure-ice-spheral.yaml
#
# Constants: rho0 = 917 kg/m^3, A = 9.47e9 Pa, B = 1.33e10 Pa, u0 = 1e7, u_iv = 7.73e5,
# u_cv = 3.04e6 J/kg, a = 0.3, b = 0.1, alpha = 10, beta = 5. Formulas as in conformance-ice.yaml.
eos: tillotson
parameters: {preset: pure-ice-spheral}
units: {u_cv: 3.04e6 J/kg}
reference_states:
  # eta = 1.01, u = 0: P = 9.47e9*0.01 + 1.33e10*1e-4 = 9.47e7 + 1.33e6 = 9.603e7 Pa.
  - {rho: 926.17, u: 0, pressure: 9.603e7, sound_speed: 3264.7670859637895, rel_tol: 1e-10, regime: compressed}
  - {rho: 917, u: 0, pressure: 0, sound_speed: 3213.588922414979, rel_tol: 1e-10, regime: compressed}
  # Hybrid, as in conformance-ice.yaml but B mu^2 = 1.33e10*0.0025 = 3.325e7:
  #   P_c = 0.3818594*1.7423e9 - 4.735e8 + 3.325e7 = 2.2506365e8 Pa, P_e = 3.0741839e8 Pa (no B),
  #   P = 0.5412439*3.0741839e8 + 0.4587561*2.2506365e8 = 2.6963766e8 Pa.
  - {rho: 871.15, u: 2e6, pressure: 269637656.36782946, sound_speed: 2806.8497122515291, rel_tol: 1e-10, regime: hybrid}
  # eta = 0.5, u = 0: P_c = 9.47e9*(-0.5) + 1.33e10*0.25 = -4.735e9 + 3.325e9 = -1.41e9 -> floor 0.
  - {rho: 458.5, u: 0, pressure: 0, sound_speed: 32.13588922414979, rel_tol: 1e-10, regime: cold-expanded}
  # Plain Tillotson's known oddity with B > A, kept here so that it stays documented: cold states
  # far below rho0 use the compressed form, which tends to B - A = 3.83e9 Pa as rho -> 0.
  # eta = 1e-6: P = 9.47e9*(-0.999999) + 1.33e10*0.999998000001 = 3.8299828700133e9 Pa
  # (cold_expanded: zero-below-eta or ramp remove it).
  - {rho: 9.17e-4, u: 0, pressure: 3829982870.0133, sound_speed: 1292532.0344242919, rel_tol: 1e-10, regime: cold-expanded}
checks:
  zero_pressure_at_reference: true
  positive_sound_speed_squared:
    - {rho: [1e-6 rho0, 20 rho0, 241, log], u: [0, 4 u_cv, 161]}
    - {rho: [1e-6 rho0, 20 rho0, 241, log], u: [1 J/kg, 1000 u_cv, 61, log]}
  continuity_at_regime_switches: true
  monotone_in_density_compressed: true
