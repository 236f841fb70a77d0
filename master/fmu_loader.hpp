#pragma once
// Opening one FMU: extract it into a private folder, check the layout and the modelDescription
// (schema and FMI rules); loading binaries/linux64/<modelIdentifier>.so (dlopen, all 34 fmi2
// functions, version and platform checked) is a separate step, Fmi2Library, because with
// --isolate only the worker process may run the library's code. Knows nothing of instances or
// of systems.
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

// One FMU binary loaded into this process: dlopen'ed, all 34 functions resolved,
// fmi2GetVersion() == "2.0" and fmi2GetTypesPlatform() == "default" checked. The one place that
// runs an FMU's library code before fmi2Instantiate, used by the in-process path (Fmu::api) and
// by the --isolate worker alike. Throws InputError "<display>: <entry>: <what>".
class Fmi2Library {
public:
    // `so_path`: the extracted file; `display` and `entry` ("binaries/linux64/X.so") name it in
    // messages (never the temporary path).
    Fmi2Library(const std::string& so_path, const std::string& display, const std::string& entry);
    ~Fmi2Library();
    Fmi2Library(const Fmi2Library&) = delete;
    Fmi2Library& operator=(const Fmi2Library&) = delete;
    const Fmi2Api& api() const { return api_; }

private:
    void* handle_ = nullptr;
    Fmi2Api api_;
};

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
    const std::string& display() const { return display_; }  // archive name for messages
    const std::string& resource_uri() const { return resource_uri_; }
    const std::string& library_path() const { return so_path_; }    // the extracted .so
    const std::string& library_entry() const { return so_entry_; }  // "binaries/linux64/X.so"

    // Loads the library into this process (Fmi2Library) unless it is loaded already; throws
    // InputError. The CLI calls it right after reading the scenario so a broken binary is
    // reported before any output exists; --isolate never calls it (the worker loads instead).
    void load_library() const;
    // The loaded functions; loads the library first if needed.
    const Fmi2Api& api() const {
        if (!lib_) load_library();
        return lib_->api();
    }

private:
    std::string display_;
    std::string dir_;
    std::string resource_uri_;
    std::string so_path_, so_entry_;
    ModelDescription md_;
    mutable std::unique_ptr<Fmi2Library> lib_;  // loading on first use does not change what the Fmu is
};

// file:///abs/path with RFC 3986 percent-encoding of everything but unreserved chars and '/'.
std::string file_uri(const std::string& abs_path);

}  // namespace rotorsim::master
