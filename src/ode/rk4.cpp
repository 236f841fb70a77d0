#include "ode/rk4.hpp"

#include <algorithm>

#include "ode/fixed_steps.hpp"

namespace rotorsim::ode {

Rk4Integrator::Rk4Integrator(std::size_t size, RightHandSide rhs, double max_step)
    : rhs_(std::move(rhs)), max_step_(max_step), k1_(size), k2_(size), k3_(size), k4_(size), tmp_(size), y_(size) {
    if (!(max_step > 0)) throw IntegrationError("RK4 step must be positive");
}

void Rk4Integrator::integrate(double t0, double t1, std::span<double> x) {
    if (x.size() != y_.size()) throw IntegrationError("state vector has the wrong size");
    if (!(t1 > t0)) throw IntegrationError("integration interval is empty or reversed");
    const long steps = fixed_step_count(t0, t1, max_step_);
    const double h = (t1 - t0) / static_cast<double>(steps);
    const std::size_t n = y_.size();
    std::copy(x.begin(), x.end(), y_.begin());
    for (long s = 0; s < steps; ++s) {
        const double t = t0 + static_cast<double>(s) * h;
        rhs_(t, y_, k1_);
        for (std::size_t i = 0; i < n; ++i) tmp_[i] = y_[i] + 0.5 * h * k1_[i];
        rhs_(t + 0.5 * h, tmp_, k2_);
        for (std::size_t i = 0; i < n; ++i) tmp_[i] = y_[i] + 0.5 * h * k2_[i];
        rhs_(t + 0.5 * h, tmp_, k3_);
        for (std::size_t i = 0; i < n; ++i) tmp_[i] = y_[i] + h * k3_[i];
        rhs_(t + h, tmp_, k4_);
        for (std::size_t i = 0; i < n; ++i) {
            y_[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
            require_finite_state(y_[i], i, t + h);
        }
    }
    std::copy(y_.begin(), y_.end(), x.begin());
}

}  // namespace rotorsim::ode
