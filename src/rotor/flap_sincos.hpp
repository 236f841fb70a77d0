#pragma once
// sin and cos of the blades' flap angles, all blades at once (MainRotor::loads(), issue 17).
//
// A flap angle is small (tenths of a radian), so std::sin/std::cos's range reduction and the
// library call are most of their cost: for |beta| <= pi/4 the Cephes kernels
// (math/cephes_sincos.hpp) directly, beyond (or for NaN/infinity) std::sin/std::cos. Unit-tested
// against std::sin/std::cos (tests/unit/rotor/flap_sincos_test.cpp).
#include <cmath>
#include <cstddef>
#include <numbers>

#include "math/cephes_sincos.hpp"

namespace rotorsim::rotor {

// sin_out[k], cos_out[k] for x[k], k < n. Straight-line over k (it vectorises), then the fallback.
inline void flap_sincos(const double* x, std::size_t n, double* sin_out, double* cos_out) {
    bool all_small = true;
    for (std::size_t k = 0; k < n; ++k) {
        math::sincos_kernel(x[k], sin_out[k], cos_out[k]);
        all_small &= std::fabs(x[k]) <= 0.25 * std::numbers::pi;  // false for NaN too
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
