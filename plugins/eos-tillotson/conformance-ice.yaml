# EOS conformance data: Tillotson with the Benz & Asphaug (1999) Table II ice preset, every
# option at its default (cold_expanded: none, pressure_floor: 0 Pa, sound_speed_floor: 0.01).
# Run it: ejecta eos-conformance plugins/eos-tillotson/conformance-ice.yaml
#
# Constants: rho0 = 917 kg/m^3, A = B = 9.47e9 Pa, u0 = 1e7 J/kg, u_iv = 7.73e5 J/kg,
# u_cv = 3.04e6 J/kg, a = 0.3, b = 0.1, alpha = 10, beta = 5; c0 = sqrt(A/rho0) = 3213.59 m/s.
# Notation: eta = rho/rho0, mu = eta - 1, z = 1/eta - 1, omega = u/(u0 eta^2) + 1,
#   P_c = (a + b/omega) rho u + A mu + B mu^2,
#   P_e = a rho u + [b rho u/omega + A mu e^(-beta z)] e^(-alpha z^2),
#   c_s^2 = dP/drho + (P/rho^2) dP/du, floored at (0.01 c0)^2 = 1032.7 m^2/s^2.
# The pressures below follow from these by hand (shown); the sound speeds to 17 digits were
# checked against a 50-digit evaluation with numerical derivatives.
eos: tillotson
parameters: {preset: ice}
units: {u_cv: 3.04e6 J/kg}
reference_states:
  # eta = 1.01, mu = 0.01, u = 0: P = A mu + B mu^2 = 9.47e9*0.01 + 9.47e9*1e-4 = 9.47e7 + 9.47e5
  #   = 9.5647e7 Pa. c_s^2 = (A + 2 B mu)/rho0 + (P/rho)(a + b) = 9.6594e9/917
  #   + (9.5647e7/926.17)*0.4 = 1.053370e7 + 4.1309e4 = 1.057501e7 -> c_s = 3251.92 m/s.
  - {rho: 926.17, u: 0, pressure: 9.5647e7, sound_speed: 3251.9233466615883, rel_tol: 1e-10, regime: compressed}
  # The reference state: mu = 0, u = 0: P = 0; c_s^2 = A/rho0 -> c_s = c0 = 3213.59 m/s.
  - {rho: 917, u: 0, pressure: 0, sound_speed: 3213.588922414979, rel_tol: 1e-10, regime: compressed}
  # eta = 2, u = u0: omega = 1 + 1/4 = 1.25, a + b/omega = 0.3 + 0.08 = 0.38, rho u = 1.834e10;
  #   P = 0.38*1.834e10 + A*1 + B*1 = 6.9692e9 + 1.894e10 = 2.59092e10 Pa.
  - {rho: 1834, u: 1e7, pressure: 2.59092e10, sound_speed: 6343.7958082106053, rel_tol: 1e-10, regime: compressed}
  # Expanded (rho < rho0, u >= u_cv): eta = 0.5, z = 1, omega = 1 + 1e7/(1e7*0.25) = 5, rho u = 4.585e9;
  #   P = 0.3*4.585e9 + [0.1*4.585e9/5 + 9.47e9*(-0.5)*e^-5] e^-10
  #     = 1.3755e9 + [9.17e7 - 3.1904179e7]*4.5399930e-5 = 1.3755e9 + 2714.726 = 1.3755027147e9 Pa.
  - {rho: 458.5, u: 1e7, pressure: 1375502714.7260716, sound_speed: 1974.901094372273, rel_tol: 1e-10, regime: expanded}
  # Hybrid (u_iv < u < u_cv): eta = 0.95, u = 2e6, rho u = 1.7423e9, omega = 1 + 2e6/(1e7*0.9025)
  #   = 1.2216066, z = 1/0.95 - 1 = 0.0526316;
  #   P_c = (0.3 + 0.1/1.2216066)*1.7423e9 + 9.47e9*(-0.05) + 9.47e9*0.0025
  #       = 0.3818594*1.7423e9 - 4.49825e8 = 2.1548865e8 Pa,
  #   P_e = 0.3*1.7423e9 + [1.4262365e8 + 9.47e9*(-0.05)*e^(-5*0.0526316)] e^(-10*0.0526316^2)
  #       = 5.2269e8 + [1.4262365e8 - 3.6394182e8]*0.9726793 = 3.0741839e8 Pa,
  #   P = [(2e6 - 7.73e5) P_e + (3.04e6 - 2e6) P_c]/(3.04e6 - 7.73e5)
  #     = 0.5412439*3.0741839e8 + 0.4587561*2.1548865e8 = 2.6524507e8 Pa.
  - {rho: 871.15, u: 2e6, pressure: 265245067.04273021, sound_speed: 2840.4509657259996, rel_tol: 1e-10, regime: hybrid}
  # Cold expanded (u <= u_iv): eta = 0.9, u = 0: P_c = -9.47e8 + 9.47e7 = -8.523e8 Pa, raised to
  #   the pressure floor 0 (no tension). c_s from the unfloored P: c_s^2 = 0.8*9.47e9/917
  #   + (-8.523e8/825.3)*0.4 = 8.261723e6 - 4.13086e5 = 7.848637e6 -> c_s = 2801.54 m/s.
  - {rho: 825.3, u: 0, pressure: 0, sound_speed: 2801.5418717777327, rel_tol: 1e-10, regime: cold-expanded}
  # Cold and far expanded, eta = 0.1, mu = -0.9: P_c = -8.523e8 Pa again -> 0; the analytic
  #   c_s^2 = (A + 2 B mu)/rho0 + (P_c/rho)(a + b) = -7.576e9/917 - (8.523e8/91.7)*0.4
  #   = -8.262e6 - 3.718e6 = -1.198e7 < 0, so c_s is the floor 0.01 c0 = 32.1359 m/s.
  - {rho: 91.7, u: 0, pressure: 0, sound_speed: 32.13588922414979, rel_tol: 1e-10, regime: cold-expanded}
  # The extremes: rho = 1000 rho0, u = 1000 u_cv = 3.04e9: omega = 1 + 3.04e9/(1e7*1e6) = 1.000304,
  #   P = (0.3 + 0.1/1.000304)*917000*3.04e9 + 9.47e9*999 + 9.47e9*999^2
  #     = 0.3999696*2.78768e15 + 9.46053e15 = 1.0575517e16 Pa.
  - {rho: 917000, u: 1000 u_cv, pressure: 10575517280282794, sound_speed: 162703.61249874851, rel_tol: 1e-10, regime: compressed}
  # rho = 1e-6 rho0, u = 1000 u_cv: z = 999999, both exponentials underflow to 0: P = a rho u
  #   = 0.3*9.17e-4*3.04e9 = 836304 Pa; c_s^2 = a (1 + a) u = 0.39*3.04e9 = 1.1856e9.
  - {rho: 9.17e-4, u: 1000 u_cv, pressure: 836304, sound_speed: 34432.542746651749, rel_tol: 1e-10, regime: expanded}
  # rho = 1e-6 rho0, u = 0: P_c = A mu + B mu^2 = -9.47e9*0.999999 + 9.47e9*0.999998 = -9469.99 Pa -> 0.
  - {rho: 9.17e-4, u: 0, pressure: 0, sound_speed: 32.13588922414979, rel_tol: 1e-10, regime: cold-expanded}
  # u < 0 is evaluated as u = 0 (the same state as rho = 926.17, u = 0 above).
  - {rho: 926.17, u: -1e5, pressure: 9.5647e7, rel_tol: 1e-10, regime: compressed}
checks:
  zero_pressure_at_reference: true
  # rho from 1e-6 rho0 to 20 rho0; u from 0 to 4 u_cv finely (both switches u_iv, u_cv inside),
  # and up to 1000 u_cv geometrically.
  positive_sound_speed_squared:
    - {rho: [1e-6 rho0, 20 rho0, 241, log], u: [0, 4 u_cv, 161]}
    - {rho: [1e-6 rho0, 20 rho0, 241, log], u: [1 J/kg, 1000 u_cv, 61, log]}
  continuity_at_regime_switches: true
  monotone_in_density_compressed: true
