#pragma once
// Particle fields are declared by name by the components that need them; a field nobody
// declares is never allocated. The standard fields below carry the names that snapshots use
// (SWIFT/GADGET conventions, so yt, h5py and ParaView read them).
#include <string>

#include "ejecta/sdk/units.hpp"

namespace ejecta::sdk {

enum class FieldType {
  real,       // one double per particle
  vec3,       // three doubles per particle, stored as three separate arrays (x, y, z)
  symtensor,  // six doubles per particle (xx, xy, xz, yy, yz, zz), six arrays
  integer,    // one int64 per particle
};
constexpr int components(FieldType t) {
  return t == FieldType::vec3 ? 3 : t == FieldType::symtensor ? 6 : 1;
}

struct FieldSpec {
  std::string name;         // internal name: "position"
  FieldType type = FieldType::real;
  Dimension dimension;      // SI dimension, written as unit metadata
  std::string output_name;  // snapshot dataset name ("Coordinates"); empty: not in snapshots
  std::string description;
};

namespace field {
inline const FieldSpec position{"position", FieldType::vec3, dim::length, "Coordinates",
                                "Position of the particle"};
inline const FieldSpec velocity{"velocity", FieldType::vec3, dim::speed, "Velocities",
                                "Velocity of the particle"};
inline const FieldSpec acceleration{"acceleration", FieldType::vec3, dim::acceleration,
                                    "Accelerations", "Total acceleration of the particle"};
inline const FieldSpec mass{"mass", FieldType::real, dim::mass, "Masses", "Mass of the particle"};
inline const FieldSpec id{"id", FieldType::integer, dim::none, "ParticleIDs",
                          "Unique, stable particle identifier"};
inline const FieldSpec material{"material", FieldType::integer, dim::none, "MaterialIDs",
                                "Index of the particle's material in the scenario"};
inline const FieldSpec body{"body", FieldType::integer, dim::none, "BodyIDs",
                            "Index of the body the particle started in"};
inline const FieldSpec potential{"potential", FieldType::real, dim::specific_potential,
                                 "Potentials", "Gravitational potential per unit mass"};
inline const FieldSpec gravity_acceleration{"gravity_acceleration", FieldType::vec3,
                                            dim::acceleration, "GravityAccelerations",
                                            "Gravitational part of the acceleration"};
inline const FieldSpec density{"density", FieldType::real, dim::density, "Densities",
                               "Mass density"};
inline const FieldSpec internal_energy{"internal_energy", FieldType::real, dim::specific_energy,
                                       "InternalEnergies", "Specific internal energy"};
inline const FieldSpec pressure{"pressure", FieldType::real, dim::pressure, "Pressures",
                                "Pressure"};
inline const FieldSpec sound_speed{"sound_speed", FieldType::real, dim::speed, "SoundSpeeds",
                                   "Sound speed"};
inline const FieldSpec smoothing_length{"smoothing_length", FieldType::real, dim::length,
                                        "SmoothingLengths", "SPH smoothing length h"};
// Rates and auxiliary hydro fields. Rates are not written to snapshots (checkpoints hold every
// field, so a restart continues bit for bit).
inline const FieldSpec density_rate{"density_rate", FieldType::real, dim::density / dim::time, "",
                                    "d(rho)/dt from the continuity equation"};
inline const FieldSpec internal_energy_rate{"internal_energy_rate", FieldType::real,
                                            dim::specific_energy / dim::time, "",
                                            "du/dt from the SPH energy equation"};
inline const FieldSpec signal_speed{"signal_speed", FieldType::real, dim::speed, "MaxSignalSpeeds",
                                    "Largest pairwise signal speed over the neighbours (Courant step)"};
inline const FieldSpec balsara{"balsara", FieldType::real, dim::none, "BalsaraSwitches",
                               "Balsara factor |div v| / (|div v| + |curl v| + eps c/h) limiting viscosity in shear"};
inline const FieldSpec velocity_divergence{"velocity_divergence", FieldType::real, dim::none / dim::time,
                                           "VelocityDivergences", "SPH estimate of div v"};
}  // namespace field

}  // namespace ejecta::sdk
