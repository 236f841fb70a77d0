#include "ode/heun.hpp"

#include <algorithm>

#include "ode/fixed_steps.hpp"

namespace rotorsim::ode {

HeunIntegrator::HeunIntegrator(std::size_t size, RightHandSide rhs, double max_step)
    : rhs_(std::move(rhs)), max_step_(max_step), k1_(size), k2_(size), tmp_(size), y_(size) {
    if (!(max_step > 0)) throw IntegrationError("Heun step must be positive");
}

void HeunIntegrator::integrate(double t0, double t1, std::span<double> x) {
    if (x.size() != y_.size()) throw IntegrationError("state vector has the wrong size");
    if (!(t1 > t0)) throw IntegrationError("integration interval is empty or reversed");
    const long steps = fixed_step_count(t0, t1, max_step_);
    const double h = (t1 - t0) / static_cast<double>(steps);
    const std::size_t n = y_.size();
    std::copy(x.begin(), x.end(), y_.begin());
    for (long s = 0; s < steps; ++s) {
        const double t = t0 + static_cast<double>(s) * h;
        rhs_(t, y_, k1_);
        for (std::size_t i = 0; i < n; ++i) tmp_[i] = y_[i] + h * k1_[i];
        rhs_(t + h, tmp_, k2_);
        for (std::size_t i = 0; i < n; ++i) {
            y_[i] += 0.5 * h * (k1_[i] + k2_[i]);
            require_finite_state(y_[i], i, t + h);
        }
    }
    std::copy(y_.begin(), y_.end(), x.begin());
}

}  // namespace rotorsim::ode
