#include "sensors/wgs84.hpp"

#include <cmath>

namespace rotorsim::sensors::wgs84 {

std::array<double, 3> to_ecef(const Geodetic& g) {
    const double s = std::sin(g.latitude), c = std::cos(g.latitude);
    const double n = kSemiMajorAxis / std::sqrt(1.0 - kEccentricitySquared * s * s);  // prime vertical radius
    return {(n + g.altitude) * c * std::cos(g.longitude), (n + g.altitude) * c * std::sin(g.longitude),
            (n * (1.0 - kEccentricitySquared) + g.altitude) * s};
}

Geodetic from_ecef(const std::array<double, 3>& r) {
    const double p = std::hypot(r[0], r[1]);
    Geodetic g;
    g.longitude = std::atan2(r[1], r[0]);
    // Fixed-point iteration on latitude: tan(lat) = z / (p (1 - e^2 n / (n + h))).
    double lat = std::atan2(r[2], p * (1.0 - kEccentricitySquared));
    double h = 0.0;
    for (int i = 0; i < 20; ++i) {
        const double s = std::sin(lat);
        const double n = kSemiMajorAxis / std::sqrt(1.0 - kEccentricitySquared * s * s);
        // Height from whichever of p and z is better conditioned at this latitude.
        h = std::abs(std::cos(lat)) > 0.5 ? p / std::cos(lat) - n : r[2] / s - n * (1.0 - kEccentricitySquared);
        const double next = std::atan2(r[2], p * (1.0 - kEccentricitySquared * n / (n + h)));
        const bool done = std::abs(next - lat) < 1e-14;
        lat = next;
        if (done) break;
    }
    const double s = std::sin(lat);
    const double n = kSemiMajorAxis / std::sqrt(1.0 - kEccentricitySquared * s * s);
    g.latitude = lat;
    g.altitude = std::abs(std::cos(lat)) > 0.5 ? p / std::cos(lat) - n : r[2] / s - n * (1.0 - kEccentricitySquared);
    return g;
}

Geodetic from_ned(const Geodetic& ref, const std::array<double, 3>& ned) {
    const auto r0 = to_ecef(ref);
    const double sl = std::sin(ref.latitude), cl = std::cos(ref.latitude);
    const double so = std::sin(ref.longitude), co = std::cos(ref.longitude);
    // Columns of the NED -> ECEF rotation: north, east, down unit vectors in ECEF.
    const double n[3] = {-sl * co, -sl * so, cl};
    const double e[3] = {-so, co, 0.0};
    const double d[3] = {-cl * co, -cl * so, -sl};
    std::array<double, 3> r;
    for (int i = 0; i < 3; ++i) r[i] = r0[i] + n[i] * ned[0] + e[i] * ned[1] + d[i] * ned[2];
    return from_ecef(r);
}

}  // namespace rotorsim::sensors::wgs84
