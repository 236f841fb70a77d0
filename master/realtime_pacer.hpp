#pragma once
// Real-time pacing of a run (`rotorsim-master run --realtime [factor]`, issue 12): communication
// step i ends no earlier than its absolute deadline
//     start + (t_{i+1} - t_0) / factor          (monotonic clock, wall seconds)
// so the run never drifts: a late step does not push the later deadlines back, and the run catches
// up as soon as the steps are cheap again. A step whose work ends after its deadline is an overrun
// (counted; the first one is reported at once). The jitter of a step is how late the pacer woke up
// after its deadline (0 for an overrun, which does not sleep); the report gives its median, 99th
// percentile and maximum.
#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rotorsim::master {

struct RealtimeReport {
    std::size_t steps = 0, overruns = 0;
    double worst_overrun = 0;                               // s past the deadline
    double jitter_median = 0, jitter_p99 = 0, jitter_max = 0;  // s, over the steps that slept
    std::string summary(double factor) const;                // one line for the user
};

class RealtimePacer {
public:
    using Clock = std::chrono::steady_clock;
    // The clock and the sleep are injectable for the tests; the defaults are the monotonic clock
    // and an absolute sleep on it (std::this_thread::sleep_until).
    struct Time {
        std::function<Clock::time_point()> now;
        std::function<void(Clock::time_point)> sleep_until;
    };
    // factor: simulated seconds per wall second (> 0); t0: the run's start time.
    RealtimePacer(double factor, double t0, Time time = {});

    // Starts the wall clock (the first step's work begins now).
    void start();
    // After the work of the step that ends at simulated time t_next: waits for its deadline.
    // Returns how far past the deadline the work ended (s, > 0: an overrun), else 0.
    double pace(double t_next);

    std::size_t overruns() const { return overruns_; }
    RealtimeReport report() const;  // sorts the jitter samples: at the end, not per step

private:
    double factor_, t0_;
    Time time_;
    Clock::time_point start_{};
    std::size_t steps_ = 0, overruns_ = 0;
    double worst_overrun_ = 0;
    std::vector<double> jitter_;  // s, one per step that slept
};

}  // namespace rotorsim::master
