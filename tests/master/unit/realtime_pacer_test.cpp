// The real-time pacer of `run --realtime` (master/realtime_pacer.hpp) on a simulated clock: every
// deadline is counted from the start (a late step does not move the later ones), overruns are
// counted, and the jitter statistics are those of the wake-ups.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "master/realtime_pacer.hpp"

using rotorsim::master::RealtimePacer;

namespace {

using Clock = RealtimePacer::Clock;
using std::chrono::microseconds;

// A clock that only moves when told: work() advances it, a sleep jumps to the deadline plus the
// next of the given wake-up delays.
struct FakeTime {
    Clock::time_point now{};
    std::vector<microseconds> wake_delays;  // used in turn, then 0
    std::size_t sleeps = 0;
    void work(microseconds d) { now += d; }
    RealtimePacer::Time time() {
        return {[this] { return now; },
                [this](Clock::time_point t) {
                    const microseconds d = sleeps < wake_delays.size() ? wake_delays[sleeps] : microseconds(0);
                    ++sleeps;
                    if (t > now) now = t;
                    now += d;
                }};
    }
};

double ms_since(const FakeTime& f, Clock::time_point t0) { return std::chrono::duration<double, std::milli>(f.now - t0).count(); }

}  // namespace

TEST(RealtimePacer, EachStepEndsAtItsAbsoluteDeadlineAndALateStepDoesNotMoveTheLaterOnes) {
    FakeTime f;
    RealtimePacer pacer(1.0, 0.0, f.time());
    const Clock::time_point t0 = f.now;
    pacer.start();
    // 10 ms steps with 2 ms of work, except step 5 with 25 ms: it and the next end late, the one
    // after that is back on its deadline, and the run ends exactly at 100 ms.
    for (int i = 1; i <= 10; ++i) {
        f.work(microseconds(i == 5 ? 25000 : 2000));
        const double late = pacer.pace(0.01 * i);
        if (i == 5) {
            EXPECT_NEAR(late, 0.015, 1e-9);  // ended at 40 + 25 = 65 ms, deadline 50
        } else if (i == 6) {
            EXPECT_NEAR(late, 0.007, 1e-9);  // 67 ms, deadline 60
        } else {
            EXPECT_EQ(late, 0.0) << "step " << i;
            EXPECT_NEAR(ms_since(f, t0), 10.0 * i, 1e-6) << "step " << i;  // woke at its deadline
        }
    }
    EXPECT_NEAR(ms_since(f, t0), 100.0, 1e-6);
    const auto r = pacer.report();
    EXPECT_EQ(r.steps, 10u);
    EXPECT_EQ(r.overruns, 2u);
    EXPECT_NEAR(r.worst_overrun, 0.015, 1e-9);
}

TEST(RealtimePacer, TheFactorIsSimulatedSecondsPerWallSecondFromTheRunsStartTime) {
    FakeTime f;
    RealtimePacer pacer(4.0, 100.0, f.time());  // a run that starts at t = 100 s
    const Clock::time_point t0 = f.now;
    pacer.start();
    for (int i = 1; i <= 8; ++i) pacer.pace(100.0 + 0.5 * i);  // 4 simulated seconds
    EXPECT_NEAR(ms_since(f, t0), 1000.0, 1e-6);
    EXPECT_EQ(pacer.report().overruns, 0u);
}

TEST(RealtimePacer, JitterIsHowLateEachWakeUpCameWithItsMedianNinetyNinthPercentileAndMaximum) {
    FakeTime f;
    // 100 steps: wake-ups 1 us late except ten at 50 us and one at 400 us.
    for (int i = 0; i < 100; ++i) f.wake_delays.push_back(microseconds(i == 42 ? 400 : i % 10 == 3 ? 50 : 1));
    RealtimePacer pacer(1.0, 0.0, f.time());
    pacer.start();
    for (int i = 1; i <= 100; ++i) {
        f.work(microseconds(100));
        ASSERT_EQ(pacer.pace(0.001 * i), 0.0) << "step " << i;  // 1 ms steps, 0.1 ms of work + the delay
    }
    const auto r = pacer.report();
    EXPECT_EQ(r.overruns, 0u);
    EXPECT_NEAR(r.jitter_median, 1e-6, 1e-12);
    EXPECT_NEAR(r.jitter_p99, 50e-6, 1e-12);  // nearest rank: the 99th of the 100 sorted delays
    EXPECT_NEAR(r.jitter_max, 400e-6, 1e-12);
    EXPECT_NE(r.summary(1.0).find("100 steps, 0 overruns"), std::string::npos) << r.summary(1.0);
}

TEST(RealtimePacer, RefusesAFactorThatIsNotAPositiveNumber) {
    for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")})
        EXPECT_THROW(RealtimePacer(bad, 0.0), std::invalid_argument) << bad;
}
