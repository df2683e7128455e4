# A deliberately wrong data file: rho = 825.3 < rho0 with u_iv < u < u_cv is hybrid, not expanded
# (the expanded form is never chosen by density alone: codes that did so lost the hybrid regime).
eos: tillotson
parameters: {preset: ice}
reference_states:
  - {rho: 825.3, u: 2e6, regime: expanded}
