#include "math/atmosphere.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorsim::math {

namespace {
// Troposphere pressure exponent g0/(R L) = 5.255877 (spec §3).
constexpr double kExponent = g0 / (isa_gas_constant * isa_lapse_rate);
}  // namespace

Atmosphere isa(double h) {
    if (!(h >= isa_min_altitude && h <= isa_max_altitude)) {  // also rejects NaN
        throw std::out_of_range("ISA atmosphere: altitude " + std::to_string(h) +
                                " m is outside the modelled range [-5000, 20000] m "
                                "(troposphere and lower stratosphere)");
    }
    Atmosphere a{};
    if (h <= isa_tropopause) {
        a.temperature = isa_t0 - isa_lapse_rate * h;
        a.pressure = isa_p0 * std::pow(a.temperature / isa_t0, kExponent);
    } else {
        static const double p11 = isa_p0 * std::pow(isa_t11 / isa_t0, kExponent);
        a.temperature = isa_t11;
        a.pressure = p11 * std::exp(-g0 * (h - isa_tropopause) / (isa_gas_constant * isa_t11));
    }
    a.density = a.pressure / (isa_gas_constant * a.temperature);
    a.speed_of_sound = std::sqrt(isa_gamma * isa_gas_constant * a.temperature);
    return a;
}

}  // namespace rotorsim::math
