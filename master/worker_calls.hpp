#pragma once
// The FMI calls of one instance made in a worker process (--isolate): the same methods as
// DirectCalls, each sent as one request over a socket and answered with the status and outputs
// (worker_protocol.hpp). The library is never loaded into the master, so a crash, abort or
// endless loop in the FMU (even in its static initializers) ends only the worker; this side
// turns that into a SimulationError naming the FMU, the instance and the call:
//   - the worker died (EOF on the socket): "... the worker process died (killed by signal 11:
//     Segmentation fault)" or "(exited with status N)";
//   - a call took longer than --step-timeout: the worker is killed with SIGKILL, "... did not
//     return within N s (--step-timeout)".
// The worker is always reaped (destructor: close the socket, wait briefly, else SIGKILL), and
// dies with the master if the master is killed (PR_SET_PDEATHSIG), so none outlives a run.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

#include "master/fmu_loader.hpp"
#include "master/worker_protocol.hpp"

namespace rotorsim::master {

struct WorkerOptions {
    std::optional<double> call_timeout;              // seconds per FMI call (--step-timeout); none = wait
    const std::atomic<bool>* interrupted = nullptr;  // SIGINT/SIGTERM: stop waiting, kill the worker
};

class WorkerCalls {
public:
    // Starts the worker (this executable, fmu-worker subcommand) and has it load the library;
    // throws InputError with the loader's message if the library is refused, SimulationError if
    // the worker dies or hangs while loading.
    WorkerCalls(const Fmu& fmu, const std::string& instance, const WorkerOptions& opt);
    ~WorkerCalls();
    WorkerCalls(const WorkerCalls&) = delete;
    WorkerCalls& operator=(const WorkerCalls&) = delete;

    bool instantiate(const std::string& name, const std::string& guid, const std::string& resource_uri,
                     bool logging_on);
    // False once the instance is freed or the worker is gone: then there is nothing to call.
    bool alive() const { return instantiated_ && pid_ > 0; }
    void free_instance();

    fmi2Status set_debug_logging_all(bool on);
    fmi2Status setup_experiment(bool tol_defined, double tol, double start, bool stop_defined, double stop);
    fmi2Status enter_initialization_mode();
    fmi2Status exit_initialization_mode();
    fmi2Status do_step(double t, double h, bool no_set_prior = true);
    fmi2Status get_fmu_state(fmi2FMUstate* s);
    fmi2Status set_fmu_state(fmi2FMUstate s);
    fmi2Status free_fmu_state(fmi2FMUstate* s);
    fmi2Status terminate();
    fmi2Status get_boolean_status(fmi2StatusKind k, int* v);
    fmi2Status get_real_status(fmi2StatusKind k, double* v);

    fmi2Status get_real(const fmi2ValueReference* vr, std::size_t n, double* out);
    fmi2Status get_integer(const fmi2ValueReference* vr, std::size_t n, int* out);
    fmi2Status get_boolean(const fmi2ValueReference* vr, std::size_t n, int* out);
    fmi2Status get_string(const fmi2ValueReference* vr, std::size_t n, std::string* out);
    fmi2Status set_real(const fmi2ValueReference* vr, std::size_t n, const double* v);
    fmi2Status set_integer(const fmi2ValueReference* vr, std::size_t n, const int* v);
    fmi2Status set_boolean(const fmi2ValueReference* vr, std::size_t n, const int* v);
    fmi2Status set_string(const fmi2ValueReference* vr, std::size_t n, const std::string* v);

private:
    // The call in flight, turned into words ("fmi2DoStep(t=2.5, h=0.1)") only for a message.
    struct Call {
        worker_protocol::Op op;
        double t = 0, h = 0;
        std::size_t n = 0;
    };
    worker_protocol::Writer& request(worker_protocol::Op op);
    // Sends the request, waits for the reply (with the timeout) and returns a reader of it.
    worker_protocol::Reader exchange(const Call& call);
    // exchange(), then the status and, if it is OK/Warning, `read_outputs(reader)`.
    template <class F>
    fmi2Status roundtrip(const Call& call, F&& read_outputs);
    fmi2Status status_call(const Call& call);
    std::string describe(const Call& call) const;
    [[noreturn]] void fail(const Call& call, const std::string& what);
    [[noreturn]] void worker_lost(const Call& call);
    void kill_worker();
    // Waits up to `grace` for the worker to exit; returns its wait status, or -1 if it had to
    // be killed (or could not be waited for).
    int reap(std::chrono::milliseconds grace);

    std::string display_, instance_;
    std::string entry_;
    WorkerOptions opt_;
    pid_t pid_ = -1;
    int fd_ = -1;
    bool instantiated_ = false;
    double time_ = 0;  // the instance's current time, for messages
    worker_protocol::Writer out_;
    std::vector<char> in_;
};

}  // namespace rotorsim::master
