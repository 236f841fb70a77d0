#include "master/worker_calls.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "master/fmu_instance.hpp"
#include "master/fmu_worker.hpp"

extern char** environ;

namespace rotorsim::master {

using namespace worker_protocol;
using Clock = std::chrono::steady_clock;

namespace {

bool ok(fmi2Status s) { return s == fmi2OK || s == fmi2Warning; }

const char* op_name(Op op) {
    switch (op) {
    case Op::Load: return "load";
    case Op::Instantiate: return "fmi2Instantiate";
    case Op::SetDebugLogging: return "fmi2SetDebugLogging";
    case Op::SetupExperiment: return "fmi2SetupExperiment";
    case Op::EnterInitializationMode: return "fmi2EnterInitializationMode";
    case Op::ExitInitializationMode: return "fmi2ExitInitializationMode";
    case Op::DoStep: return "fmi2DoStep";
    case Op::Terminate: return "fmi2Terminate";
    case Op::FreeInstance: return "fmi2FreeInstance";
    case Op::GetBooleanStatus: return "fmi2GetBooleanStatus";
    case Op::GetRealStatus: return "fmi2GetRealStatus";
    case Op::GetReal: return "fmi2GetReal";
    case Op::GetInteger: return "fmi2GetInteger";
    case Op::GetBoolean: return "fmi2GetBoolean";
    case Op::GetString: return "fmi2GetString";
    case Op::SetReal: return "fmi2SetReal";
    case Op::SetInteger: return "fmi2SetInteger";
    case Op::SetBoolean: return "fmi2SetBoolean";
    case Op::SetString: return "fmi2SetString";
    case Op::GetFMUstate: return "fmi2GetFMUstate";
    case Op::SetFMUstate: return "fmi2SetFMUstate";
    case Op::FreeFMUstate: return "fmi2FreeFMUstate";
    }
    return "unknown call";
}

std::string wait_status_words(int st) {
    if (WIFSIGNALED(st)) return fmt::format("killed by signal {}: {}", WTERMSIG(st), strsignal(WTERMSIG(st)));
    if (WIFEXITED(st)) return fmt::format("exited with status {}", WEXITSTATUS(st));
    return fmt::format("wait status {}", st);
}

}  // namespace

WorkerCalls::WorkerCalls(const Fmu& fmu, const std::string& instance, const WorkerOptions& opt)
    : display_(fmu.display()), instance_(instance), entry_(fmu.library_entry()), opt_(opt) {
    auto cannot = [&](const char* what, int err) {
        return SimulationError(
            fmt::format("{}: instance \"{}\": cannot {}: {}", display_, instance_, what, std::strerror(err)));
    };
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) throw cannot("create the worker's socket", errno);
    // The worker finds its end at kWorkerFd; dup2 onto the same number would keep CLOEXEC set.
    if (sv[1] == kWorkerFd) {
        int d = fcntl(sv[1], F_DUPFD_CLOEXEC, kWorkerFd + 1);
        close(sv[1]);
        sv[1] = d;
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, sv[1], kWorkerFd);
    // FMU output on stdout goes to stderr: stdout may be the result CSV, and a worker must
    // never hold the master's stdout (a reader waits for EOF on it).
    posix_spawn_file_actions_adddup2(&fa, STDERR_FILENO, STDOUT_FILENO);
    // Nothing else of the master's (its output file, other workers' sockets) leaks in.
    posix_spawn_file_actions_addclosefrom_np(&fa, kWorkerFd + 1);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);

    std::string exe = "/proc/self/exe";  // this executable, even if its file was replaced meanwhile
    std::string a0 = "rotorsim-master", a1 = kWorkerSubcommand, a2 = std::to_string(getpid()), a3 = instance_;
    char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
    int rc = posix_spawn(&pid_, exe.c_str(), &fa, &attr, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
    close(sv[1]);
    if (rc != 0) {
        close(sv[0]);
        pid_ = -1;
        throw cannot("start the worker process", rc);
    }
    fd_ = sv[0];
    fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);  // waits go through poll, with the timeout

    try {
        Writer& w = request(Op::Load);
        w.put_string(fmu.library_path());
        w.put_string(display_);
        w.put_string(entry_);
        Call call{Op::Load};
        Reader r = exchange(call);
        std::string message;
        std::int32_t st = 0;
        try {
            st = r.get<std::int32_t>();
            message = r.get_string();
        } catch (const ProtocolError& e) {
            kill_worker();
            fail(call, std::string("garbled reply from the worker process: ") + e.what());
        }
        if (st != 0) throw InputError(message);  // the loader's own message, as in-process
    } catch (...) {
        if (pid_ > 0) {
            close(fd_);
            fd_ = -1;
            reap(std::chrono::milliseconds(1000));
        }
        throw;
    }
}

WorkerCalls::~WorkerCalls() {
    if (pid_ <= 0) return;
    // EOF tells the worker to unload the library and exit; one that does not within 5 s (stuck
    // in the FMU's destructors) is killed. Not --step-timeout: a normal exit under the leak
    // checker of a sanitizer build can take longer than a short timeout.
    int st = reap(std::chrono::milliseconds(5000));
    if (st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) != 0)
        std::fprintf(stderr, "rotorsim-master: warning: %s: instance \"%s\": the worker process did not end cleanly "
                             "after the run (%s)\n",
                     display_.c_str(), instance_.c_str(),
                     st == -1 ? "killed after the grace period" : wait_status_words(st).c_str());
}

Writer& WorkerCalls::request(Op op) {
    out_.begin();
    out_.put<std::uint8_t>(static_cast<std::uint8_t>(op));
    return out_;
}

std::string WorkerCalls::describe(const Call& call) const {
    switch (call.op) {
    case Op::Load: return "loading " + entry_;
    case Op::Instantiate: return "fmi2Instantiate";
    case Op::DoStep: return fmt::format("fmi2DoStep(t={}, h={})", call.t, call.h);
    case Op::SetupExperiment: return fmt::format("fmi2SetupExperiment(startTime={})", call.t);
    case Op::GetReal:
    case Op::GetInteger:
    case Op::GetBoolean:
    case Op::GetString:
    case Op::SetReal:
    case Op::SetInteger:
    case Op::SetBoolean:
    case Op::SetString: return fmt::format("{}({} values) at t={}", op_name(call.op), call.n, time_);
    default: return fmt::format("{} at t={}", op_name(call.op), time_);
    }
}

void WorkerCalls::fail(const Call& call, const std::string& what) {
    throw SimulationError(fmt::format("{}: instance \"{}\": {}: {}", display_, instance_, describe(call), what));
}

void WorkerCalls::kill_worker() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    int st = 0;
    while (waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
}

int WorkerCalls::reap(std::chrono::milliseconds grace) {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    const auto deadline = Clock::now() + grace;
    auto nap = std::chrono::microseconds(50);
    for (;;) {
        int st = 0;
        pid_t r = waitpid(pid_, &st, WNOHANG);
        if (r == pid_) {
            pid_ = -1;
            return st;
        }
        if (r < 0 && errno != EINTR) {  // not our child any more: nothing to wait for
            pid_ = -1;
            return -1;
        }
        if (Clock::now() >= deadline) break;
        std::this_thread::sleep_for(nap);
        nap = std::min(nap * 2, std::chrono::microseconds(20000));
    }
    kill_worker();
    return -1;
}

void WorkerCalls::worker_lost(const Call& call) {
    // EOF on the socket: the worker is exiting (its files close before it becomes a zombie), so
    // the wait is short; one that closed the socket but lives on is killed after a second.
    int st = reap(std::chrono::milliseconds(1000));
    fail(call, st == -1 ? "the worker process closed its connection (killed it)"
                        : "the worker process died (" + wait_status_words(st) + ")");
}

Reader WorkerCalls::exchange(const Call& call) {
    if (pid_ <= 0) fail(call, "the worker process has already ended");
    out_.finish();
    const bool timed = opt_.call_timeout.has_value();
    const auto deadline =
        timed ? Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*opt_.call_timeout))
              : Clock::time_point::max();
    // Blocks until `events` on the socket, the deadline (kill, throw) or an interrupt (kill, throw).
    auto wait_for = [&](short events) {
        for (;;) {
            int ms = -1;
            if (timed) {
                auto left = deadline - Clock::now();
                if (left <= Clock::duration::zero()) {
                    kill_worker();
                    fail(call, fmt::format("did not return within {} s (--step-timeout); the worker process was "
                                           "killed",
                                           *opt_.call_timeout));
                }
                ms = static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(left).count());
            }
            pollfd p{fd_, events, 0};
            int r = poll(&p, 1, ms);
            if (r > 0) return;  // ready, or hung up: the send/recv that follows tells which
            if (r == 0) continue;
            if (errno != EINTR) fail(call, fmt::format("waiting for the worker process: {}", std::strerror(errno)));
            if (opt_.interrupted && opt_.interrupted->load()) {
                kill_worker();
                fail(call, "interrupted; the worker process was killed");
            }
        }
    };

    const char* p = out_.data();
    std::size_t left = out_.size();
    while (left) {
        ssize_t w = send(fd_, p, left, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (w > 0) {
            p += w;
            left -= static_cast<std::size_t>(w);
        } else if (w < 0 && errno == EINTR) {
        } else if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            wait_for(POLLOUT);
        } else {
            worker_lost(call);  // EPIPE / ECONNRESET
        }
    }

    if (in_.size() < 4096) in_.resize(4096);
    std::size_t have = 0, want = 4;
    while (have < want) {
        wait_for(POLLIN);
        ssize_t r = recv(fd_, in_.data() + have, in_.size() - have, MSG_DONTWAIT);
        if (r == 0) worker_lost(call);
        if (r < 0) {
            if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
            worker_lost(call);
        }
        have += static_cast<std::size_t>(r);
        if (want == 4 && have >= 4) {
            std::uint32_t len = 0;
            std::memcpy(&len, in_.data(), 4);
            if (len > kMaxFrame) {
                kill_worker();
                fail(call, "garbled reply from the worker process: frame too long");
            }
            want = 4 + static_cast<std::size_t>(len);
            if (in_.size() < want) in_.resize(want);
        }
    }
    if (have != want) {  // one request, one reply: anything more is a broken worker
        kill_worker();
        fail(call, "garbled reply from the worker process: unexpected data");
    }
    return Reader(in_.data() + 4, want - 4);
}

template <class F>
fmi2Status WorkerCalls::roundtrip(const Call& call, F&& read_outputs) {
    Reader r = exchange(call);
    try {
        auto s = static_cast<fmi2Status>(r.get<std::int32_t>());
        if (ok(s)) read_outputs(r);
        return s;
    } catch (const ProtocolError& e) {
        kill_worker();
        fail(call, std::string("garbled reply from the worker process: ") + e.what());
    }
}

fmi2Status WorkerCalls::status_call(const Call& call) {
    return roundtrip(call, [](Reader&) {});
}

bool WorkerCalls::instantiate(const std::string& name, const std::string& guid, const std::string& resource_uri,
                              bool logging_on) {
    Writer& w = request(Op::Instantiate);
    w.put_string(name);
    w.put_string(guid);
    w.put_string(resource_uri);
    w.put<std::uint8_t>(logging_on);
    instantiated_ = status_call({Op::Instantiate}) == 0;
    return instantiated_;
}

void WorkerCalls::free_instance() {
    if (!alive()) return;
    instantiated_ = false;  // whatever happens now, there is no instance left to call
    request(Op::FreeInstance);
    status_call({Op::FreeInstance});
}

fmi2Status WorkerCalls::set_debug_logging_all(bool on) {
    request(Op::SetDebugLogging).put<std::uint8_t>(on);
    return status_call({Op::SetDebugLogging});
}

fmi2Status WorkerCalls::setup_experiment(bool tol_defined, double tol, double start, bool stop_defined, double stop) {
    Writer& w = request(Op::SetupExperiment);
    w.put<std::uint8_t>(tol_defined);
    w.put(tol);
    w.put(start);
    w.put<std::uint8_t>(stop_defined);
    w.put(stop);
    Call call{Op::SetupExperiment, start};
    time_ = start;
    return status_call(call);
}

fmi2Status WorkerCalls::enter_initialization_mode() {
    request(Op::EnterInitializationMode);
    return status_call({Op::EnterInitializationMode});
}

fmi2Status WorkerCalls::exit_initialization_mode() {
    request(Op::ExitInitializationMode);
    return status_call({Op::ExitInitializationMode});
}

fmi2Status WorkerCalls::do_step(double t, double h, bool no_set_prior) {
    Writer& w = request(Op::DoStep);
    w.put(t);
    w.put(h);
    w.put<std::uint8_t>(no_set_prior);
    fmi2Status s = status_call({Op::DoStep, t, h});
    if (ok(s)) time_ = t + h;
    return s;
}

fmi2Status WorkerCalls::get_fmu_state(fmi2FMUstate* s) {
    request(Op::GetFMUstate).put<std::uint64_t>(reinterpret_cast<std::uintptr_t>(*s));
    return roundtrip({Op::GetFMUstate}, [&](Reader& r) {
        *s = reinterpret_cast<fmi2FMUstate>(static_cast<std::uintptr_t>(r.get<std::uint64_t>()));
    });
}

fmi2Status WorkerCalls::set_fmu_state(fmi2FMUstate s) {
    request(Op::SetFMUstate).put<std::uint64_t>(reinterpret_cast<std::uintptr_t>(s));
    return status_call({Op::SetFMUstate});
}

fmi2Status WorkerCalls::free_fmu_state(fmi2FMUstate* s) {
    request(Op::FreeFMUstate).put<std::uint64_t>(reinterpret_cast<std::uintptr_t>(*s));
    fmi2Status st = status_call({Op::FreeFMUstate});
    *s = nullptr;
    return st;
}

fmi2Status WorkerCalls::terminate() {
    request(Op::Terminate);
    return status_call({Op::Terminate});
}

fmi2Status WorkerCalls::get_boolean_status(fmi2StatusKind k, int* v) {
    request(Op::GetBooleanStatus).put<std::int32_t>(k);
    return roundtrip({Op::GetBooleanStatus}, [&](Reader& r) { *v = r.get<std::int32_t>(); });
}

fmi2Status WorkerCalls::get_real_status(fmi2StatusKind k, double* v) {
    request(Op::GetRealStatus).put<std::int32_t>(k);
    return roundtrip({Op::GetRealStatus}, [&](Reader& r) { *v = r.get<double>(); });
}

fmi2Status WorkerCalls::get_real(const fmi2ValueReference* vr, std::size_t n, double* out) {
    request(Op::GetReal).put_array(vr, n);
    return roundtrip({Op::GetReal, 0, 0, n}, [&](Reader& r) { r.get_array(out, n); });
}

fmi2Status WorkerCalls::get_integer(const fmi2ValueReference* vr, std::size_t n, int* out) {
    request(Op::GetInteger).put_array(vr, n);
    return roundtrip({Op::GetInteger, 0, 0, n}, [&](Reader& r) { r.get_array(out, n); });
}

fmi2Status WorkerCalls::get_boolean(const fmi2ValueReference* vr, std::size_t n, int* out) {
    request(Op::GetBoolean).put_array(vr, n);
    return roundtrip({Op::GetBoolean, 0, 0, n}, [&](Reader& r) { r.get_array(out, n); });
}

fmi2Status WorkerCalls::get_string(const fmi2ValueReference* vr, std::size_t n, std::string* out) {
    request(Op::GetString).put_array(vr, n);
    return roundtrip({Op::GetString, 0, 0, n}, [&](Reader& r) {
        if (r.count(8) != n) throw ProtocolError("array of the wrong length");
        for (std::size_t i = 0; i < n; ++i) r.get_string(out[i]);
    });
}

fmi2Status WorkerCalls::set_real(const fmi2ValueReference* vr, std::size_t n, const double* v) {
    Writer& w = request(Op::SetReal);
    w.put_array(vr, n);
    w.put_array(v, n);
    return status_call({Op::SetReal, 0, 0, n});
}

fmi2Status WorkerCalls::set_integer(const fmi2ValueReference* vr, std::size_t n, const int* v) {
    Writer& w = request(Op::SetInteger);
    w.put_array(vr, n);
    w.put_array(v, n);
    return status_call({Op::SetInteger, 0, 0, n});
}

fmi2Status WorkerCalls::set_boolean(const fmi2ValueReference* vr, std::size_t n, const int* v) {
    Writer& w = request(Op::SetBoolean);
    w.put_array(vr, n);
    w.put_array(v, n);
    return status_call({Op::SetBoolean, 0, 0, n});
}

fmi2Status WorkerCalls::set_string(const fmi2ValueReference* vr, std::size_t n, const std::string* v) {
    Writer& w = request(Op::SetString);
    w.put_array(vr, n);
    w.put_strings(v, n);
    return status_call({Op::SetString, 0, 0, n});
}

}  // namespace rotorsim::master
