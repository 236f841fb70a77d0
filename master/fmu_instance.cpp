#include "master/fmu_instance.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

namespace rotorsim::master {
namespace {

// FMUs call this printf-style; the strings are only valid during the call, so print at once.
void fmu_logger(fmi2ComponentEnvironment, fmi2String instance, fmi2Status status, fmi2String category,
                fmi2String message, ...) {
    char buf[4096];
    va_list ap;
    va_start(ap, message);
    std::vsnprintf(buf, sizeof buf, message ? message : "", ap);
    va_end(ap);
    std::fprintf(stderr, "[%s] %s%s%s: %s\n", instance ? instance : "?", status_name(status),
                 category ? " " : "", category ? category : "", buf);
}

void* fmu_calloc(size_t n, size_t size) { return std::calloc(n, size); }
void fmu_free(void* p) { std::free(p); }

}  // namespace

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

Instance::Instance(const Fmu& fmu, const std::string& name, bool log_debug)
    : fmu_(fmu), api_(fmu.api()), name_(name) {
    // The standard only guarantees the struct during fmi2Instantiate; a static one is safe
    // for FMUs that (wrongly) keep the pointer.
    static const fmi2CallbackFunctions callbacks{fmu_logger, fmu_calloc, fmu_free, nullptr, nullptr};
    c_ = api_.Instantiate(name_.c_str(), fmi2CoSimulation, fmu.md().guid.c_str(), fmu.resource_uri().c_str(),
                          &callbacks, fmi2False, log_debug ? fmi2True : fmi2False);
    if (!c_) {
        state_ = InstanceState::Fatal;  // nothing to free
        throw SimulationError(fmt::format("{}: instance \"{}\": fmi2Instantiate failed (returned NULL; GUID {})",
                                          fmu.display(), name_, fmu.md().guid));
    }
    if (log_debug) check(api_.SetDebugLogging(c_, fmi2True, 0, nullptr), "fmi2SetDebugLogging");
}

Instance::~Instance() {
    if (!c_) return;
    // Terminate is allowed only from stepComplete/stepFailed; FreeInstance from anything but fatal.
    if (state_ == InstanceState::StepComplete || state_ == InstanceState::StepFailed) {
        try {
            terminate();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rotorsim-master: %s\n", e.what());
        }
    }
    if (state_ != InstanceState::Fatal) api_.FreeInstance(c_);
    c_ = nullptr;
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

void Instance::setup_experiment(double start, std::optional<double> stop, std::optional<double> tolerance) {
    check(api_.SetupExperiment(c_, tolerance ? fmi2True : fmi2False, tolerance.value_or(0.0), start,
                               stop ? fmi2True : fmi2False, stop.value_or(0.0)),
          "fmi2SetupExperiment");
    last_time_ = start;
}

void Instance::enter_initialization() {
    check(api_.EnterInitializationMode(c_), "fmi2EnterInitializationMode");
    state_ = InstanceState::InitializationMode;
}

void Instance::exit_initialization() {
    check(api_.ExitInitializationMode(c_), "fmi2ExitInitializationMode");
    state_ = InstanceState::StepComplete;
}

StepOutcome Instance::do_step(double t, double h) {
    fmi2Status s = api_.DoStep(c_, t, h, fmi2True);
    if (s == fmi2OK || s == fmi2Warning) {  // the hot path: no message formatting
        last_time_ = t + h;
        return StepOutcome::Ok;
    }
    const std::string call = fmt::format("fmi2DoStep(t={}, h={})", t, h);
    if (s == fmi2Discard) {
        state_ = InstanceState::StepFailed;
        fmi2Boolean terminated = fmi2False;
        fmi2Status q = api_.GetBooleanStatus(c_, fmi2Terminated, &terminated);
        if ((q == fmi2OK || q == fmi2Warning) && terminated) {
            fmi2Real lst = t;
            fmi2Status r = api_.GetRealStatus(c_, fmi2LastSuccessfulTime, &lst);
            last_time_ = (r == fmi2OK || r == fmi2Warning) ? lst : t;
            return StepOutcome::Terminated;
        }
        // Redoing the step needs a smaller step and a saved state; with a fixed communication
        // grid there is nothing correct to do but stop.
        fail(call, "returned fmi2Discard without fmi2Terminated (fixed-step master cannot retry the step)");
    }
    report(s, call);
}

void Instance::terminate() {
    check(api_.Terminate(c_), "fmi2Terminate");
    state_ = InstanceState::Terminated;
}

void Instance::get_real(const fmi2ValueReference* vr, std::size_t n, double* out) {
    if (n) check(api_.GetReal(c_, vr, n, out), "fmi2GetReal");
}
void Instance::get_integer(const fmi2ValueReference* vr, std::size_t n, int* out) {
    if (n) check(api_.GetInteger(c_, vr, n, out), "fmi2GetInteger");
}
void Instance::get_boolean(const fmi2ValueReference* vr, std::size_t n, int* out) {
    if (n) check(api_.GetBoolean(c_, vr, n, out), "fmi2GetBoolean");
}
void Instance::get_string(const fmi2ValueReference* vr, std::size_t n, std::string* out) {
    if (!n) return;
    cstr_.assign(n, nullptr);
    check(api_.GetString(c_, vr, n, cstr_.data()), "fmi2GetString");
    // The FMU owns these strings only until its next call: copy now.
    for (std::size_t i = 0; i < n; ++i) out[i] = cstr_[i] ? cstr_[i] : "";
}
void Instance::set_real(const fmi2ValueReference* vr, std::size_t n, const double* v) {
    if (n) check(api_.SetReal(c_, vr, n, v), "fmi2SetReal");
}
void Instance::set_integer(const fmi2ValueReference* vr, std::size_t n, const int* v) {
    if (n) check(api_.SetInteger(c_, vr, n, v), "fmi2SetInteger");
}
void Instance::set_boolean(const fmi2ValueReference* vr, std::size_t n, const int* v) {
    if (n) check(api_.SetBoolean(c_, vr, n, v), "fmi2SetBoolean");
}
void Instance::set_string(const fmi2ValueReference* vr, std::size_t n, const std::string* v) {
    if (!n) return;
    cstr_.resize(n);
    for (std::size_t i = 0; i < n; ++i) cstr_[i] = v[i].c_str();
    check(api_.SetString(c_, vr, n, cstr_.data()), "fmi2SetString");
}

}  // namespace rotorsim::master
