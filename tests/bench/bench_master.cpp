// Master overhead per communication step: the same FMU stepped (a) by a bare loop calling its C
// functions directly (DoStep + one Get per type of all outputs, nothing else) and (b) by the
// master's run loop (state-checked wrapper, buffers, grid, row formatting), and (c) the same
// run with --isolate (the FMU in a worker process, one socket round trip per FMI call). Reports
// each per step and the ratios, for the Feedthrough test FMU and, if it has been built,
// ShipMotion.fmu. This binary hosts the fmu-worker subcommand itself (the worker is the
// running executable re-executed).
// Usage: bench_master [extra.fmu ...]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "master/cosim.hpp"
#include "master/csv_writer.hpp"
#include "master/fmu_instance.hpp"
#include "master/fmu_worker.hpp"
#include "master/scenario.hpp"
#include "master/temp_dir.hpp"

using namespace rotorsim::master;
using Clock = std::chrono::steady_clock;

namespace {

void quiet_logger(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {}

// Bare loop: the least any importer must do per step for these outputs.
double bare_ns_per_step(const Fmu& fmu, double t0, double h, std::size_t steps) {
    const Fmi2Api& api = fmu.api();
    const auto& md = fmu.md();
    std::vector<fmi2ValueReference> vr[4];
    for (const auto& od : md.outputs) {
        const auto& v = md.variables[od.index - 1];
        int k = v.type == "Real" ? 0 : v.type == "Boolean" ? 2 : v.type == "String" ? 3 : 1;
        vr[k].push_back(v.value_reference);
    }
    std::vector<double> r(vr[0].size());
    std::vector<int> i(vr[1].size()), b(vr[2].size());
    std::vector<fmi2String> s(vr[3].size());
    static const fmi2CallbackFunctions cb{quiet_logger, calloc, free, nullptr, nullptr};
    fmi2Component c = api.Instantiate("bare", fmi2CoSimulation, md.guid.c_str(), fmu.resource_uri().c_str(), &cb,
                                      fmi2False, fmi2False);
    if (!c) throw std::runtime_error("bare: fmi2Instantiate failed");
    api.SetupExperiment(c, fmi2False, 0, t0, fmi2True, t0 + h * static_cast<double>(steps));
    api.EnterInitializationMode(c);
    api.ExitInitializationMode(c);
    auto start = Clock::now();
    for (std::size_t k = 0; k < steps; ++k) {
        double t = t0 + static_cast<double>(k) * h;
        double tn = t0 + static_cast<double>(k + 1) * h;
        if (api.DoStep(c, t, tn - t, fmi2True) > fmi2Warning) throw std::runtime_error("bare: fmi2DoStep failed");
        if (!vr[0].empty()) api.GetReal(c, vr[0].data(), vr[0].size(), r.data());
        if (!vr[1].empty()) api.GetInteger(c, vr[1].data(), vr[1].size(), i.data());
        if (!vr[2].empty()) api.GetBoolean(c, vr[2].data(), vr[2].size(), b.data());
        if (!vr[3].empty()) api.GetString(c, vr[3].data(), vr[3].size(), s.data());
    }
    double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    api.Terminate(c);
    api.FreeInstance(c);
    return ns / static_cast<double>(steps);
}

// `csv_path` empty: no result file. Rows go out with one write() each (so that a crash loses no
// completed row): "/dev/null" costs the formatting and the system call, a file in $TMPDIR also
// the page cache.
double master_ns_per_step(Scenario& s, double t0, double h, std::size_t steps, const std::string& csv_path,
                          bool isolate = false) {
    RunOptions opt;
    opt.isolate = isolate;
    opt.start = t0;
    opt.step = h;
    opt.stop = t0 + h * static_cast<double>(steps);
    CsvWriter w(csv_path.empty() ? "/dev/null" : csv_path);
    const bool csv = !csv_path.empty();
    auto start = Clock::now();
    run_scenario(s, opt, csv ? &w : nullptr);
    double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    return ns / static_cast<double>(steps);
}

void bench(const std::string& path, std::size_t steps) {
    if (!std::filesystem::exists(path)) {
        std::printf("%-28s not built, skipped (%s)\n", std::filesystem::path(path).filename().c_str(), path.c_str());
        return;
    }
    TempDir tmp;
    Scenario s = load_fmu_scenario(path, tmp);
    const auto& de = s.fmus[0]->md().default_experiment;
    double t0 = de.start_time.value_or(0.0);
    double h = de.step_size.value_or(1e-3);
    // Warm-up, then best of three, so page faults and frequency ramps do not count.
    bare_ns_per_step(*s.fmus[0], t0, h, steps / 10 + 1);
    const std::string file = tmp.path() + "/results.csv";
    // A round trip costs microseconds, not nanoseconds: fewer steps give the same precision.
    const std::size_t iso_steps = std::max<std::size_t>(steps / 20, 1000);
    double bare = 1e300, master = 1e300, master_csv = 1e300, master_file = 1e300, isolated = 1e300;
    for (int rep = 0; rep < 3; ++rep) {
        bare = std::min(bare, bare_ns_per_step(*s.fmus[0], t0, h, steps));
        master = std::min(master, master_ns_per_step(s, t0, h, steps, ""));
        master_csv = std::min(master_csv, master_ns_per_step(s, t0, h, steps, "/dev/null"));
        master_file = std::min(master_file, master_ns_per_step(s, t0, h, steps, file));
        isolated = std::min(isolated, master_ns_per_step(s, t0, h, iso_steps, "", true));
    }
    std::printf("%-28s %8zu steps  bare %9.1f ns/step  master %9.1f ns/step (x%.2f, +%.1f ns)  "
                "master+CSV %9.1f ns/step (x%.2f)  master+CSV file %9.1f ns/step (x%.2f)\n",
                std::filesystem::path(path).filename().c_str(), steps, bare, master, master / bare, master - bare,
                master_csv, master_csv / bare, master_file, master_file / bare);
    // Includes the worker's start and the library load, spread over the steps.
    std::printf("%-28s %8zu steps  --isolate %9.1f ns/step (x%.1f in-process master, +%.2f us/step)\n", "", iso_steps,
                isolated, isolated / master, (isolated - master) / 1000.0);
}

// What the crash-safe row writing costs by itself: one write() of a typical row to a file, against
// appending it to a memory buffer (what a writer that flushes every N rows does per row).
void bench_row_write() {
    TempDir tmp;
    const std::string path = tmp.path() + "/rows.csv";
    const std::string row(120, '1');
    const int n = 200000;
    double syscall_ns = 1e300, buffered_ns = 1e300;
    for (int rep = 0; rep < 3; ++rep) {
        {
            CsvWriter w(path);
            auto start = Clock::now();
            for (int i = 0; i < n; ++i) {
                w.begin_row(i);
                w.text(row);
                w.end_row();
            }
            syscall_ns = std::min(syscall_ns, std::chrono::duration<double, std::nano>(Clock::now() - start).count() / n);
        }
        std::string buffer;
        buffer.reserve(static_cast<std::size_t>(n) * 140);
        auto start = Clock::now();
        for (int i = 0; i < n; ++i) {
            fmt::format_to(std::back_inserter(buffer), "{},\"{}\"\n", i, row);
        }
        buffered_ns = std::min(buffered_ns, std::chrono::duration<double, std::nano>(Clock::now() - start).count() / n);
        if (buffer.size() == 1) std::printf("?");  // keep the buffer alive
    }
    std::printf("result row of 130 bytes          one write() per row %7.1f ns/row  in a memory buffer %7.1f ns/row "
                "(x%.2f)\n",
                syscall_ns, buffered_ns, syscall_ns / buffered_ns);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == kWorkerSubcommand) return fmu_worker_main(argc, argv);
    try {
        std::printf("rotorsim-master overhead per communication step (all outputs read every step)\n");
        bench(BENCH_TEST_FMU, 200000);
        bench(BENCH_SHIP_FMU, 20000);
        for (int i = 1; i < argc; ++i) bench(argv[i], 20000);
        bench_row_write();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_master: %s\n", e.what());
        return 1;
    }
    return 0;
}
