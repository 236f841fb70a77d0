#pragma once
// Opening one FMU: extract it into a private folder, check the layout and the modelDescription
// (schema and FMI rules), dlopen binaries/linux64/<modelIdentifier>.so and resolve all 34 fmi2
// functions. Knows nothing of instances or of systems.
#include <memory>
#include <string>

#include "fmu/fmi2/fmi2Functions.h"
#include "master/model_description.hpp"
#include "master/zip_extract.hpp"

namespace rotorsim::master {

// The 34 FMI 2.0 co-simulation entry points of one loaded shared library.
struct Fmi2Api {
    fmi2GetTypesPlatformTYPE* GetTypesPlatform = nullptr;
    fmi2GetVersionTYPE* GetVersion = nullptr;
    fmi2SetDebugLoggingTYPE* SetDebugLogging = nullptr;
    fmi2InstantiateTYPE* Instantiate = nullptr;
    fmi2FreeInstanceTYPE* FreeInstance = nullptr;
    fmi2SetupExperimentTYPE* SetupExperiment = nullptr;
    fmi2EnterInitializationModeTYPE* EnterInitializationMode = nullptr;
    fmi2ExitInitializationModeTYPE* ExitInitializationMode = nullptr;
    fmi2TerminateTYPE* Terminate = nullptr;
    fmi2ResetTYPE* Reset = nullptr;
    fmi2GetRealTYPE* GetReal = nullptr;
    fmi2GetIntegerTYPE* GetInteger = nullptr;
    fmi2GetBooleanTYPE* GetBoolean = nullptr;
    fmi2GetStringTYPE* GetString = nullptr;
    fmi2SetRealTYPE* SetReal = nullptr;
    fmi2SetIntegerTYPE* SetInteger = nullptr;
    fmi2SetBooleanTYPE* SetBoolean = nullptr;
    fmi2SetStringTYPE* SetString = nullptr;
    fmi2GetFMUstateTYPE* GetFMUstate = nullptr;
    fmi2SetFMUstateTYPE* SetFMUstate = nullptr;
    fmi2FreeFMUstateTYPE* FreeFMUstate = nullptr;
    fmi2SerializedFMUstateSizeTYPE* SerializedFMUstateSize = nullptr;
    fmi2SerializeFMUstateTYPE* SerializeFMUstate = nullptr;
    fmi2DeSerializeFMUstateTYPE* DeSerializeFMUstate = nullptr;
    fmi2GetDirectionalDerivativeTYPE* GetDirectionalDerivative = nullptr;
    fmi2SetRealInputDerivativesTYPE* SetRealInputDerivatives = nullptr;
    fmi2GetRealOutputDerivativesTYPE* GetRealOutputDerivatives = nullptr;
    fmi2DoStepTYPE* DoStep = nullptr;
    fmi2CancelStepTYPE* CancelStep = nullptr;
    fmi2GetStatusTYPE* GetStatus = nullptr;
    fmi2GetRealStatusTYPE* GetRealStatus = nullptr;
    fmi2GetIntegerStatusTYPE* GetIntegerStatus = nullptr;
    fmi2GetBooleanStatusTYPE* GetBooleanStatus = nullptr;
    fmi2GetStringStatusTYPE* GetStringStatus = nullptr;
};

// Where the FMI 2.0 and SSP 1.0 XSDs are at run time: $ROTORSIM_SCHEMA_DIR, else
// <exe>/../share/rotorsim/schemas (installed), else the source tree compiled in (build tree).
std::string schema_dir();

class Fmu {
public:
    // `fmu_path`: the .fmu archive; `work_dir`: an empty private folder to extract into.
    // Throws InputError naming the archive and the entry/element.
    // `display` names the archive in messages (default: fmu_path; an .ssp member passes
    // "scenario.ssp: resources/A.fmu" so messages never show the temporary folder).
    // `budget`: the run's extraction budget (TempDir::budget()); null = a budget of its own.
    Fmu(const std::string& fmu_path, const std::string& work_dir, const std::string& display = {},
        ExtractionBudget* budget = nullptr);
    ~Fmu();
    Fmu(const Fmu&) = delete;
    Fmu& operator=(const Fmu&) = delete;

    const ModelDescription& md() const { return md_; }
    const Fmi2Api& api() const { return api_; }
    const std::string& display() const { return display_; }  // archive name for messages
    const std::string& resource_uri() const { return resource_uri_; }

private:
    std::string display_;
    std::string dir_;
    std::string resource_uri_;
    ModelDescription md_;
    void* handle_ = nullptr;
    Fmi2Api api_;
};

// file:///abs/path with RFC 3986 percent-encoding of everything but unreserved chars and '/'.
std::string file_uri(const std::string& abs_path);

}  // namespace rotorsim::master
