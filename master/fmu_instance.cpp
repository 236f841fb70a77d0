#include "master/fmu_instance.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "master/direct_calls.hpp"
#include "master/worker_calls.hpp"

namespace rotorsim::master {

const char* status_name(fmi2Status s) {
    switch (s) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending";
    }
    return "invalid status";
}

void Instance::fail(const std::string& call, const std::string& what) {
    throw SimulationError(fmt::format("{}: instance \"{}\": {}: {}", fmu_.display(), name_, call, what));
}

void Instance::report(fmi2Status s, const std::string& call) {
    switch (s) {
    case fmi2OK:
    case fmi2Warning:  // never reached: check() accepts these (the FMU has logged why)
        break;
    case fmi2Discard:
        fail(call, "returned fmi2Discard");
    case fmi2Error:
        state_ = InstanceState::Error;
        fail(call, "returned fmi2Error");
    case fmi2Fatal:
        state_ = InstanceState::Fatal;
        fail(call, "returned fmi2Fatal");
    case fmi2Pending:
        state_ = InstanceState::Error;
        fail(call, "returned fmi2Pending (asynchronous stepping was not requested)");
    }
    state_ = InstanceState::Error;
    fail(call, fmt::format("returned an invalid status {}", static_cast<int>(s)));
}

namespace {

// The FMI 2.0 co-simulation state machine, written once over `Calls`: DirectCalls (the library
// in this process) or WorkerCalls (the library in a worker process). The class is final and
// Calls' methods are not virtual, so in-process the loop's one virtual call reaches the FMU's
// function pointer directly, as cheap as before the interface existed.
template <class Calls>
class InstanceImpl final : public Instance {
public:
    template <class... Args>
    InstanceImpl(const Fmu& fmu, const std::string& name, bool log_debug, Args&&... calls_args)
        : Instance(fmu, name), calls_(std::forward<Args>(calls_args)...) {
        if (!calls_.instantiate(name_, fmu.md().guid, fmu.resource_uri(), log_debug)) {
            state_ = InstanceState::Fatal;  // nothing to free
            throw SimulationError(fmt::format("{}: instance \"{}\": fmi2Instantiate failed (returned NULL; GUID {})",
                                              fmu.display(), name_, fmu.md().guid));
        }
        if (log_debug) check(calls_.set_debug_logging_all(true), "fmi2SetDebugLogging");
    }

    ~InstanceImpl() override {
        if (!calls_.alive()) return;
        // Terminate is allowed only from stepComplete/stepFailed; FreeInstance from anything but fatal.
        try {
            if (state_ == InstanceState::StepComplete || state_ == InstanceState::StepFailed) terminate();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rotorsim-master: %s\n", e.what());
        }
        try {
            // alive() again: an isolated terminate that timed out has killed the worker.
            if (state_ != InstanceState::Fatal && calls_.alive()) calls_.free_instance();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rotorsim-master: %s\n", e.what());
        }
    }

    void setup_experiment(double start, std::optional<double> stop, std::optional<double> tolerance) override {
        check(calls_.setup_experiment(tolerance.has_value(), tolerance.value_or(0.0), start, stop.has_value(),
                                      stop.value_or(0.0)),
              "fmi2SetupExperiment");
        last_time_ = start;
    }

    void enter_initialization() override {
        check(calls_.enter_initialization_mode(), "fmi2EnterInitializationMode");
        state_ = InstanceState::InitializationMode;
    }

    void exit_initialization() override {
        check(calls_.exit_initialization_mode(), "fmi2ExitInitializationMode");
        state_ = InstanceState::StepComplete;
    }

    StepOutcome do_step(double t, double h) override {
        fmi2Status s = calls_.do_step(t, h, !rollback_);
        if (s == fmi2OK || s == fmi2Warning) {  // the hot path: no message formatting
            last_time_ = t + h;
            return StepOutcome::Ok;
        }
        const std::string call = fmt::format("fmi2DoStep(t={}, h={})", t, h);
        if (s == fmi2Discard) {
            state_ = InstanceState::StepFailed;
            fmi2Boolean terminated = fmi2False;
            fmi2Status q = calls_.get_boolean_status(fmi2Terminated, &terminated);
            if ((q == fmi2OK || q == fmi2Warning) && terminated) {
                fmi2Real lst = t;
                fmi2Status r = calls_.get_real_status(fmi2LastSuccessfulTime, &lst);
                last_time_ = (r == fmi2OK || r == fmi2Warning) ? lst : t;
                return StepOutcome::Terminated;
            }
            // Redoing the step needs a smaller step and a saved state; with a fixed communication
            // grid there is nothing correct to do but stop.
            fail(call, "returned fmi2Discard without fmi2Terminated (fixed-step master cannot retry the step)");
        }
        report(s, call);
    }

    void terminate() override {
        check(calls_.terminate(), "fmi2Terminate");
        state_ = InstanceState::Terminated;
    }

    void get_state(fmi2FMUstate* state) override { check(calls_.get_fmu_state(state), "fmi2GetFMUstate"); }
    void set_state(fmi2FMUstate state) override {
        check(calls_.set_fmu_state(state), "fmi2SetFMUstate");
        state_ = InstanceState::StepComplete;  // a state saved at a communication point
    }
    void free_state(fmi2FMUstate* state) override {
        if (*state) check(calls_.free_fmu_state(state), "fmi2FreeFMUstate");
        *state = nullptr;
    }

    void get_real(const fmi2ValueReference* vr, std::size_t n, double* out) override {
        if (n) check(calls_.get_real(vr, n, out), "fmi2GetReal");
    }
    void get_integer(const fmi2ValueReference* vr, std::size_t n, int* out) override {
        if (n) check(calls_.get_integer(vr, n, out), "fmi2GetInteger");
    }
    void get_boolean(const fmi2ValueReference* vr, std::size_t n, int* out) override {
        if (n) check(calls_.get_boolean(vr, n, out), "fmi2GetBoolean");
    }
    void get_string(const fmi2ValueReference* vr, std::size_t n, std::string* out) override {
        if (n) check(calls_.get_string(vr, n, out), "fmi2GetString");
    }
    void set_real(const fmi2ValueReference* vr, std::size_t n, const double* v) override {
        if (n) check(calls_.set_real(vr, n, v), "fmi2SetReal");
    }
    void set_integer(const fmi2ValueReference* vr, std::size_t n, const int* v) override {
        if (n) check(calls_.set_integer(vr, n, v), "fmi2SetInteger");
    }
    void set_boolean(const fmi2ValueReference* vr, std::size_t n, const int* v) override {
        if (n) check(calls_.set_boolean(vr, n, v), "fmi2SetBoolean");
    }
    void set_string(const fmi2ValueReference* vr, std::size_t n, const std::string* v) override {
        if (n) check(calls_.set_string(vr, n, v), "fmi2SetString");
    }

private:
    Calls calls_;
};

}  // namespace

std::unique_ptr<Instance> make_instance(const Fmu& fmu, const std::string& name, const InstanceOptions& opt) {
    if (opt.isolate)
        return std::make_unique<InstanceImpl<WorkerCalls>>(fmu, name, opt.log_debug, fmu, name,
                                                           WorkerOptions{opt.step_timeout, opt.interrupted});
    return std::make_unique<InstanceImpl<DirectCalls>>(fmu, name, opt.log_debug, fmu.api());
}
}  // namespace rotorsim::master
