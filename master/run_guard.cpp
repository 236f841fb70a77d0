#include "master/run_guard.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "master/fmu_loader.hpp"
#include "master/posix_io.hpp"
#include "master/temp_dir.hpp"

namespace rotorsim::master {
namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_wake_fd{-1};  // the watchdog's pipe, for the signal handler

extern "C" void on_stop_signal(int sig) {
    g_interrupted.store(true);
    int fd = g_wake_fd.load();
    if (fd >= 0) {
        unsigned char b = static_cast<unsigned char>(sig);
        int saved = errno;  // a handler must leave errno as it found it
        [[maybe_unused]] ssize_t n = ::write(fd, &b, 1);
        errno = saved;
    }
}

// The janitor: waits until every copy of the pipe's write end is gone (the master ended, however),
// then removes the run's folder. It holds nothing else of the master's: no stdout or stderr (so
// whoever reads the master's output sees its end when the master ends), and it ignores the
// terminal's and the CI's stop signals, which are meant for the master.
[[noreturn]] void janitor_main(int read_fd, const std::string& dir) {
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) std::signal(sig, SIG_IGN);
    prctl(PR_SET_NAME, "rotorsim-janitor", 0, 0, 0);
    int null_fd = ::open("/dev/null", O_RDWR);
    if (null_fd >= 0)
        for (int fd = 0; fd <= 2; ++fd) dup2(null_fd, fd);
    if (read_fd != 3) {
        dup2(read_fd, 3);
        read_fd = 3;
    }
    close_range(4, ~0U, 0);
    char b;
    for (;;) {
        ssize_t r = ::read(read_fd, &b, 1);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
    }
    remove_tree(dir);
    _exit(0);
}

std::string signal_name(int sig) {
    if (sig == SIGINT) return "SIGINT";
    if (sig == SIGTERM) return "SIGTERM";
    return fmt::format("signal {}", sig);
}

}  // namespace

std::string CallWatch::describe() const {
    if ((seq() & 1) == 0) return "";
    const Fmu* fmu = fmu_.load(std::memory_order_relaxed);
    const std::string* instance = instance_.load(std::memory_order_relaxed);
    const char* call = call_.load(std::memory_order_relaxed);
    std::string what = call ? call : "an FMU call";
    if (what == "fmi2DoStep")
        what = fmt::format("fmi2DoStep(t={}, h={})", t_.load(std::memory_order_relaxed),
                           h_.load(std::memory_order_relaxed));
    else
        what = fmt::format("{} (t={})", what, t_.load(std::memory_order_relaxed));
    // The FMU and the instance name are not changed while a call is made: safe to read here.
    if (!fmu || !instance) return what;
    return fmt::format("{}: instance \"{}\": {}", fmu->display(), *instance, what);
}

RunGuard::RunGuard(const std::string& temp_dir, const std::string& file, std::optional<double> call_timeout)
    : temp_dir_(temp_dir), file_(file), call_timeout_(call_timeout) {
    int jp[2];
    if (pipe2(jp, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    pid_t pid = fork();
    if (pid < 0) {
        ::close(jp[0]);
        ::close(jp[1]);
        throw std::runtime_error(std::string("cannot start the clean-up process: ") + std::strerror(errno));
    }
    if (pid == 0) {
        ::close(jp[1]);
        janitor_main(jp[0], temp_dir_);
    }
    ::close(jp[0]);
    janitor_pid_ = pid;
    janitor_fd_ = jp[1];

    if (pipe2(wake_fd_, O_CLOEXEC | O_NONBLOCK) != 0)
        throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    g_interrupted.store(false);
    g_wake_fd.store(wake_fd_[1]);
    struct sigaction sa{};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    thread_ = std::thread([this] { watchdog(); });
}

RunGuard::~RunGuard() {
    finished_.store(true);
    struct sigaction sa{};
    sa.sa_handler = SIG_DFL;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    g_wake_fd.store(-1);
    unsigned char quit = 0;
    [[maybe_unused]] ssize_t n = ::write(wake_fd_[1], &quit, 1);
    if (thread_.joinable()) thread_.join();
    ::close(wake_fd_[0]);
    ::close(wake_fd_[1]);
    // The janitor sees EOF, removes what is left of the folder and exits; reap it.
    ::close(janitor_fd_);
    int status = 0;
    while (waitpid(janitor_pid_, &status, 0) < 0 && errno == EINTR) {
    }
}

const std::atomic<bool>& RunGuard::interrupted() const { return g_interrupted; }

void RunGuard::end_process(const std::string& why, int code) {
    const std::string line = "rotorsim-master: " + why + "\n";
    write_all(STDERR_FILENO, line.data(), line.size());
    // The result rows are on disk already (one write() per row); the folder goes now rather than
    // waiting for the janitor, so that the caller finds it gone when we are.
    remove_tree(temp_dir_);
    _exit(code);
}

void RunGuard::watchdog() {
    using clock = std::chrono::steady_clock;
    std::optional<clock::time_point> signalled;
    int signal_number = 0;
    std::uint64_t seen_seq = 0;
    clock::time_point seen_since = clock::now();
    for (;;) {
        int timeout_ms = -1;
        if (call_timeout_) timeout_ms = std::clamp(static_cast<int>(*call_timeout_ * 250.0), 10, 250);
        if (signalled) timeout_ms = timeout_ms < 0 ? 100 : std::min(timeout_ms, 100);
        pollfd p{wake_fd_[0], POLLIN, 0};
        int r = poll(&p, 1, timeout_ms);
        if (r > 0 && (p.revents & POLLIN)) {
            unsigned char b = 0;
            while (::read(wake_fd_[0], &b, 1) == 1) {
                if (b == 0) return;  // the destructor: the run is over
                if (finished_.load()) continue;
                if (signalled) {
                    std::string inside = watch_.describe();
                    end_process(fmt::format("{}: interrupted twice by {}{}; ended at once", file_, signal_name(b),
                                            inside.empty() ? "" : " inside " + inside),
                                128 + b);
                }
                signalled = clock::now();
                signal_number = b;
            }
        }
        const auto now = clock::now();
        if (finished_.load()) continue;
        if (signalled && now - *signalled > std::chrono::duration<double>(kInterruptGraceSeconds)) {
            std::string inside = watch_.describe();
            end_process(fmt::format("{}: interrupted by {}{}, which did not stop within {} s; ended there", file_,
                                    signal_name(signal_number), inside.empty() ? "" : " inside " + inside,
                                    kInterruptGraceSeconds),
                        128 + signal_number);
        }
        if (call_timeout_) {
            std::uint64_t seq = watch_.seq();
            if ((seq & 1) == 0 || seq != seen_seq) {
                seen_seq = seq;
                seen_since = now;
            } else if (now - seen_since > std::chrono::duration<double>(*call_timeout_)) {
                end_process(fmt::format("{}: did not return within {} s (--step-timeout); the master ends here, "
                                        "since a call cannot be abandoned in-process (--isolate can)",
                                        watch_.describe(), *call_timeout_),
                            1);
            }
        }
    }
}

}  // namespace rotorsim::master
