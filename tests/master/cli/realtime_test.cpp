// `rotorsim-master run --realtime [factor]` end to end: the run is paced to the wall clock (it can
// never finish early), reports its overruns and jitter, says at once when it cannot keep a step,
// and refuses what it cannot pace. How well a loaded machine keeps time is a benchmark's business,
// not a test's: nothing here bounds the jitter or asks for zero overruns.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "../test_support.hpp"

using namespace master_test;

namespace {

struct PacedRun {
    RunOutput r;
    double wall = 0;  // s
};

PacedRun paced_run(const Sandbox& sb, const std::vector<std::string>& args) {
    const auto t0 = std::chrono::steady_clock::now();
    PacedRun t{run_master(sb, args)};
    t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return t;
}

}  // namespace

TEST(Realtime, ARunTakesAtLeastItsSimulatedTimeAndReportsItsSteps) {
    Sandbox sb;
    auto t = paced_run(sb, {"run", test_fmu("Feedthrough"), "--stop", "0.5", "--step", "0.01", "--realtime",
                            "--no-progress", "-o", "out.csv"});
    ASSERT_EQ(t.r.code, 0) << t.r.err;
    EXPECT_GE(t.wall, 0.5);  // the last step's deadline is 0.5 s after the first step began
    EXPECT_NE(t.r.err.find("realtime x1: 50 steps, "), std::string::npos) << t.r.err;
    EXPECT_NE(t.r.err.find("wake-up jitter median"), std::string::npos) << t.r.err;
    EXPECT_EQ(csv_rows(read_text(sb.cwd + "/out.csv")).size(), 52u);  // header + t = 0 ... 0.5
}

TEST(Realtime, TheFactorRunsFasterThanTheWallClock) {
    Sandbox sb;
    auto t = paced_run(sb, {"run", test_fmu("Feedthrough"), "--stop", "1", "--step", "0.01", "--realtime", "4",
                            "--no-progress", "-o", "out.csv"});
    ASSERT_EQ(t.r.code, 0) << t.r.err;
    EXPECT_GE(t.wall, 0.25);
    EXPECT_NE(t.r.err.find("realtime x4: 100 steps, "), std::string::npos) << t.r.err;
}

TEST(Realtime, AStepItCannotKeepIsReportedAtOnceAndEveryOverrunCounted) {
    Sandbox sb;
    // 1e9 simulated seconds per wall second: 10 ps of wall clock for a 0.01 s step.
    auto t = paced_run(sb, {"run", test_fmu("Feedthrough"), "--stop", "0.2", "--step", "0.01", "--realtime", "1e9",
                            "--no-progress", "-o", "out.csv"});
    ASSERT_EQ(t.r.code, 0) << t.r.err;
    const auto warning = t.r.err.find("warning: ");
    ASSERT_NE(warning, std::string::npos) << t.r.err;
    EXPECT_NE(t.r.err.find("the step to t=0.01 ended ", warning), std::string::npos) << t.r.err;  // the first step
    EXPECT_EQ(t.r.err.find("warning: ", warning + 1), std::string::npos) << "one warning, then counted: " << t.r.err;
    EXPECT_NE(t.r.err.find("20 steps, 20 overruns"), std::string::npos) << t.r.err;
    EXPECT_EQ(csv_rows(read_text(sb.cwd + "/out.csv")).size(), 22u);  // every row written all the same
}

TEST(Realtime, RefusesABadFactorAndAVariableStep) {
    Sandbox sb;
    for (const char* bad : {"0", "-2", "fast", "1e400"}) {
        auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--realtime", bad, "--stop", "0.1"});
        EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("--realtime"), std::string::npos) << r.err;
    }
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--realtime", "--variable-step", "--stop", "0.1"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("not with --variable-step"), std::string::npos) << r.err;
}
