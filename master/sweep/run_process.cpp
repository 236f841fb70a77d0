#include "master/sweep/run_process.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

namespace rotorsim::master::sweep {

namespace {

double now_seconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

constexpr double kKillGraceSeconds = 5.0;  // after SIGTERM: the run's guard needs at most ~2 s

std::string clip(std::string s) {
    if (s.size() > 600) s = s.substr(0, 597) + "...";
    return s;
}

}  // namespace

const char* status_name(RunStatus s) {
    switch (s) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Failed: return "failed";
    case RunStatus::Crashed: return "crashed";
    case RunStatus::Timeout: return "timeout";
    case RunStatus::Interrupted: return "interrupted";
    case RunStatus::UsageError: return "usage";
    }
    return "?";
}

RunProcess::RunProcess(const RunCommand& cmd) : cmd_(cmd) {
    std::vector<char*> argv;
    static char self[] = "/proc/self/exe";  // this executable, even if its file was replaced meanwhile
    argv.push_back(self);
    for (auto& a : cmd_.args) argv.push_back(a.data());
    argv.push_back(nullptr);
    // Opened before the fork: in the child only async-signal-safe calls are made.
    int log = ::open(cmd_.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0) throw std::runtime_error(fmt::format("{}: cannot create the run's log: {}", cmd_.log_path, std::strerror(errno)));
    int devnull = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    const pid_t parent = getpid();
    pid_t pid = fork();
    if (pid < 0) {
        int e = errno;
        ::close(log);
        if (devnull >= 0) ::close(devnull);
        throw std::runtime_error(std::string("fork: ") + std::strerror(e));
    }
    if (pid == 0) {
        // The run ends with the sweep (SIGTERM: its guard stops it and removes its folder).
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (getppid() != parent) _exit(127);
        if (devnull >= 0) dup2(devnull, STDIN_FILENO);
        dup2(log, STDOUT_FILENO);
        dup2(log, STDERR_FILENO);
        // Signals the sweep ignores or blocks must not be inherited that way by the run.
        sigset_t none;
        sigemptyset(&none);
        sigprocmask(SIG_SETMASK, &none, nullptr);
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        signal(SIGPIPE, SIG_DFL);
        execv(self, argv.data());
        const char msg[] = "rotorsim-master: sweep: cannot execute /proc/self/exe\n";
        (void)!write(STDERR_FILENO, msg, sizeof msg - 1);
        _exit(127);
    }
    ::close(log);
    if (devnull >= 0) ::close(devnull);
    pid_ = pid;
    started_ = now_seconds();
}

RunProcess::~RunProcess() {
    if (!done_ && pid_ > 0) {
        kill(pid_, SIGKILL);
        int st = 0;
        while (waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
        }
    }
}

void RunProcess::interrupt() {
    if (done_ || interrupted_) return;
    interrupted_ = true;
    kill(pid_, SIGTERM);
    term_sent_ = now_seconds();
}

bool RunProcess::poll() {
    if (done_) return true;
    int st = 0;
    pid_t r = waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
        finish(st);
        return true;
    }
    const double t = now_seconds();
    if (cmd_.timeout && !timed_out_ && !interrupted_ && t - started_ > *cmd_.timeout) {
        timed_out_ = true;
        kill(pid_, SIGTERM);
        term_sent_ = t;
    }
    if (term_sent_ >= 0 && t - term_sent_ > kKillGraceSeconds) {
        kill(pid_, SIGKILL);  // only the run itself: its clean-up process still removes its folder
        term_sent_ = t + 1e9;
    }
    return false;
}

void RunProcess::finish(int st) {
    done_ = true;
    if (timed_out_) {
        outcome_ = {RunStatus::Timeout, fmt::format("did not finish within {} s (--timeout); stopped", *cmd_.timeout)};
    } else if (interrupted_) {
        outcome_ = {RunStatus::Interrupted, "the sweep was interrupted"};
    } else if (WIFEXITED(st) && WEXITSTATUS(st) == 0) {
        outcome_ = {RunStatus::Ok, run_note(cmd_.log_path)};
    } else if (WIFEXITED(st) && WEXITSTATUS(st) == 2) {
        outcome_ = {RunStatus::UsageError, failure_reason(cmd_.log_path)};
    } else if (WIFEXITED(st)) {
        outcome_ = {RunStatus::Failed, failure_reason(cmd_.log_path)};
    } else if (WIFSIGNALED(st)) {
        std::string last = failure_reason(cmd_.log_path);
        outcome_ = {RunStatus::Crashed, fmt::format("killed by signal {} ({}){}{}", WTERMSIG(st), strsignal(WTERMSIG(st)),
                                                   last.empty() ? "" : "; last message: ", last)};
    } else {
        outcome_ = {RunStatus::Failed, "ended in an unknown way"};
    }
    outcome_.reason = clip(outcome_.reason);
}

std::string failure_reason(const std::string& log_path) {
    std::ifstream in(log_path);
    std::string line, best, last, fmu_error;
    const std::string prefix = "rotorsim-master: ";
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        last = line;
        if (line.rfind(prefix, 0) == 0) {
            std::string rest = line.substr(prefix.size());
            if (rest.rfind("warning:", 0) == 0 || rest.rfind("note:", 0) == 0) continue;
            best = rest;
        } else if (line[0] == '[' && (line.find("] fmi2Error ") != std::string::npos ||
                                      line.find("] fmi2Fatal ") != std::string::npos)) {
            // The FMU's own words on why (its logger line "[instance] fmi2Error category: message"):
            // the master's line only says which call returned the error.
            fmu_error = line;
        }
    }
    if (best.empty()) return clip(last);
    return clip(fmu_error.empty() ? best : best + "; the FMU logged: " + fmu_error);
}

std::string run_note(const std::string& log_path) {
    std::ifstream in(log_path);
    std::string line, note;
    const std::string prefix = "rotorsim-master: note: ";
    while (std::getline(in, line))
        if (line.rfind(prefix, 0) == 0) note = line.substr(prefix.size());
    return clip(note);
}

}  // namespace rotorsim::master::sweep
