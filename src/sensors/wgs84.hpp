#pragma once
// WGS-84 geodetic <-> earth-centred earth-fixed (ECEF) <-> local north-east-down (NED) at a
// reference point. Ellipsoid: a = 6378137 m, 1/f = 298.257223563 (NIMA TR8350.2, 3rd ed., 2000,
// table 3.1). Angles in rad, heights above the ellipsoid in m.
#include <array>

namespace rotorsim::sensors::wgs84 {

inline constexpr double kSemiMajorAxis = 6378137.0;            // m
inline constexpr double kFlattening = 1.0 / 298.257223563;     // -
inline constexpr double kEccentricitySquared = kFlattening * (2.0 - kFlattening);

struct Geodetic {
    double latitude = 0.0;   // rad
    double longitude = 0.0;  // rad
    double altitude = 0.0;   // m above the ellipsoid
};

std::array<double, 3> to_ecef(const Geodetic& g);
// Iterative inversion (converges to < 1e-12 rad in a few iterations away from the earth's centre).
Geodetic from_ecef(const std::array<double, 3>& ecef);
// Geodetic position of a point given in the NED frame of `reference` (exact, no flat-earth step).
Geodetic from_ned(const Geodetic& reference, const std::array<double, 3>& ned);

}  // namespace rotorsim::sensors::wgs84
