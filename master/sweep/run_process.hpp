#pragma once
// One run of a sweep as a child process: this executable re-executed as `rotorsim-master run`,
// so a run is exactly what the same command line gives alone (the same code, the same checks, its
// own temporary folder and clean-up), and a crash, hang or failure of one run ends only that
// process. stdout and stderr go to the run's log file.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

namespace rotorsim::master::sweep {

enum class RunStatus { Ok, Failed, Crashed, Timeout, Interrupted, UsageError };
const char* status_name(RunStatus s);  // "ok", "failed", "crashed", "timeout", "interrupted", "usage"

struct RunOutcome {
    RunStatus status = RunStatus::Ok;
    std::string reason;  // why it failed, or the note of a run an FMU ended early; "" otherwise
};

struct RunCommand {
    std::vector<std::string> args;  // after the executable: "run", scenario, options...
    std::string log_path;
    std::optional<double> timeout;  // seconds of wall-clock time
};

// A started child. Polled, not waited for, so one process can supervise many.
class RunProcess {
public:
    explicit RunProcess(const RunCommand& cmd);  // throws std::runtime_error if fork fails
    ~RunProcess();                               // a child still running is killed and reaped
    RunProcess(const RunProcess&) = delete;
    RunProcess& operator=(const RunProcess&) = delete;

    // Whether it has ended (then outcome() is final). Enforces the timeout: SIGTERM at the
    // deadline (the run's own guard stops it and cleans up), SIGKILL 5 s later.
    bool poll();
    // Asks the run to stop (SIGTERM); it is then reported as interrupted.
    void interrupt();
    const RunOutcome& outcome() const { return outcome_; }

private:
    void finish(int wait_status);
    int pid_ = -1;
    RunCommand cmd_;
    double started_ = 0;
    double term_sent_ = -1;
    bool timed_out_ = false, interrupted_ = false, done_ = false;
    RunOutcome outcome_;
};

// The line of a run's log that says why it failed: the last "rotorsim-master: ..." line that is
// not a warning or note (prefix removed), else the last non-empty line; plus the last error an FMU logged, at most 600 characters.
std::string failure_reason(const std::string& log_path);
// The note of a run that an FMU ended early ("rotorsim-master: note: ..."), or "".
std::string run_note(const std::string& log_path);

}  // namespace rotorsim::master::sweep
