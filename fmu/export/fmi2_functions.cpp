// The 34 FMI 2.0 co-simulation entry points, once for every FMU of the project. Each one checks
// the instance and the machine state, forwards to Slave, and turns any exception into a logged
// fmi2Error (or fmi2Fatal when memory ran out): no exception crosses the C boundary.
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "export/resource_uri.hpp"
#include "export/slave.hpp"
#include "fmi2/fmi2Functions.h"

using rotorsim::fmu::bit;
using rotorsim::fmu::MachineState;
using rotorsim::fmu::Slave;

namespace {

using S = MachineState;
constexpr unsigned kAll = 0x1ffu;
constexpr unsigned kAllButFatalAndInProgress = kAll & ~bit(S::fatal) & ~bit(S::stepInProgress);
constexpr unsigned kGettable = bit(S::initializationMode) | bit(S::stepComplete) | bit(S::stepFailed) |
                               bit(S::stepCanceled) | bit(S::terminated) | bit(S::error);
constexpr unsigned kSettable = bit(S::instantiated) | bit(S::initializationMode) | bit(S::stepComplete);

// Run `body` on the instance if `function` is allowed in its state; map exceptions to status.
template <class Body>
fmi2Status guarded(fmi2Component c, const char* function, unsigned allowed_states, Body body) {
    if (!c) return fmi2Error;
    auto* slave = static_cast<Slave*>(c);
    if (slave->state() == MachineState::fatal) return fmi2Fatal;  // no call is allowed after fatal
    try {
        if (!slave->allowed(function, allowed_states)) return fmi2Error;
        return body(*slave);
    } catch (const std::bad_alloc&) {
        return slave->fail(fmi2Fatal, std::string(function) + ": out of memory");
    } catch (const std::exception& e) {
        return slave->fail(fmi2Error, std::string(function) + ": " + e.what());
    } catch (...) {
        return slave->fail(fmi2Error, std::string(function) + ": unknown failure");
    }
}

fmi2Status unsupported(Slave& s, const char* what) {
    return s.log(fmi2Error, std::string(what) + " is not supported by this FMU (see its modelDescription capabilities)");
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean /*visible*/, fmi2Boolean loggingOn) {
    if (!functions) return nullptr;
    const std::string name = instanceName ? instanceName : "";
    auto say = [&](const std::string& message) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, name.c_str(), fmi2Error, "logStatusError", "%s",
                              message.c_str());
    };
    try {
        const auto& definition = rotorsim::fmu::fmu_definition();
        if (name.empty()) {
            say("fmi2Instantiate: instanceName must not be empty");
            return nullptr;
        }
        if (fmuType != fmi2CoSimulation) {
            say("fmi2Instantiate: " + definition.model_identifier + " supports co-simulation only");
            return nullptr;
        }
        if (!fmuGUID || definition.guid != fmuGUID) {
            say("fmi2Instantiate: GUID " + std::string(fmuGUID ? fmuGUID : "(null)") + " does not match " +
                definition.guid + " of this binary");
            return nullptr;
        }
        const std::string resources = rotorsim::fmu::resource_path_from_uri(fmuResourceLocation);
        return new Slave(name, *functions, loggingOn != fmi2False, resources);
    } catch (const std::exception& e) {
        say(std::string("fmi2Instantiate: ") + e.what());
    } catch (...) {
        say("fmi2Instantiate: unknown failure");
    }
    return nullptr;
}

void fmi2FreeInstance(fmi2Component c) {
    if (!c) return;
    auto* slave = static_cast<Slave*>(c);
    if (slave->state() == MachineState::fatal || slave->state() == MachineState::stepInProgress) {
        slave->log(fmi2Error, "fmi2FreeInstance is not allowed in this state; the instance is leaked");
        return;
    }
    delete slave;
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    return guarded(c, "fmi2SetDebugLogging", kAll & ~bit(S::fatal),
                   [&](Slave& s) { return s.set_debug_logging(loggingOn != fmi2False, nCategories, categories); });
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    return guarded(c, "fmi2SetupExperiment", bit(S::instantiated), [&](Slave& s) {
        return s.setup_experiment(toleranceDefined != fmi2False, tolerance, startTime, stopTimeDefined != fmi2False,
                                  stopTime);
    });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    return guarded(c, "fmi2EnterInitializationMode", bit(S::instantiated),
                   [](Slave& s) { return s.enter_initialization_mode(); });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    return guarded(c, "fmi2ExitInitializationMode", bit(S::initializationMode),
                   [](Slave& s) { return s.exit_initialization_mode(); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
    return guarded(c, "fmi2Terminate", bit(S::stepComplete) | bit(S::stepFailed),
                   [](Slave& s) { return s.terminate(); });
}

fmi2Status fmi2Reset(fmi2Component c) {
    return guarded(c, "fmi2Reset", kAllButFatalAndInProgress, [](Slave& s) { return s.reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    return guarded(c, "fmi2GetReal", kGettable, [&](Slave& s) { return s.get_real(vr, nvr, value); });
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    return guarded(c, "fmi2GetInteger", kGettable, [&](Slave& s) { return s.get_integer(vr, nvr, value); });
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    return guarded(c, "fmi2GetBoolean", kGettable, [&](Slave& s) { return s.get_boolean(vr, nvr, value); });
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    return guarded(c, "fmi2GetString", kGettable, [&](Slave& s) { return s.get_string(vr, nvr, value); });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    return guarded(c, "fmi2SetReal", kSettable, [&](Slave& s) { return s.set_real(vr, nvr, value); });
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    return guarded(c, "fmi2SetInteger", kSettable, [&](Slave& s) { return s.set_integer(vr, nvr, value); });
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    return guarded(c, "fmi2SetBoolean", kSettable, [&](Slave& s) { return s.set_boolean(vr, nvr, value); });
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    return guarded(c, "fmi2SetString", kSettable, [&](Slave& s) { return s.set_string(vr, nvr, value); });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
    return guarded(c, "fmi2GetFMUstate", kGettable | bit(S::instantiated),
                   [&](Slave& s) { return s.get_fmu_state(state); });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    return guarded(c, "fmi2SetFMUstate", kAllButFatalAndInProgress, [&](Slave& s) { return s.set_fmu_state(state); });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
    return guarded(c, "fmi2FreeFMUstate", kAllButFatalAndInProgress,
                   [&](Slave& s) { return s.free_fmu_state(state); });
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
    return guarded(c, "fmi2SerializedFMUstateSize", kAllButFatalAndInProgress,
                   [&](Slave& s) { return s.serialized_size(state, size); });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serializedState[], size_t size) {
    return guarded(c, "fmi2SerializeFMUstate", kAllButFatalAndInProgress,
                   [&](Slave& s) { return s.serialize(state, serializedState, size); });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* state) {
    return guarded(c, "fmi2DeSerializeFMUstate", kAllButFatalAndInProgress,
                   [&](Slave& s) { return s.deserialize(serializedState, size, state); });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[], fmi2Real[]) {
    return guarded(c, "fmi2GetDirectionalDerivative", kGettable,
                   [](Slave& s) { return unsupported(s, "fmi2GetDirectionalDerivative"); });
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                       const fmi2Real[]) {
    return guarded(c, "fmi2SetRealInputDerivatives", kSettable,
                   [](Slave& s) { return unsupported(s, "fmi2SetRealInputDerivatives (canInterpolateInputs)"); });
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                        fmi2Real[]) {
    return guarded(c, "fmi2GetRealOutputDerivatives", kGettable & ~bit(S::initializationMode),
                   [](Slave& s) { return unsupported(s, "fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder)"); });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean /*noSetFMUStatePriorToCurrentPoint*/) {
    return guarded(c, "fmi2DoStep", bit(S::stepComplete),
                   [&](Slave& s) { return s.do_step(currentCommunicationPoint, communicationStepSize); });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    // Steps are synchronous, so there is never a step in progress to cancel.
    return guarded(c, "fmi2CancelStep", bit(S::stepInProgress), [](Slave&) { return fmi2OK; });
}

constexpr unsigned kStatusStates = bit(S::stepComplete) | bit(S::stepInProgress) | bit(S::stepFailed) |
                                   bit(S::terminated);

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
    return guarded(c, "fmi2GetStatus", kStatusStates, [&](Slave& sl) {
        return sl.log(fmi2Discard, "fmi2GetStatus: steps are synchronous; no asynchronous step status exists");
    });
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
    return guarded(c, "fmi2GetRealStatus", kStatusStates, [&](Slave& sl) { return sl.get_real_status(s, value); });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
    return guarded(c, "fmi2GetIntegerStatus", kStatusStates,
                   [](Slave& sl) { return sl.log(fmi2Discard, "fmi2GetIntegerStatus: no integer status is provided"); });
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
    return guarded(c, "fmi2GetBooleanStatus", kStatusStates,
                   [&](Slave& sl) { return sl.get_boolean_status(s, value); });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
    return guarded(c, "fmi2GetStringStatus", kStatusStates,
                   [](Slave& sl) { return sl.log(fmi2Discard, "fmi2GetStringStatus: no string status is provided"); });
}

}  // extern "C"
