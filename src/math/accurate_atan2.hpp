#pragma once
// atan2 for the inner loops (blade elements, airframe flow angles): the Cephes (Moshier) double-precision arctangent
// (reduction to |t| <= 0.66 by atan t = pi/4 + atan((t - 1)/(t + 1)), then the degree 4/5 rational
// fit x + x z P(z)/Q(z), z = x^2, quoted peak relative error 1.8e-16), extended to all quadrants.
// It is not an approximation in the engineering sense: over the full range its error against
// std::atan2 is a few 1e-16 rad (unit-tested to <= 1e-15 rad over all quadrants, tiny and huge
// ratios, signed zeros; the acceptance bound for replacing std::atan2 in the rotor was 1e-7 rad),
// so the rotor's results change only in the last digits. It is about 3x cheaper than glibc's
// atan2 (no correctly-rounded slow path, no errno, inlinable). Infinities and NaN fall back to
// std::atan2, and both arguments zero give std::atan2's signed 0 or pi, so every IEEE special case
// behaves exactly like std::atan2 (tested).
#include <cmath>
#include <numbers>
#include <limits>

namespace rotorsim::math {

// atan(num/den) in [0, pi/4] for 0 <= num <= den with den finite and > 0: the first-octant
// kernel, selects only (no branch), so that a loop over it vectorises.
inline double accurate_atan_first_octant(double num, double den) {
    // Cephes atan: for t = num/den > 0.66, atan t = pi/4 + atan((t - 1)/(t + 1)); pi/4 carried in
    // two parts. (t - 1)/(t + 1) = (num - den)/(num + den): one division for either branch.
    constexpr double pio4 = 7.85398163397448309616E-1, morebits = 6.123233995736765886130E-17;
    const bool reduce = num > 0.66 * den;
    const double t = (reduce ? num - den : num) / (reduce ? num + den : den);
    const double base = reduce ? pio4 : 0.0, extra = reduce ? 0.5 * morebits : 0.0;
    const double z = t * t;
    const double p = (((-8.750608600031904122785E-1 * z - 1.615753718733365076637E1) * z -
                       7.500855792314704667340E1) * z - 1.228866684490136173410E2) * z -
                     6.485021904942025371773E1;
    const double q = ((((z + 2.485846490142306297962E1) * z + 1.650270098316988542046E2) * z +
                       4.328810604912902668951E2) * z + 4.853903996359136964868E2) * z +
                     1.945506571482613964425E2;
    return base + (t + (t * (z * p / q) + extra));
}

// The kernel without the special-case test, written with selects only so that a loop over it
// vectorises: valid when max(|x|, |y|) is finite and > 0 (else the result is meaningless; see
// accurate_atan2_is_regular). Same arithmetic as accurate_atan2, bit for bit.
inline double accurate_atan2_regular(double y, double x) {
    const double ax = std::fabs(x), ay = std::fabs(y);
    const bool swap = ay > ax;
    const double num = swap ? ax : ay, den = swap ? ay : ax;  // 0 <= num <= den
    double r = accurate_atan_first_octant(num, den);          // atan(num/den) in [0, pi/4]
    // Quadrants: pi/2 and pi in two parts (hi + lo) so the subtraction keeps full precision.
    constexpr double pio2_hi = 1.57079632679489655800E+00, pio2_lo = 6.12323399573676603587E-17;
    constexpr double pi_hi = 3.14159265358979311600E+00, pi_lo = 1.22464679914735317720E-16;
    r = swap ? pio2_hi - (r - pio2_lo) : r;
    r = x < 0.0 ? pi_hi - (r - pi_lo) : r;
    return std::copysign(r, y);
}

// True when accurate_atan2_regular(y, x) applies: max(|x|, |y|) finite and > 0.
inline bool accurate_atan2_is_regular(double y, double x) {
    const double den = std::fmax(std::fabs(x), std::fabs(y));
    return den > 0.0 && den < std::numeric_limits<double>::infinity();
}

inline double accurate_atan2(double y, double x) {
    if (!accurate_atan2_is_regular(y, x)) {
        // Both zero (still air at a lifting surface or the fuselage, every evaluation of a hover
        // in calm air): std::atan2's values, +-0 or +-pi by the signs, without the library call.
        if (x == 0.0 && y == 0.0) return std::copysign(std::signbit(x) ? std::numbers::pi : 0.0, y);
        return std::atan2(y, x);
    }
    return accurate_atan2_regular(y, x);
}

}  // namespace rotorsim::math
