#pragma once
// First-order Gauss-Markov process e' = -e/T + w, stationary standard deviation sigma, sampled
// every h with the exact discretisation
//   e_{k+1} = exp(-h/T) e_k + sigma sqrt(1 - exp(-2h/T)) n_k,   n_k ~ N(0, 1),
// so variance sigma^2 and autocorrelation exp(-|tau|/T) hold for any h (Brown & Hwang,
// Introduction to Random Signals and Applied Kalman Filtering, 2nd ed., 1992, sec. 2.14 and 5.2).
#include <cmath>

#include "math/random.hpp"

namespace rotorsim::sensors {

struct GaussMarkov {
    double sigma = 0.0;  // stationary standard deviation
    double tau = 1.0;    // correlation time T, s

    // A stationary draw (the random initial condition).
    double initial(math::Xoshiro256StarStar& rng) const { return sigma * rng.normal(); }
    double next(double e, double h, math::Xoshiro256StarStar& rng) const {
        const double phi = std::exp(-h / tau);
        return phi * e + sigma * std::sqrt(1.0 - phi * phi) * rng.normal();
    }
};

}  // namespace rotorsim::sensors
