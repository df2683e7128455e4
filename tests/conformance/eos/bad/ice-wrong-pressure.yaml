# A deliberately wrong data file: the tester must FAIL it (exit 1) and name the failing check.
# The correct pressure at rho = 926.17, u = 0 is 9.5647e7 Pa (see
# plugins/eos-tillotson/conformance-ice.yaml); 9.6e7 is wrong.
eos: tillotson
parameters: {preset: ice}
reference_states:
  - {rho: 917, u: 0, pressure: 0, regime: compressed}
  - {rho: 926.17, u: 0, pressure: 9.6e7, rel_tol: 1e-10, regime: compressed}
checks:
  zero_pressure_at_reference: true
