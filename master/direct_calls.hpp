#pragma once
// The FMI calls of one instance made straight into a library loaded in this process. Each
// method is one fmi2 call returning its status, nothing more: the state machine and the error
// messages live in the instance wrapper (fmu_instance.cpp), which drives either these calls
// (in-process) or WorkerCalls (--isolate) through the same interface. The fmu-worker process
// drives these too, so both modes make exactly the same calls with the same callbacks.
// Inline: on the in-process hot path this adds nothing to the function-pointer call.
#include <cstddef>
#include <string>
#include <vector>

#include "master/fmu_loader.hpp"

namespace rotorsim::master {

// The callbacks handed to every fmi2Instantiate: the logger prints
// "[instance] <status> <category>: <message>" to stderr; static, so FMUs that (wrongly) keep the
// pointer after fmi2Instantiate stay safe.
const fmi2CallbackFunctions* master_callbacks();

class DirectCalls {
public:
    explicit DirectCalls(const Fmi2Api& api) : api_(api) {}
    DirectCalls(const DirectCalls&) = delete;
    DirectCalls& operator=(const DirectCalls&) = delete;

    // fmi2Instantiate as co-simulation, not visible; false if it returned NULL.
    bool instantiate(const std::string& name, const std::string& guid, const std::string& resource_uri,
                     bool logging_on) {
        c_ = api_.Instantiate(name.c_str(), fmi2CoSimulation, guid.c_str(), resource_uri.c_str(),
                              master_callbacks(), fmi2False, logging_on ? fmi2True : fmi2False);
        return c_ != nullptr;
    }
    // Whether the instance exists and can take calls (fmi2FreeInstance not yet called).
    bool alive() const { return c_ != nullptr; }
    void free_instance() {
        api_.FreeInstance(c_);
        c_ = nullptr;
    }

    fmi2Status set_debug_logging_all(bool on) { return api_.SetDebugLogging(c_, on ? fmi2True : fmi2False, 0, nullptr); }
    fmi2Status setup_experiment(bool tol_defined, double tol, double start, bool stop_defined, double stop) {
        return api_.SetupExperiment(c_, tol_defined ? fmi2True : fmi2False, tol, start,
                                    stop_defined ? fmi2True : fmi2False, stop);
    }
    fmi2Status enter_initialization_mode() { return api_.EnterInitializationMode(c_); }
    fmi2Status exit_initialization_mode() { return api_.ExitInitializationMode(c_); }
    fmi2Status do_step(double t, double h, bool no_set_prior = true) {
        return api_.DoStep(c_, t, h, no_set_prior ? fmi2True : fmi2False);
    }
    fmi2Status get_fmu_state(fmi2FMUstate* s) { return api_.GetFMUstate(c_, s); }
    fmi2Status set_fmu_state(fmi2FMUstate s) { return api_.SetFMUstate(c_, s); }
    fmi2Status free_fmu_state(fmi2FMUstate* s) { return api_.FreeFMUstate(c_, s); }
    fmi2Status terminate() { return api_.Terminate(c_); }
    fmi2Status get_boolean_status(fmi2StatusKind k, int* v) { return api_.GetBooleanStatus(c_, k, v); }
    fmi2Status get_real_status(fmi2StatusKind k, double* v) { return api_.GetRealStatus(c_, k, v); }

    fmi2Status get_real(const fmi2ValueReference* vr, std::size_t n, double* out) {
        return api_.GetReal(c_, vr, n, out);
    }
    fmi2Status get_integer(const fmi2ValueReference* vr, std::size_t n, int* out) {
        return api_.GetInteger(c_, vr, n, out);
    }
    fmi2Status get_boolean(const fmi2ValueReference* vr, std::size_t n, int* out) {
        return api_.GetBoolean(c_, vr, n, out);
    }
    // Copies the strings at once: the FMU owns them only until its next call. NULL reads as "".
    fmi2Status get_string(const fmi2ValueReference* vr, std::size_t n, std::string* out) {
        cstr_.assign(n, nullptr);
        fmi2Status s = api_.GetString(c_, vr, n, cstr_.data());
        if (s == fmi2OK || s == fmi2Warning)
            for (std::size_t i = 0; i < n; ++i) out[i] = cstr_[i] ? cstr_[i] : "";
        return s;
    }
    fmi2Status set_real(const fmi2ValueReference* vr, std::size_t n, const double* v) {
        return api_.SetReal(c_, vr, n, v);
    }
    fmi2Status set_integer(const fmi2ValueReference* vr, std::size_t n, const int* v) {
        return api_.SetInteger(c_, vr, n, v);
    }
    fmi2Status set_boolean(const fmi2ValueReference* vr, std::size_t n, const int* v) {
        return api_.SetBoolean(c_, vr, n, v);
    }
    fmi2Status set_string(const fmi2ValueReference* vr, std::size_t n, const std::string* v) {
        cstr_.resize(n);
        for (std::size_t i = 0; i < n; ++i) cstr_[i] = v[i].c_str();
        return api_.SetString(c_, vr, n, cstr_.data());
    }

private:
    const Fmi2Api& api_;
    fmi2Component c_ = nullptr;
    std::vector<fmi2String> cstr_;  // scratch for the String calls
};

}  // namespace rotorsim::master
