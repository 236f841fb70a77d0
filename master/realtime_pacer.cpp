#include "master/realtime_pacer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

namespace rotorsim::master {

namespace {
// The q-quantile of the values (nearest rank: the smallest value with at least q of them at or
// below it), 0 for none.
double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size(), std::max<std::size_t>(rank, 1)) - 1];
}
}  // namespace

RealtimePacer::RealtimePacer(double factor, double t0, Time time) : factor_(factor), t0_(t0), time_(std::move(time)) {
    if (!(factor > 0.0) || !std::isfinite(factor))
        throw std::invalid_argument(fmt::format("--realtime {}: the factor must be a positive number", factor));
    if (!time_.now) time_.now = [] { return Clock::now(); };
    if (!time_.sleep_until) time_.sleep_until = [](Clock::time_point t) { std::this_thread::sleep_until(t); };
}

void RealtimePacer::start() { start_ = time_.now(); }

double RealtimePacer::pace(double t_next) {
    ++steps_;
    // The deadline from the start, never from the previous step: no drift.
    const auto deadline =
        start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((t_next - t0_) / factor_));
    const auto done = time_.now();
    if (done > deadline) {
        const double late = std::chrono::duration<double>(done - deadline).count();
        ++overruns_;
        worst_overrun_ = std::max(worst_overrun_, late);
        return late;
    }
    time_.sleep_until(deadline);
    jitter_.push_back(std::max(0.0, std::chrono::duration<double>(time_.now() - deadline).count()));
    return 0.0;
}

RealtimeReport RealtimePacer::report() const {
    RealtimeReport r;
    r.steps = steps_;
    r.overruns = overruns_;
    r.worst_overrun = worst_overrun_;
    r.jitter_median = quantile(jitter_, 0.5);
    r.jitter_p99 = quantile(jitter_, 0.99);
    r.jitter_max = jitter_.empty() ? 0.0 : *std::max_element(jitter_.begin(), jitter_.end());
    return r;
}

std::string RealtimeReport::summary(double factor) const {
    std::string s = fmt::format("realtime x{:g}: {} steps, {} overruns", factor, steps, overruns);
    if (overruns) s += fmt::format(" (worst {:.3f} ms late)", 1e3 * worst_overrun);
    s += fmt::format("; wake-up jitter median {:.3f} ms, 99th percentile {:.3f} ms, max {:.3f} ms", 1e3 * jitter_median,
                     1e3 * jitter_p99, 1e3 * jitter_max);
    return s;
}

}  // namespace rotorsim::master
