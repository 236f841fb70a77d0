#pragma once
// sin and cos of the blades' flap angles, all blades at once (MainRotor::loads(), issue 17).
//
// A flap angle is small (tenths of a radian), so std::sin/std::cos's range reduction and the
// library call are most of their cost. For |beta| <= pi/4 this uses the Cephes (Moshier)
// double-precision kernels directly, with their published coefficients (Cephes Math Library 2.8,
// sin.c: sincof, coscof; quoted peak relative error 2.2e-16 on [-pi/4, pi/4]):
//   sin x = x + x^3 P(x^2),   cos x = 1 - x^2/2 + x^4 Q(x^2).
// Beyond pi/4 (or for NaN/infinity) the blade falls back to std::sin/std::cos. Unit-tested against
// std::sin/std::cos (tests/unit/rotor/flap_sincos_test.cpp).
#include <cmath>
#include <cstddef>
#include <numbers>

namespace rotorsim::rotor {

// sin_out[k], cos_out[k] for x[k], k < n. Straight-line over k (it vectorises), then the fallback.
inline void flap_sincos(const double* x, std::size_t n, double* sin_out, double* cos_out) {
    constexpr double s0 = 1.58962301576546568060E-10, s1 = -2.50507477628578072866E-8,
                     s2 = 2.75573136213857245213E-6, s3 = -1.98412698295895385996E-4,
                     s4 = 8.33333333332211858878E-3, s5 = -1.66666666666666307295E-1;
    constexpr double c0 = -1.13585365213876817300E-11, c1 = 2.08757008419747316778E-9,
                     c2 = -2.75573141792967388112E-7, c3 = 2.48015872888517045348E-5,
                     c4 = -1.38888888888730564116E-3, c5 = 4.16666666666665929218E-2;
    bool all_small = true;
    for (std::size_t k = 0; k < n; ++k) {
        const double v = x[k], z = v * v;
        const double p = ((((s0 * z + s1) * z + s2) * z + s3) * z + s4) * z + s5;
        const double q = ((((c0 * z + c1) * z + c2) * z + c3) * z + c4) * z + c5;
        sin_out[k] = v == 0.0 ? v : v + v * z * p;  // keeps the sign of a zero, as std::sin does
        cos_out[k] = 1.0 - 0.5 * z + z * z * q;
        all_small &= std::fabs(v) <= 0.25 * std::numbers::pi;  // false for NaN too
    }
    if (all_small) return;
    for (std::size_t k = 0; k < n; ++k) {
        if (!(std::fabs(x[k]) <= 0.25 * std::numbers::pi)) {
            sin_out[k] = std::sin(x[k]);
            cos_out[k] = std::cos(x[k]);
        }
    }
}

}  // namespace rotorsim::rotor
