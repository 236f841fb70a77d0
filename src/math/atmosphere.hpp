#pragma once
// ISA standard atmosphere (helicopter-model-spec.md §3; ICAO Doc 7488 / ISO 2533), troposphere and
// lower stratosphere.
// Usage: `const auto a = rotorsim::math::isa(h);` with h the geopotential altitude in m (h = -z_E,
// CHOICE 2), then a.density, a.temperature, a.pressure, a.speed_of_sound (SI). No state; cheap
// (one pow or exp), no allocation. Altitudes outside [isa_min_altitude, isa_max_altitude] throw
// std::out_of_range naming the altitude and the valid range.
namespace rotorsim::math {

inline constexpr double g0 = 9.80665;              // standard gravity, m/s^2
inline constexpr double isa_gas_constant = 287.05287;  // R_air, J/(kg K)
inline constexpr double isa_gamma = 1.4;           // ratio of specific heats
inline constexpr double isa_t0 = 288.15;           // sea-level temperature, K
inline constexpr double isa_p0 = 101325.0;         // sea-level pressure, Pa
inline constexpr double isa_lapse_rate = 0.0065;   // troposphere, K/m
inline constexpr double isa_tropopause = 11000.0;  // m
inline constexpr double isa_t11 = 216.65;          // stratosphere temperature, K
inline constexpr double isa_min_altitude = -5000.0;  // ICAO Doc 7488 tables start here, m
inline constexpr double isa_max_altitude = 20000.0;  // top of the isothermal layer, m

struct Atmosphere {
    double temperature;     // K
    double pressure;        // Pa
    double density;         // kg/m^3
    double speed_of_sound;  // m/s
};

// ISA at geopotential altitude h [m]. Throws std::out_of_range outside [-5000, 20000] m.
Atmosphere isa(double altitude);

}  // namespace rotorsim::math
