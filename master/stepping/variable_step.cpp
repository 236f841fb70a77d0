#include "master/stepping/variable_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotorsim::master::stepping {

double StepControl::error(const std::vector<double>& coarse, const std::vector<double>& fine) const {
    double e = 0;
    for (std::size_t k = 0; k < fine.size(); ++k) {
        double d = std::abs(fine[k] - coarse[k]) / (tolerance * std::max(1.0, std::abs(fine[k])));
        if (std::isnan(d)) return std::numeric_limits<double>::infinity();
        e = std::max(e, d);
    }
    return e;
}

double StepControl::next(double h, double err) const {
    double factor = err > 0 ? 0.9 / std::sqrt(err) : 2.0;
    factor = std::clamp(factor, 0.2, 2.0);
    return std::clamp(h * factor, min_step, max_step);
}

}  // namespace rotorsim::master::stepping
