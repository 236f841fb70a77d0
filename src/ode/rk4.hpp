#pragma once
// Fixed-step classical Runge-Kutta (4th order): for real-time use and for periodic models where
// a fixed azimuth step matters more than error control. Same right-hand-side type as CVODE.
#include <cmath>
#include <span>
#include <vector>

#include "ode/cvode_integrator.hpp"

namespace rotorsim::ode {

class Rk4Integrator {
public:
    Rk4Integrator(std::size_t size, RightHandSide rhs, double max_step);
    // Integrate x from t0 to exactly t1 in ceil((t1 - t0) / max_step) equal steps.
    // Throws IntegrationError and leaves x unchanged if a state becomes non-finite.
    void integrate(double t0, double t1, std::span<double> x);

private:
    RightHandSide rhs_;
    double max_step_;
    std::vector<double> k1_, k2_, k3_, k4_, tmp_, y_;
};

}  // namespace rotorsim::ode
