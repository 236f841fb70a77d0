#include "fmu_loader.hpp"

#include <dlfcn.h>
#include <zip.h>

#include <array>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace fs = std::filesystem;

namespace rotorsim::test {

namespace {

void unzip(const std::string& archive, const std::string& into) {
    int err = 0;
    zip_t* z = zip_open(archive.c_str(), ZIP_RDONLY, &err);
    if (!z) throw std::runtime_error("cannot open " + archive + " as a zip archive");
    const zip_int64_t n = zip_get_num_entries(z, 0);
    for (zip_int64_t i = 0; i < n; ++i) {
        const std::string name = zip_get_name(z, i, 0);
        if (name.find("..") != std::string::npos || name.front() == '/')
            throw std::runtime_error("unsafe entry " + name);
        const fs::path target = fs::path(into) / name;
        if (name.back() == '/') {
            fs::create_directories(target);
            continue;
        }
        fs::create_directories(target.parent_path());
        zip_file_t* f = zip_fopen_index(z, i, 0);
        if (!f) throw std::runtime_error("cannot read entry " + name);
        std::ofstream out(target, std::ios::binary);
        std::array<char, 65536> buf;
        zip_int64_t got;
        while ((got = zip_fread(f, buf.data(), buf.size())) > 0) out.write(buf.data(), got);
        zip_fclose(f);
    }
    zip_close(z);
}

void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
            fmi2String message, ...) {
    auto* log = static_cast<std::vector<LogRecord>*>(env);
    char buf[4096];
    va_list args;
    va_start(args, message);
    std::vsnprintf(buf, sizeof buf, message, args);
    va_end(args);
    log->push_back({instance ? instance : "", status, category ? category : "", buf});
}

}  // namespace

LoadedFmu::LoadedFmu(const std::string& fmu_path)
    : callbacks_{logger, std::calloc, std::free, nullptr, &log_} {
    char tmpl[] = "/tmp/rotorsim-fmutest-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    dir_ = tmpl;
    unzip(fmu_path, dir_);
    md_ = master::parse_model_description(dir_ + "/modelDescription.xml");
    if (!md_.co_simulation) throw std::runtime_error(fmu_path + ": no CoSimulation");
    handle_ = dlopen(binary_path().c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) throw std::runtime_error(std::string("dlopen failed: ") + dlerror());
#define ROTORSIM_RESOLVE(name)                                                                   \
    api_.name = reinterpret_cast<fmi2##name##TYPE*>(dlsym(handle_, "fmi2" #name));               \
    if (!api_.name) throw std::runtime_error("missing symbol fmi2" #name);
    ROTORSIM_FMI2_FUNCTIONS(ROTORSIM_RESOLVE)
#undef ROTORSIM_RESOLVE
}

LoadedFmu::~LoadedFmu() {
    if (handle_) dlclose(handle_);
    std::error_code ec;
    fs::remove_all(dir_, ec);
}

std::string LoadedFmu::binary_path() const {
    return dir_ + "/binaries/linux64/" + md_.co_simulation->model_identifier + ".so";
}

std::string LoadedFmu::resource_uri(bool triple_slash, bool trailing_slash) const {
    return std::string(triple_slash ? "file://" : "file:") + dir_ + "/resources" + (trailing_slash ? "/" : "");
}

fmi2Component LoadedFmu::instantiate(const std::string& name, bool logging_on, const std::string& guid,
                                     fmi2Type type) {
    const std::string uri = resource_uri();
    return api_.Instantiate(name.c_str(), type, (guid.empty() ? md_.guid : guid).c_str(), uri.c_str(), &callbacks_,
                            fmi2False, logging_on ? fmi2True : fmi2False);
}

std::string LoadedFmu::log_text() const {
    std::string s;
    for (const auto& r : log_) s += "[" + r.category + "] " + r.message + "\n";
    return s;
}

const master::ScalarVariable& LoadedFmu::variable(const std::string& name) const {
    const auto* v = md_.find(name);
    if (!v) throw std::runtime_error("no variable " + name);
    return *v;
}

fmi2ValueReference LoadedFmu::vr(const std::string& name) const { return variable(name).value_reference; }

Experiment default_experiment(const master::ModelDescription& md) {
    Experiment e;
    const auto& d = md.default_experiment;
    if (d.start_time) e.start = *d.start_time;
    if (d.stop_time) e.stop = *d.stop_time;
    if (d.step_size) e.step = *d.step_size;
    return e;
}

fmi2Status initialize(const Fmi2Api& api, fmi2Component c, const Experiment& e) {
    if (auto s = api.SetupExperiment(c, fmi2False, 0.0, e.start, fmi2False, 0.0); s != fmi2OK) return s;
    if (auto s = api.EnterInitializationMode(c); s != fmi2OK) return s;
    return api.ExitInitializationMode(c);
}

std::vector<std::vector<double>> run_steps(const Fmi2Api& api, fmi2Component c, double t0, double h, int steps,
                                           const std::vector<fmi2ValueReference>& outputs) {
    std::vector<std::vector<double>> rows;
    for (int i = 0; i < steps; ++i) {
        const double t = t0 + i * h;
        if (api.DoStep(c, t, h, fmi2True) != fmi2OK) throw std::runtime_error("fmi2DoStep failed at t = " + std::to_string(t));
        std::vector<double> row(outputs.size());
        if (!outputs.empty() && api.GetReal(c, outputs.data(), outputs.size(), row.data()) != fmi2OK)
            throw std::runtime_error("fmi2GetReal failed");
        rows.push_back(std::move(row));
    }
    return rows;
}

std::vector<fmi2ValueReference> real_output_vrs(const master::ModelDescription& md) {
    std::vector<fmi2ValueReference> v;
    for (const auto& x : md.variables)
        if (x.causality == "output" && x.type == "Real") v.push_back(x.value_reference);
    return v;
}

std::string command_output(const std::string& command) {
    std::unique_ptr<FILE, int (*)(FILE*)> p(popen(command.c_str(), "r"), pclose);
    if (!p) throw std::runtime_error("cannot run " + command);
    std::string out;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p.get())) > 0) out.append(buf, n);
    return out;
}

}  // namespace rotorsim::test
