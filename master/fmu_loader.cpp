#include "master/fmu_loader.hpp"

#include <cctype>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <set>

#include <dirent.h>
#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include "master/zip_extract.hpp"

#ifndef ROTORSIM_SOURCE_SCHEMA_DIR
#error "ROTORSIM_SOURCE_SCHEMA_DIR must name master/schemas in the source tree"
#endif

namespace rotorsim::master {
namespace {

bool is_dir(const std::string& p) {
    struct stat st{};
    return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}
bool is_file(const std::string& p) {
    struct stat st{};
    return lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string list_dir(const std::string& p) {
    std::string out;
    if (DIR* d = opendir(p.c_str())) {
        while (dirent* e = readdir(d)) {
            std::string n = e->d_name;
            if (n == "." || n == "..") continue;
            out += (out.empty() ? "" : ", ") + n;
        }
        closedir(d);
    }
    return out.empty() ? "nothing" : out;
}

}  // namespace

std::string schema_dir() {
    if (const char* env = std::getenv("ROTORSIM_SCHEMA_DIR"); env && *env) return env;
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = '\0';
        std::string dir(exe);
        dir = dir.substr(0, dir.find_last_of('/'));
        std::string installed = dir + "/../share/rotorsim/schemas";
        if (is_dir(installed + "/fmi2")) return installed;
    }
    return ROTORSIM_SOURCE_SCHEMA_DIR;
}

std::string file_uri(const std::string& abs_path) {
    static const char* hex = "0123456789ABCDEF";
    std::string out = "file://";
    for (unsigned char c : abs_path) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
            out += static_cast<char>(c);
        } else {
            out += '%';
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return out;
}

Fmu::Fmu(const std::string& fmu_path, const std::string& work_dir, const std::string& display,
         ExtractionBudget* budget)
    : display_(display.empty() ? fmu_path : display), dir_(work_dir) {
    if (!is_file(fmu_path)) {
        struct stat st{};
        throw InputError(display_ + ": " + (stat(fmu_path.c_str(), &st) != 0 ? "no such file" : "not a regular file"));
    }
    if (budget) extract_zip(fmu_path, dir_, display_, *budget);
    else extract_zip(fmu_path, dir_, display_);

    const std::string md_path = dir_ + "/modelDescription.xml";
    if (!is_file(md_path)) throw InputError(display_ + ": modelDescription.xml: missing at the archive root");
    md_ = parse_model_description(md_path, schema_dir() + "/fmi2/fmi2ModelDescription.xsd",
                                  display_ + ": modelDescription.xml");
    if (!md_.co_simulation)
        throw InputError(display_ + ": modelDescription.xml: CoSimulation: missing (this master runs only "
                                    "co-simulation FMUs)");
    if (md_.co_simulation->needs_execution_tool)
        throw InputError(display_ + ": modelDescription.xml: CoSimulation: needsExecutionTool=\"true\" is not "
                                    "supported");

    const std::string& id = md_.co_simulation->model_identifier;
    const std::string bin_dir = dir_ + "/binaries/linux64";
    const std::string so = bin_dir + "/" + id + ".so";
    if (!is_file(so)) {
        std::string have = is_dir(bin_dir) ? list_dir(bin_dir) : "no binaries/linux64 folder";
        throw InputError(display_ + ": binaries/linux64/" + id + ".so: missing (modelIdentifier \"" + id +
                         "\"; found " + have + ")");
    }

    so_path_ = so;
    so_entry_ = "binaries/linux64/" + id + ".so";

    std::string res = dir_ + "/resources";
    resource_uri_ = file_uri(res);
}

Fmu::~Fmu() = default;

void Fmu::load_library() const {
    if (!lib_) lib_ = std::make_unique<Fmi2Library>(so_path_, display_, so_entry_);
}

Fmi2Library::Fmi2Library(const std::string& so, const std::string& display, const std::string& entry) {
    const std::string where = display + ": " + entry;
    // RTLD_LOCAL keeps two FMUs' symbols from interposing each other; RTLD_NOW surfaces a
    // missing dependency here, with a message, instead of as a crash in the middle of a step.
    dlerror();
    handle_ = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) {
        const char* e = dlerror();
        std::string why = e ? e : "unknown error";
        // dlerror names the temporary path; the archive entry is what the user can act on.
        auto pos = why.find(so);
        if (pos != std::string::npos) why.replace(pos, so.size(), entry);
        throw InputError(where + ": cannot load: " + why);
    }
    auto resolve = [&](auto& slot, const char* name) {
        dlerror();
        void* sym = dlsym(handle_, name);
        if (!sym)
            throw InputError(where + ": missing function " + name +
                             " (an FMI 2.0 co-simulation FMU must export all 34)");
        slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(sym);
    };
    try {
#define ROTORSIM_RESOLVE(f) resolve(api_.f, "fmi2" #f)
        ROTORSIM_RESOLVE(GetTypesPlatform);
        ROTORSIM_RESOLVE(GetVersion);
        ROTORSIM_RESOLVE(SetDebugLogging);
        ROTORSIM_RESOLVE(Instantiate);
        ROTORSIM_RESOLVE(FreeInstance);
        ROTORSIM_RESOLVE(SetupExperiment);
        ROTORSIM_RESOLVE(EnterInitializationMode);
        ROTORSIM_RESOLVE(ExitInitializationMode);
        ROTORSIM_RESOLVE(Terminate);
        ROTORSIM_RESOLVE(Reset);
        ROTORSIM_RESOLVE(GetReal);
        ROTORSIM_RESOLVE(GetInteger);
        ROTORSIM_RESOLVE(GetBoolean);
        ROTORSIM_RESOLVE(GetString);
        ROTORSIM_RESOLVE(SetReal);
        ROTORSIM_RESOLVE(SetInteger);
        ROTORSIM_RESOLVE(SetBoolean);
        ROTORSIM_RESOLVE(SetString);
        ROTORSIM_RESOLVE(GetFMUstate);
        ROTORSIM_RESOLVE(SetFMUstate);
        ROTORSIM_RESOLVE(FreeFMUstate);
        ROTORSIM_RESOLVE(SerializedFMUstateSize);
        ROTORSIM_RESOLVE(SerializeFMUstate);
        ROTORSIM_RESOLVE(DeSerializeFMUstate);
        ROTORSIM_RESOLVE(GetDirectionalDerivative);
        ROTORSIM_RESOLVE(SetRealInputDerivatives);
        ROTORSIM_RESOLVE(GetRealOutputDerivatives);
        ROTORSIM_RESOLVE(DoStep);
        ROTORSIM_RESOLVE(CancelStep);
        ROTORSIM_RESOLVE(GetStatus);
        ROTORSIM_RESOLVE(GetRealStatus);
        ROTORSIM_RESOLVE(GetIntegerStatus);
        ROTORSIM_RESOLVE(GetBooleanStatus);
        ROTORSIM_RESOLVE(GetStringStatus);
#undef ROTORSIM_RESOLVE
        const char* version = api_.GetVersion();
        if (!version || std::strcmp(version, "2.0") != 0)
            throw InputError(where + ": fmi2GetVersion() returned \"" +
                             (version ? version : "(null)") + "\", expected \"2.0\"");
        const char* platform = api_.GetTypesPlatform();
        if (!platform || std::strcmp(platform, "default") != 0)
            throw InputError(where + ": fmi2GetTypesPlatform() returned \"" +
                             (platform ? platform : "(null)") + "\", expected \"default\"");
    } catch (...) {
        dlclose(handle_);
        handle_ = nullptr;
        throw;
    }
}

Fmi2Library::~Fmi2Library() {
    if (handle_) dlclose(handle_);
}

}  // namespace rotorsim::master
