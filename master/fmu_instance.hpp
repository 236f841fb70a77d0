#pragma once
// One FMU instance, driven through the FMI 2.0 co-simulation state machine. Every call checks
// its status: Warning is logged and accepted, Error/Fatal move the wrapper into the state the
// standard prescribes and throw SimulationError, so the destructor can end the instance with
// exactly the calls still allowed (no Terminate after Error/Fatal, no FreeInstance after Fatal).
// Instance is the interface the co-simulation loop sees; make_instance() picks where the FMU
// runs: in this process (DirectCalls) or in a worker process of its own (--isolate,
// WorkerCalls). One state machine serves both (fmu_instance.cpp), so both modes make the same
// calls and report failures in the same words.
#include <atomic>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "master/fmu_loader.hpp"

namespace rotorsim::master {

// An FMU refused or failed a call during a run; the message names the FMU, instance and call.
class SimulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class InstanceState { Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error, Fatal };

enum class StepOutcome {
    Ok,          // the full step was done
    Terminated,  // fmi2Discard with fmi2Terminated=true: the FMU ended the simulation (normal end)
};

class Instance {
public:
    virtual ~Instance() = default;
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;

    virtual void setup_experiment(double start, std::optional<double> stop, std::optional<double> tolerance) = 0;
    virtual void enter_initialization() = 0;
    virtual void exit_initialization() = 0;
    virtual StepOutcome do_step(double t, double h) = 0;
    virtual void terminate() = 0;

    // FMU state (rollback), only when the FMU declares canGetAndSetFMUstate. get_state saves the
    // current state into `*state` (a new copy if null, else overwritten in place); set_state
    // restores it (the copy stays valid); free_state frees it and sets it to null.
    virtual void get_state(fmi2FMUstate* state) = 0;
    virtual void set_state(fmi2FMUstate state) = 0;
    virtual void free_state(fmi2FMUstate* state) = 0;
    // While on, fmi2DoStep is called with noSetFMUStatePriorToCurrentPoint = false: the master may
    // restore a state saved before the step (loop iteration, step rejection). Off by default,
    // which promises the FMU it may drop what it keeps for a rollback.
    void allow_rollback(bool on) { rollback_ = on; }

    // n values for vr[0..n); fmi2Boolean is int, hence int* for Boolean too.
    virtual void get_real(const fmi2ValueReference* vr, std::size_t n, double* out) = 0;
    virtual void get_integer(const fmi2ValueReference* vr, std::size_t n, int* out) = 0;
    virtual void get_boolean(const fmi2ValueReference* vr, std::size_t n, int* out) = 0;
    virtual void get_string(const fmi2ValueReference* vr, std::size_t n, std::string* out) = 0;
    virtual void set_real(const fmi2ValueReference* vr, std::size_t n, const double* v) = 0;
    virtual void set_integer(const fmi2ValueReference* vr, std::size_t n, const int* v) = 0;
    virtual void set_boolean(const fmi2ValueReference* vr, std::size_t n, const int* v) = 0;
    virtual void set_string(const fmi2ValueReference* vr, std::size_t n, const std::string* v) = 0;

    InstanceState state() const { return state_; }
    const std::string& name() const { return name_; }
    double last_successful_time() const { return last_time_; }
    const Fmu& fmu() const { return fmu_; }

protected:
    Instance(const Fmu& fmu, const std::string& name) : fmu_(fmu), name_(name) {}

    // Inline so the OK path costs a compare; `call` is a literal, turned into a string only on failure.
    void check(fmi2Status s, const char* call) {
        if (s != fmi2OK && s != fmi2Warning) report(s, call);
    }
    [[noreturn]] void report(fmi2Status s, const std::string& call);
    [[noreturn]] void fail(const std::string& call, const std::string& what);

    const Fmu& fmu_;
    std::string name_;
    InstanceState state_ = InstanceState::Instantiated;
    double last_time_ = 0;
    bool rollback_ = false;
};

struct InstanceOptions {
    bool log_debug = false;  // --log: loggingOn=true and all categories enabled
    bool isolate = false;    // --isolate: the FMU runs in a worker process of its own
    // --step-timeout: seconds any one FMI call may take; applies to isolated instances (the
    // in-process wrapper does not use it).
    std::optional<double> step_timeout;
    const std::atomic<bool>* interrupted = nullptr;  // lets an isolated call stop waiting on SIGINT/SIGTERM
};

// fmi2Instantiate (and fmi2SetDebugLogging with --log) for component `name` of `fmu`; with
// isolate, first starts its worker, which loads the library. Throws SimulationError (InputError
// if the worker's loader refuses the library).
std::unique_ptr<Instance> make_instance(const Fmu& fmu, const std::string& name, const InstanceOptions& opt);

const char* status_name(fmi2Status s);

}  // namespace rotorsim::master
