#pragma once
// Fixed-step Heun's method (explicit trapezoid, 2nd order, two evaluations per step): the cheaper
// alternative to Rk4Integrator studied in issue 17 (tests/bench/bench_integration_accuracy.cpp
// measures what it costs in accuracy on the Puma). Never a vehicle's default.
#include <span>
#include <vector>

#include "ode/cvode_integrator.hpp"

namespace rotorsim::ode {

class HeunIntegrator {
public:
    HeunIntegrator(std::size_t size, RightHandSide rhs, double max_step);
    // Integrate x from t0 to exactly t1 in ceil((t1 - t0) / max_step) equal steps (as RK4).
    // Throws IntegrationError and leaves x unchanged if a state becomes non-finite.
    void integrate(double t0, double t1, std::span<double> x);

private:
    RightHandSide rhs_;
    double max_step_;
    std::vector<double> k1_, k2_, tmp_, y_;
};

}  // namespace rotorsim::ode
