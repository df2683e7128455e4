#pragma once
// Physical dimensions and quantities with units. Inside Ejecta everything is SI; YAML quantities
// may be SI numbers or strings with units ("1000 km", "13 km/s", "0.917 g/cm^3", "3 deg").
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "ejecta/sdk/export.hpp"

namespace ejecta::sdk {

// Exponents of mass, length, time, temperature and plane angle. Angle is kept as a dimension
// of its own so that "3 km" is refused where an angle is expected; its SI unit is the radian.
struct Dimension {
  std::int8_t mass = 0, length = 0, time = 0, temperature = 0, angle = 0;

  friend constexpr bool operator==(const Dimension&, const Dimension&) = default;
  constexpr Dimension operator*(const Dimension& o) const {
    return {static_cast<std::int8_t>(mass + o.mass), static_cast<std::int8_t>(length + o.length),
            static_cast<std::int8_t>(time + o.time),
            static_cast<std::int8_t>(temperature + o.temperature),
            static_cast<std::int8_t>(angle + o.angle)};
  }
  constexpr Dimension operator/(const Dimension& o) const { return *this * o.pow(-1); }
  constexpr Dimension pow(int p) const {
    return {static_cast<std::int8_t>(mass * p), static_cast<std::int8_t>(length * p),
            static_cast<std::int8_t>(time * p), static_cast<std::int8_t>(temperature * p),
            static_cast<std::int8_t>(angle * p)};
  }
  constexpr bool dimensionless() const { return *this == Dimension{}; }

  EJECTA_API std::string si_unit() const;  // "m s^-1", "kg m^-3", "Pa", "J", "N", "W"; "1" for dimensionless
  EJECTA_API std::string name() const;     // "speed", "density", or the SI unit if unnamed
};

namespace dim {
inline constexpr Dimension none{};
inline constexpr Dimension mass{1, 0, 0, 0, 0};
inline constexpr Dimension length{0, 1, 0, 0, 0};
inline constexpr Dimension time{0, 0, 1, 0, 0};
inline constexpr Dimension temperature{0, 0, 0, 1, 0};
inline constexpr Dimension angle{0, 0, 0, 0, 1};
inline constexpr Dimension speed = length / time;
inline constexpr Dimension acceleration = speed / time;
inline constexpr Dimension density = mass / length.pow(3);
inline constexpr Dimension energy = mass * speed.pow(2);
inline constexpr Dimension specific_energy = speed.pow(2);
inline constexpr Dimension pressure = mass / length / time.pow(2);
inline constexpr Dimension momentum = mass * speed;
inline constexpr Dimension angular_momentum = momentum * length;
inline constexpr Dimension specific_potential = speed.pow(2);
inline constexpr Dimension force = mass * acceleration;
inline constexpr Dimension power = energy / time;
}  // namespace dim

struct Quantity {
  double value = 0.0;  // SI
  Dimension dimension;
};

// Units a scene defines on top of the built-in ones (t_grav and t_ff of the target, say).
using UnitTable = std::map<std::string, Quantity, std::less<>>;

// Parses "1000 km", "13 km/s", "0.917 g/cm^3", "9.47 GPa", "2 t_grav", "1.5e3" (SI number).
// Throws InputError with a message that names the unit at fault and suggests a known one.
EJECTA_API Quantity parse_quantity(std::string_view text, const UnitTable* scene_units = nullptr);

// Parses a unit expression alone ("km/s", "kg m^-3") into its SI factor and dimension.
EJECTA_API Quantity parse_unit(std::string_view unit, const UnitTable* scene_units = nullptr);

}  // namespace ejecta::sdk
