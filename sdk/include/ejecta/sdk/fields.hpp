#pragma once
// Particle fields are declared by name by the components that need them; a field nobody
// declares is never allocated. The standard fields below carry the names that snapshots use
// (SWIFT/GADGET conventions, so yt, h5py and ParaView read them).
//
// A field declaration is typed: sdk::Field<T> is a FieldSpec whose element type T (double,
// Vec3 or std::int64_t) is fixed at compile time, so ParticleStore::get(field) returns the
// matching span (std::span<double>, Vec3Span, std::span<std::int64_t>) and using a vec3 field
// as a real one does not compile. Declare a component's own fields the same way:
//   inline const sdk::Field<double> my_field{"my_field", sdk::dim::none, "", "What it holds"};
// FieldSpec stays the untyped description (store.fields(), writers, checkpoints).
#include <cstdint>
#include <string>
#include <utility>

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

// The element type of a vector field (three doubles per particle, three arrays x, y, z): a tag
// for Field<Vec3>; the values are read through Vec3Span (particles.hpp).
struct Vec3 {};

// The FieldType of each element type a typed declaration may carry.
template <class T>
struct FieldTypeOf;
template <>
struct FieldTypeOf<double> {
  static constexpr FieldType value = FieldType::real;
};
template <>
struct FieldTypeOf<Vec3> {
  static constexpr FieldType value = FieldType::vec3;
};
template <>
struct FieldTypeOf<std::int64_t> {
  static constexpr FieldType value = FieldType::integer;
};

// A field declaration whose type is part of its C++ type. It is a FieldSpec (store.declare
// takes it as one, field.name is its name); declare them const, so the type cannot change.
template <class T>
struct Field : FieldSpec {
  using element_type = T;
  Field(std::string name_, Dimension dimension_, std::string output_name_, std::string description_)
      : FieldSpec{std::move(name_), FieldTypeOf<T>::value, std::move(dimension_), std::move(output_name_),
                  std::move(description_)} {}
};

namespace field {
inline const Field<Vec3> position{"position", dim::length, "Coordinates", "Position of the particle"};
inline const Field<Vec3> velocity{"velocity", dim::speed, "Velocities", "Velocity of the particle"};
inline const Field<Vec3> acceleration{"acceleration", dim::acceleration, "Accelerations",
                                      "Total acceleration of the particle"};
inline const Field<double> mass{"mass", dim::mass, "Masses", "Mass of the particle"};
inline const Field<std::int64_t> id{"id", dim::none, "ParticleIDs", "Unique, stable particle identifier"};
inline const Field<std::int64_t> material{"material", dim::none, "MaterialIDs",
                                         "Index of the particle's material in the scenario"};
inline const Field<std::int64_t> body{"body", dim::none, "BodyIDs", "Index of the body the particle started in"};
inline const Field<double> potential{"potential", dim::specific_potential, "Potentials",
                                     "Gravitational potential per unit mass"};
inline const Field<Vec3> gravity_acceleration{"gravity_acceleration", dim::acceleration, "GravityAccelerations",
                                              "Gravitational part of the acceleration"};
inline const Field<double> density{"density", dim::density, "Densities", "Mass density"};
inline const Field<double> internal_energy{"internal_energy", dim::specific_energy, "InternalEnergies",
                                           "Specific internal energy"};
inline const Field<double> pressure{"pressure", dim::pressure, "Pressures", "Pressure"};
inline const Field<double> sound_speed{"sound_speed", dim::speed, "SoundSpeeds", "Sound speed"};
inline const Field<double> smoothing_length{"smoothing_length", dim::length, "SmoothingLengths",
                                            "SPH smoothing length h"};
// An anisotropic kernel's shortest axis, 1 / lambda_max(H) (hydro.asph declares it): the Courant
// step is taken over it where it exists, since a signal crosses the kernel fastest along it.
inline const Field<double> shortest_smoothing_axis{
    "shortest_smoothing_axis", dim::length, "SmoothingShortestAxes",
    "Shortest axis 1/lambda_max(H) of an anisotropic kernel; the Courant step uses it in place of h"};
// Rates and auxiliary hydro fields. Rates are not written to snapshots (checkpoints hold every
// field, so a restart continues bit for bit).
inline const Field<double> density_rate{"density_rate", dim::density / dim::time, "",
                                        "d(rho)/dt from the continuity equation"};
inline const Field<double> internal_energy_rate{"internal_energy_rate", dim::specific_energy / dim::time, "",
                                                "du/dt from the SPH energy equation"};
inline const Field<double> signal_speed{"signal_speed", dim::speed, "MaxSignalSpeeds",
                                        "Largest pairwise signal speed over the neighbours (Courant step)"};
inline const Field<double> balsara{"balsara", dim::none, "BalsaraSwitches",
                                   "Balsara factor |div v| / (|div v| + |curl v| + eps c/h) limiting viscosity in shear"};
inline const Field<double> velocity_divergence{"velocity_divergence", dim::none / dim::time, "VelocityDivergences",
                                               "SPH estimate of div v"};
}  // namespace field

}  // namespace ejecta::sdk
