#include "ship/wave_components.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "math/random.hpp"

namespace rotorsim::ship {

double cos2_spreading_weight(double a, double b) {
    auto g = [](double mu) { return (mu + std::sin(mu) * std::cos(mu)) / std::numbers::pi; };
    return g(b) - g(a);
}

std::vector<WaveComponent> generate_wave_components(const WaveSpectrum& spectrum,
                                                    const WaveDiscretisation& d, std::uint64_t seed) {
    if (d.frequency_count < 1) throw std::invalid_argument("generate_wave_components: frequency_count < 1");
    if (!d.long_crested && d.direction_count < 1)
        throw std::invalid_argument("generate_wave_components: direction_count < 1");
    std::vector<WaveComponent> out;
    const double m0 = spectrum.zeroth_moment();
    if (m0 == 0.0) return out;

    const int n = d.frequency_count;
    const int m_count = d.long_crested ? 1 : d.direction_count;
    std::vector<double> mu(static_cast<std::size_t>(m_count)), weight(static_cast<std::size_t>(m_count));
    if (d.long_crested) {
        mu[0] = 0.0;
        weight[0] = 1.0;
    } else {
        const double half = 0.5 * std::numbers::pi;
        const double width = std::numbers::pi / m_count;
        double sum = 0.0;
        for (int m = 0; m < m_count; ++m) {
            const double a = -half + m * width, b = (m + 1 == m_count) ? half : -half + (m + 1) * width;
            mu[static_cast<std::size_t>(m)] = 0.5 * (a + b);
            weight[static_cast<std::size_t>(m)] = cos2_spreading_weight(a, b);
            sum += weight[static_cast<std::size_t>(m)];
        }
        for (double& w : weight) w /= sum;  // sum is 1 up to rounding; make it 1 to rounding again
    }

    math::Xoshiro256StarStar rng(seed);
    out.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(m_count));
    for (int m = 0; m < m_count; ++m) {
        const double amp = std::sqrt(2.0 * m0 * weight[static_cast<std::size_t>(m)] / n);
        for (int j = 0; j < n; ++j) {
            const double v = rng.uniform();
            const double eps = 2.0 * std::numbers::pi * rng.uniform();
            const double u = (j + v) / n;
            out.push_back({amp, spectrum.frequency_at_energy_fraction(u), mu[static_cast<std::size_t>(m)], eps});
        }
    }
    return out;
}

}  // namespace rotorsim::ship
