#pragma once
// Loads an FMU the way a foreign importer does, for tests that must see only the C ABI:
// unzip into a fresh temporary folder, read modelDescription.xml, dlopen the binary and resolve
// all 34 fmi2 functions. Nothing of the export layer is linked into the tests.
#include <map>
#include <string>
#include <vector>

#include "fmi2/fmi2Functions.h"
#include "master/model_description.hpp"

namespace rotorsim::test {

struct Fmi2Api {
#define ROTORSIM_FMI2_FUNCTIONS(X)                                                                     \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance)                \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate) X(Reset)      \
    X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal) X(SetInteger) X(SetBoolean)          \
    X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate) X(SerializedFMUstateSize)               \
    X(SerializeFMUstate) X(DeSerializeFMUstate) X(GetDirectionalDerivative) X(SetRealInputDerivatives)  \
    X(GetRealOutputDerivatives) X(DoStep) X(CancelStep) X(GetStatus) X(GetRealStatus)                   \
    X(GetIntegerStatus) X(GetBooleanStatus) X(GetStringStatus)
#define ROTORSIM_DECLARE(name) fmi2##name##TYPE* name = nullptr;
    ROTORSIM_FMI2_FUNCTIONS(ROTORSIM_DECLARE)
#undef ROTORSIM_DECLARE
};

// Messages the FMU sent to the logger callback.
struct LogRecord {
    std::string instance;
    fmi2Status status;
    std::string category;
    std::string message;
};

class LoadedFmu {
public:
    explicit LoadedFmu(const std::string& fmu_path);
    ~LoadedFmu();
    LoadedFmu(const LoadedFmu&) = delete;
    LoadedFmu& operator=(const LoadedFmu&) = delete;

    const Fmi2Api& api() const { return api_; }
    const master::ModelDescription& md() const { return md_; }
    const std::string& directory() const { return dir_; }
    std::string binary_path() const;
    std::string resource_uri(bool triple_slash = true, bool trailing_slash = false) const;

    // Instantiate with a logger that appends to `log()`.
    fmi2Component instantiate(const std::string& name = "inst", bool logging_on = false,
                              const std::string& guid = {}, fmi2Type type = fmi2CoSimulation);
    std::vector<LogRecord>& log() { return log_; }
    std::string log_text() const;

    fmi2ValueReference vr(const std::string& variable) const;
    const master::ScalarVariable& variable(const std::string& name) const;

private:
    std::string dir_;
    void* handle_ = nullptr;
    Fmi2Api api_;
    master::ModelDescription md_;
    std::vector<LogRecord> log_;
    fmi2CallbackFunctions callbacks_;
};

// Default experiment of the FMU (falls back to 0..1 s at 0.01 s).
struct Experiment {
    double start = 0.0, stop = 1.0, step = 0.01;
};
Experiment default_experiment(const master::ModelDescription& md);

// Set up, initialize and leave initialization mode with the FMU's defaults; returns the status
// of the first call that was not fmi2OK, or fmi2OK.
fmi2Status initialize(const Fmi2Api& api, fmi2Component c, const Experiment& e);

// Real outputs after each of `steps` communication steps from `t0` (rows of output values).
std::vector<std::vector<double>> run_steps(const Fmi2Api& api, fmi2Component c, double t0, double h, int steps,
                                           const std::vector<fmi2ValueReference>& outputs);

std::vector<fmi2ValueReference> real_output_vrs(const master::ModelDescription& md);

// Text of a command's standard output (for nm/readelf checks).
std::string command_output(const std::string& command);

}  // namespace rotorsim::test
