#pragma once
// Degree-radian factors for the test files, defined once: files that share a unity batch
// (tests/CMakeLists.txt) cannot each define their own.
#include <numbers>

namespace rotorsim::test {
inline constexpr double kDeg = std::numbers::pi / 180.0;        // one degree in radians: 5 * kDeg
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;  // radians to degrees: a * kDegPerRad
}  // namespace rotorsim::test
