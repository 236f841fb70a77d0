#pragma once
// One FMU instance, driven through the FMI 2.0 co-simulation state machine. Every call checks
// its status: Warning is logged and accepted, Error/Fatal move the wrapper into the state the
// standard prescribes and throw SimulationError, so the destructor can end the instance with
// exactly the calls still allowed (no Terminate after Error/Fatal, no FreeInstance after Fatal).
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
    // `log_debug`: loggingOn=true and all categories enabled (the --log option).
    Instance(const Fmu& fmu, const std::string& name, bool log_debug);
    ~Instance();
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;

    void setup_experiment(double start, std::optional<double> stop, std::optional<double> tolerance);
    void enter_initialization();
    void exit_initialization();
    StepOutcome do_step(double t, double h);
    void terminate();

    // n values for vr[0..n); fmi2Boolean is int, hence int* for Boolean too.
    void get_real(const fmi2ValueReference* vr, std::size_t n, double* out);
    void get_integer(const fmi2ValueReference* vr, std::size_t n, int* out);
    void get_boolean(const fmi2ValueReference* vr, std::size_t n, int* out);
    void get_string(const fmi2ValueReference* vr, std::size_t n, std::string* out);
    void set_real(const fmi2ValueReference* vr, std::size_t n, const double* v);
    void set_integer(const fmi2ValueReference* vr, std::size_t n, const int* v);
    void set_boolean(const fmi2ValueReference* vr, std::size_t n, const int* v);
    void set_string(const fmi2ValueReference* vr, std::size_t n, const std::string* v);

    InstanceState state() const { return state_; }
    const std::string& name() const { return name_; }
    double last_successful_time() const { return last_time_; }
    const Fmu& fmu() const { return fmu_; }

private:
    // Inline so the OK path costs a compare; `call` is a literal, turned into a string only on failure.
    void check(fmi2Status s, const char* call) {
        if (s != fmi2OK && s != fmi2Warning) report(s, call);
    }
    [[noreturn]] void report(fmi2Status s, const std::string& call);
    [[noreturn]] void fail(const std::string& call, const std::string& what);

    const Fmu& fmu_;
    const Fmi2Api& api_;
    std::string name_;
    fmi2Component c_ = nullptr;
    InstanceState state_ = InstanceState::Instantiated;
    double last_time_ = 0;
    std::vector<fmi2String> cstr_;  // scratch for set_string
};

const char* status_name(fmi2Status s);

}  // namespace rotorsim::master
