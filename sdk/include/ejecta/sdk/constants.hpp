#pragma once
namespace ejecta::sdk::constants {
// CODATA 2018 Newtonian constant of gravitation.
inline constexpr double G = 6.67430e-11;  // m^3 kg^-1 s^-2
inline constexpr double pi = 3.14159265358979323846;
}  // namespace ejecta::sdk::constants
