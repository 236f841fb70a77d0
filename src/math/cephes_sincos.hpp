#pragma once
// sin and cos without a library call for the per-evaluation angles of the rotor (issue 17): the
// Cephes (Moshier) double-precision kernels on [-pi/4, pi/4] with their published coefficients
// (Cephes Math Library 2.8, sin.c: sincof, coscof; quoted peak relative error 2.2e-16 there):
//   sin x = x + x^3 P(x^2),   cos x = 1 - x^2/2 + x^4 Q(x^2),
// and, for larger angles, Cephes's three-part pi/4 (DP1, DP2, DP3, doubled: pi/2 in three parts,
// the first with 26 significant bits so that n DP1 is exact) for a Cody-Waite reduction to the
// nearest multiple of pi/2. Unit-tested against std::sin/std::cos
// (tests/unit/math/cephes_sincos_test.cpp).
#include <cmath>

namespace rotorsim::math {

// |x| <= pi/4 (not checked): selects only, so a loop over it vectorises. Keeps the sign of a zero.
inline void sincos_kernel(double x, double& s, double& c) {
    constexpr double s0 = 1.58962301576546568060E-10, s1 = -2.50507477628578072866E-8,
                     s2 = 2.75573136213857245213E-6, s3 = -1.98412698295895385996E-4,
                     s4 = 8.33333333332211858878E-3, s5 = -1.66666666666666307295E-1;
    constexpr double c0 = -1.13585365213876817300E-11, c1 = 2.08757008419747316778E-9,
                     c2 = -2.75573141792967388112E-7, c3 = 2.48015872888517045348E-5,
                     c4 = -1.38888888888730564116E-3, c5 = 4.16666666666665929218E-2;
    const double z = x * x;
    const double p = ((((s0 * z + s1) * z + s2) * z + s3) * z + s4) * z + s5;
    const double q = ((((c0 * z + c1) * z + c2) * z + c3) * z + c4) * z + c5;
    s = x == 0.0 ? x : x + x * z * p;
    c = 1.0 - 0.5 * z + z * z * q;
}

// Any angle: reduced by the nearest multiple of pi/2 for |x| <= 1e6 rad (the reduction stays exact
// to ~1e-25 there; a rotor azimuth reaches 1e6 rad after ten hours), std::sin/std::cos beyond and
// for infinity or NaN.
inline void sincos_reduced(double x, double& s, double& c) {
    if (!(std::fabs(x) <= 1e6)) {
        s = std::sin(x);
        c = std::cos(x);
        return;
    }
    constexpr double two_over_pi = 6.36619772367581343076E-1;
    constexpr double dp1 = 2.0 * 7.85398125648498535156E-1, dp2 = 2.0 * 3.77489470793079817668E-8,
                     dp3 = 2.0 * 2.69515142907905952645E-15;
    const double n = std::nearbyint(x * two_over_pi);
    double sr, cr;
    sincos_kernel(((x - n * dp1) - n * dp2) - n * dp3, sr, cr);
    switch (static_cast<long>(n) & 3) {
        case 0: s = sr, c = cr; break;
        case 1: s = cr, c = -sr; break;
        case 2: s = -sr, c = -cr; break;
        default: s = -cr, c = sr; break;
    }
    if (x == 0.0) s = x;  // sin(-0) = -0
}

}  // namespace rotorsim::math
