#include "master/test_signal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorsim::master {

double sweep_phase(double tau, double f0, double f1, double duration, SweepLaw law) {
    constexpr double two_pi = 2 * std::numbers::pi;
    if (law == SweepLaw::Linear || f1 == f0) return two_pi * (f0 * tau + (f1 - f0) * tau * tau / (2 * duration));
    const double ln_r = std::log(f1 / f0);
    // expm1 keeps the phase accurate for small tau (r^(tau/T) - 1 would cancel).
    return two_pi * f0 * duration * std::expm1(ln_r * tau / duration) / ln_r;
}

double TestSignal::value(double t, double tol) const {
    auto reached = [&](double jump) { return t >= jump - tol; };
    if (!reached(start)) return 0;
    const double w = duration;
    switch (shape) {
    case SignalShape::Step: return amplitude;
    case SignalShape::Ramp: return amplitude * std::clamp((t - start) / duration, 0.0, 1.0);
    case SignalShape::Doublet:
        if (!reached(start + w)) return amplitude;
        if (!reached(start + 2 * w)) return -amplitude;
        return 0;
    case SignalShape::M3211:
        if (!reached(start + 3 * w)) return amplitude;
        if (!reached(start + 5 * w)) return -amplitude;
        if (!reached(start + 6 * w)) return amplitude;
        if (!reached(start + 7 * w)) return -amplitude;
        return 0;
    case SignalShape::Sweep: {
        // The end belongs to the sweep; any time after it (beyond tol) does not.
        if (t > start + duration + tol) return 0;
        const double tau = std::clamp(t - start, 0.0, duration);
        return amplitude * std::sin(sweep_phase(tau, f0, f1, duration, law));
    }
    }
    return 0;
}

std::vector<double> TestSignal::jumps() const {
    const double w = duration;
    switch (shape) {
    case SignalShape::Step: return {start};
    case SignalShape::Doublet: return {start, start + w, start + 2 * w};
    case SignalShape::M3211: return {start, start + 3 * w, start + 5 * w, start + 6 * w, start + 7 * w};
    case SignalShape::Ramp:
    case SignalShape::Sweep: return {};
    }
    return {};
}

}  // namespace rotorsim::master
