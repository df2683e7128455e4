# The bombardment Monte Carlo of the seed's Appendix B for Saturn's mid-sized moons: comets from
# the Iapetus Scaled Distribution (Appendix C, r_min = 1 km) hit each moon at random speeds and
# angles; the LS12 outcome model (B1-B17) judges each impact. Output: the fraction of runs with
# at least one impact above 1, 2 and 3 x Q*_RD' per moon (the seed's Figure S1) and the sampled
# size distribution scaled to 800 bodies above 1100 km (Figure S2).
#
#   ejecta mc scenarios/lhb-saturn.yaml            (about 10 s on 2 cores; docs/bombardment.md)
#
# Inputs and where they come from:
# - radii and bulk densities: JPL planetary satellite parameters (approximate mean radii);
# - mean impact speeds of heliocentric comets: Zahnle et al. (2003, Icarus 163, 263) Table 1,
#   read from the cratermaker code (MintonGroup); drawn from a Rayleigh distribution with that
#   mean (an assumption: the seed does not give its speed distribution);
# - impactor density 1000 kg/m^3, as the seed's SPH impacts (comets may be 400-600 kg/m^3);
# - the number of impactors: NOT from the seed. Its per-moon numbers (from Charnoz et al. 2009)
#   are not in our reference set, so every moon gets `impactors.per_area` comets with r > 1 km
#   per km^2 of its cross-section pi R^2, one assumed number for the whole system (no planetary
#   focusing). docs/bombardment.md shows how the answer depends on it; replace it with
#   `targets.NAME.impactors` (or `delivered_mass`) when you have published numbers.
schema_version: 1

bombardment:
  runs: 1000
  seed: 2015
  thresholds: [1, 2, 3]
  impactor_count: poisson

impactors:
  density: 1000 kg/m^3
  per_area: 1e-2 km^-2
  distribution: {model: segmented-power-law, preset: isd, r_min: 1 km}

angle: {distribution: isotropic}

outcome: {model: ls12, preset: seed}

targets:
  Mimas:     {radius: 198.2 km, density: 1149 kg/m^3, speed: {distribution: rayleigh, mean: 27 km/s}}
  Enceladus: {radius: 252.1 km, density: 1609 kg/m^3, speed: {distribution: rayleigh, mean: 24 km/s}}
  Tethys:    {radius: 531.1 km, density: 984 kg/m^3,  speed: {distribution: rayleigh, mean: 21 km/s}}
  Dione:     {radius: 561.4 km, density: 1478 kg/m^3, speed: {distribution: rayleigh, mean: 19 km/s}}
  Rhea:      {radius: 763.8 km, density: 1236 kg/m^3, speed: {distribution: rayleigh, mean: 16 km/s}}
  Iapetus:   {radius: 734.5 km, density: 1088 kg/m^3, speed: {distribution: rayleigh, mean: 6.1 km/s}}

output:
  directory: output/lhb-saturn
  size_samples: 10000000
  scale_to: 800
  scale_above: 1100 km
