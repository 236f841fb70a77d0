#pragma once
// What makes a run end cleanly however it ends. Three pieces, one per way a run can die:
//  - a janitor process, forked before any FMU is loaded, that removes the run's temporary folder
//    when the master is gone, whatever ended it (a crash inside an FMU, SIGKILL, an abort): it
//    waits for the end of a pipe only the master holds, which the kernel closes on any death;
//  - SIGINT/SIGTERM: the first one asks the run to stop between two steps; if the master is stuck
//    inside an FMU call and has not stopped 2 s later (or at a second signal), it is ended there,
//    with a line saying inside which call, and the temporary folder removed;
//  - an in-process call timeout (--step-timeout without --isolate): a call into an FMU that has
//    not returned in time cannot be abandoned in-process, so the master ends with a line naming
//    the FMU, the instance, the call and the time.
// Result rows are written with one write() each (CsvWriter), so whatever ends the process, every
// completed row is on disk and no row is cut in half.
#include <atomic>
#include <optional>
#include <string>
#include <thread>

namespace rotorsim::master {

class Fmu;

// The FMU call the main thread is inside, for the watchdog. Written by the main thread around
// each call (relaxed atomics: two stores per call), read by the watchdog thread.
class CallWatch {
public:
    // `fmu` and `instance` must outlive the call (the Scenario's FMUs and component names do).
    void enter(const Fmu* fmu, const std::string* instance, const char* call, double t, double h) {
        fmu_.store(fmu, std::memory_order_relaxed);
        instance_.store(instance, std::memory_order_relaxed);
        call_.store(call, std::memory_order_relaxed);
        t_.store(t, std::memory_order_relaxed);
        h_.store(h, std::memory_order_relaxed);
        seq_.fetch_add(1, std::memory_order_release);  // odd: inside a call
    }
    void leave() { seq_.fetch_add(1, std::memory_order_release); }  // even: between calls

    std::uint64_t seq() const { return seq_.load(std::memory_order_acquire); }
    // "fmu.fmu: instance \"A\": fmi2DoStep(t=1, h=0.1)", or "" between calls.
    std::string describe() const;

private:
    std::atomic<std::uint64_t> seq_{0};
    std::atomic<const Fmu*> fmu_{nullptr};
    std::atomic<const std::string*> instance_{nullptr};
    std::atomic<const char*> call_{nullptr};
    std::atomic<double> t_{0}, h_{0};
};

// Enters the watched call on construction and leaves it on destruction (also by an exception).
class WatchedCall {
public:
    WatchedCall(CallWatch* w, const Fmu* fmu, const std::string* instance, const char* call, double t = 0,
                double h = 0)
        : w_(w) {
        if (w_) w_->enter(fmu, instance, call, t, h);
    }
    ~WatchedCall() {
        if (w_) w_->leave();
    }
    WatchedCall(const WatchedCall&) = delete;
    WatchedCall& operator=(const WatchedCall&) = delete;

private:
    CallWatch* w_;
};

class RunGuard {
public:
    // `temp_dir`: the run's folder, removed by the janitor if the master dies. `file` names the
    // run in messages. `call_timeout`: seconds an in-process FMU call may take (nullopt: no limit).
    // Construct it before any FMU is loaded and before any other thread exists (it forks).
    RunGuard(const std::string& temp_dir, const std::string& file, std::optional<double> call_timeout);
    ~RunGuard();  // stops the watchdog and lets the janitor go (the TempDir removes the folder)
    RunGuard(const RunGuard&) = delete;
    RunGuard& operator=(const RunGuard&) = delete;

    // Set by SIGINT/SIGTERM: the run stops at the next step boundary.
    const std::atomic<bool>& interrupted() const;
    // The watch the main thread updates around FMU calls (so that a signal or a timeout can say
    // inside which call the master was).
    CallWatch* call_watch() { return &watch_; }
    // The run is over: a signal from now on no longer needs to end a stuck call.
    void finished() { finished_.store(true); }

private:
    void watchdog();
    [[noreturn]] void end_process(const std::string& why, int code);

    std::string temp_dir_, file_;
    std::optional<double> call_timeout_;
    CallWatch watch_;
    std::atomic<bool> finished_{false};
    int janitor_pid_ = -1;
    int janitor_fd_ = -1;  // write end: the janitor's read end sees EOF when we are gone
    int wake_fd_[2] = {-1, -1};  // the signal handler and the destructor wake the watchdog
    std::thread thread_;
};

// Seconds a stuck call gets after SIGINT/SIGTERM before the process is ended.
inline constexpr double kInterruptGraceSeconds = 2.0;

}  // namespace rotorsim::master
