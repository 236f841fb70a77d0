#include "master/direct_calls.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include "master/fmu_instance.hpp"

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

const fmi2CallbackFunctions* master_callbacks() {
    // The standard only guarantees the struct during fmi2Instantiate; a static one is safe
    // for FMUs that (wrongly) keep the pointer.
    static const fmi2CallbackFunctions callbacks{fmu_logger, fmu_calloc, fmu_free, nullptr, nullptr};
    return &callbacks;
}

}  // namespace rotorsim::master
