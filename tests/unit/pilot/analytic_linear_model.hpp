#pragma once
// An analytic 9-state system for the SYCOS tests, level trim (C selects u, v, w, psi):
//   u' = -0.02 u + 9 theta1s          w' = -0.8 w - 60 theta0          v' = -0.1 v + 8 theta1c
//   r' = -0.5 r + 4 theta_T           psi' = r
//   q' = -0.4 q - 5 Theta + 3 theta1s + 0.7 theta0      Theta' = q       (s^2 + 0.4 s + 5)
//   p' = -1.0 p - 16 Phi + 5 theta1c - 0.3 theta_T     Phi' = p         (s^2 + s + 16)
// The (q, Theta, p, Phi) block does not feed the outputs, so A_c = five zeros plus its eigenvalues:
// -0.2 +- i sqrt(4.96) and -0.5 +- i sqrt(15.75).
#include "pilot/sycos.hpp"

namespace rotorsim::pilot::test {

inline LinearModelData analytic_linear_model() {
    LinearModelData m;
    m.vehicle = "analytic";
    m.speed = 0;
    auto& A = m.A;
    auto& B = m.B;
    A(0, 0) = -0.02, B(0, 1) = 9;
    A(1, 1) = -0.8, B(1, 0) = -60;
    A(4, 4) = -0.1, B(4, 2) = 8;
    A(7, 7) = -0.5, B(7, 3) = 4;
    A(8, 7) = 1;
    A(2, 2) = -0.4, A(2, 3) = -5, B(2, 1) = 3, B(2, 0) = 0.7;
    A(3, 2) = 1;
    A(5, 5) = -1.0, A(5, 6) = -16, B(5, 2) = 5, B(5, 3) = -0.3;
    A(6, 5) = 1;
    return m;
}

}  // namespace rotorsim::pilot::test
