# The bombardment Monte Carlo of the seed's Appendix B for Uranus's mid-sized moons (see
# lhb-saturn.yaml for the method and where each input comes from).
#
#   ejecta mc scenarios/lhb-uranus.yaml            (docs/bombardment.md)
#
# - radii and bulk densities: JPL planetary satellite parameters (approximate mean radii);
# - mean impact speeds: Zahnle et al. (2003) Table 1 (via cratermaker), Rayleigh-distributed;
# - the number of impactors is the same assumed `per_area` as for Saturn (NOT from the seed).
schema_version: 1

bombardment:
  runs: 1000
  seed: 2015
  thresholds: [1, 2, 3]

impactors:
  density: 1000 kg/m^3
  per_area: 1e-2 km^-2
  distribution: {model: segmented-power-law, preset: isd, r_min: 1 km}

angle: {distribution: isotropic}

outcome: {model: ls12, preset: seed}

targets:
  Miranda: {radius: 235.8 km, density: 1200 kg/m^3, speed: {distribution: rayleigh, mean: 12.5 km/s}}
  Ariel:   {radius: 578.9 km, density: 1592 kg/m^3, speed: {distribution: rayleigh, mean: 10.3 km/s}}
  Umbriel: {radius: 584.7 km, density: 1459 kg/m^3, speed: {distribution: rayleigh, mean: 8.7 km/s}}
  Titania: {radius: 788.9 km, density: 1662 kg/m^3, speed: {distribution: rayleigh, mean: 6.8 km/s}}
  Oberon:  {radius: 761.4 km, density: 1559 kg/m^3, speed: {distribution: rayleigh, mean: 5.9 km/s}}

output:
  directory: output/lhb-uranus
