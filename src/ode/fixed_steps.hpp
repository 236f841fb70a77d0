#pragma once
// What the fixed-step integrators (Rk4Integrator, HeunIntegrator) share: how an interval is cut
// into equal steps, and the error when a state stops being finite. The benchmarks use the same
// count to say how many evaluations a communication step costs.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "ode/cvode_integrator.hpp"

namespace rotorsim::ode {

// ceil((t1 - t0) / max_step) equal steps, at least one. The 1e-9 slack keeps h = 0.01 with
// max_step = 0.01/4 at 4 steps despite rounding.
inline long fixed_step_count(double t0, double t1, double max_step) {
    return static_cast<long>(std::max(1.0, std::ceil((t1 - t0) / max_step - 1e-9)));
}

// Throws IntegrationError naming state i if `value` is not finite at time t.
inline void require_finite_state(double value, std::size_t i, double t) {
    if (!std::isfinite(value))
        throw IntegrationError("state " + std::to_string(i) + " became non-finite at t = " + std::to_string(t) + " s");
}

}  // namespace rotorsim::ode
