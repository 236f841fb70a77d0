// Every bench vehicle's FMU (bench_vehicles.hpp) through its C ABI against the same vehicle
// integrated natively in this process: real-time factor on one core, best of three, 20 s of
// trimmed flight at the vehicle's bench speed with its default integration settings (printed), and
// whether the FMU and the native run end in the same state.
// Usage: bench_vehicle_fmu [--vehicle NAME] [--tsv] [--digest]
//   --tsv     one tab-separated row per vehicle (label, FMU x real time, native x real time,
//             FMU/native, settings) for tests/bench/summary.sh
//   --digest  instead of timing: a bitwise fingerprint of 2 s with a doublet on every control (FMU
//             outputs and native states after every step), to check that a change to the stepping
//             leaves every trajectory bitwise identical (compare the lines before and after)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "vehicle_runs.hpp"

using namespace rotorsim;
using namespace rotorsim::bench;

namespace {

constexpr double kStep = 0.01, kSeconds = 20.0;

std::string agreement(const RunResult& a, const RunResult& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.rigid_body.size(); ++i) worst = std::max(worst, std::abs(a.rigid_body[i] - b.rigid_body[i]));
    if (worst == 0.0) return "bitwise equal";
    char text[64];
    std::snprintf(text, sizeof text, "differ by up to %.3g", worst);
    return text;
}

int run(const BenchVehicle& v, bool tsv, bool digest) {
    if (const std::string why = missing(v); !why.empty()) {
        if (tsv) std::printf("%s\t-\t-\t-\t%s\n", v.label, why.c_str());
        else std::printf("%s: %s\n", v.label, why.c_str());
        return 0;
    }
    const auto settings = integration_settings(*make_native(v), kStep);
    if (digest) {
        const RunOptions o{2.0, kStep, true};
        const RunResult f = fmu_run(v, o), n = native_run(v, o);
        if (!f.ok) { std::printf("%s: %s\n", v.label, f.error.c_str()); return 1; }
        std::printf("%s digest (2 s doublet, %s): FMU outputs %016llx, native states %016llx, FMU vs native end state %s; "
                    "native: %zu of %zu steps reused the output evaluation\n",
                    v.label, settings.text.c_str(), static_cast<unsigned long long>(f.digest),
                    static_cast<unsigned long long>(n.digest), agreement(f, n).c_str(), n.reuses, n.steps);
        return 0;
    }
    RunResult best_fmu, best_native;
    for (int r = 0; r < 3; ++r) {  // best of three: the machine is shared
        const RunResult f = fmu_run(v, {kSeconds, kStep, false});
        if (!f.ok) { std::printf("%s: %s\n", v.label, f.error.c_str()); return 1; }
        if (f.realtime_factor > best_fmu.realtime_factor) best_fmu = f;
        const RunResult n = native_run(v, {kSeconds, kStep, false});
        if (n.realtime_factor > best_native.realtime_factor) best_native = n;
    }
    const double ratio = best_fmu.realtime_factor / best_native.realtime_factor;
    if (tsv) {
        std::printf("%s\t%.1f\t%.1f\t%.3f\t%s\n", v.label, best_fmu.realtime_factor, best_native.realtime_factor, ratio,
                    settings.text.c_str());
        return 0;
    }
    std::printf("%s.fmu, %s, %g s of trimmed flight at %g m/s, best of 3:\n", v.fmu, settings.text.c_str(), kSeconds,
                v.trim_speed);
    std::printf("  through the FMI C ABI %7.1f x real time, native %7.1f x, FMU / native %.3f; end states %s\n",
                best_fmu.realtime_factor, best_native.realtime_factor, ratio, agreement(best_fmu, best_native).c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    bool tsv = false, digest = false;
    std::string only;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--tsv")) tsv = true;
        else if (!std::strcmp(argv[i], "--digest")) digest = true;
        else if (!std::strcmp(argv[i], "--vehicle") && i + 1 < argc) only = argv[++i];
        else {
            std::fprintf(stderr, "bench_vehicle_fmu: unknown argument '%s' (--vehicle NAME, --tsv, --digest)\n", argv[i]);
            return 1;
        }
    }
    int status = 0, matched = 0;
    for (const auto& v : bench_vehicles()) {
        if (!only.empty() && only != v.label) continue;
        ++matched;
        status |= run(v, tsv, digest);
        std::fflush(stdout);
    }
    if (!only.empty() && matched == 0) {
        std::fprintf(stderr, "bench_vehicle_fmu: --vehicle %s is not in tests/bench/bench_vehicles.hpp\n", only.c_str());
        return 1;
    }
    return status;
}
