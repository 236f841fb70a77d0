// The main job's wall-clock time: scenarios/ship_landing.ssp (190 s: Puma.fmu, SycosPilot.fmu,
// Actuators, Gps, Navigation, ShipMotion at 0.01 s) through rotorsim-master, best of three runs,
// and its real-time factor. Issue 6 goal: the whole approach in under 5 s on the CI machine.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

int main() {
    const std::string cmd = std::string(BENCH_MASTER) + " run " + BENCH_SSP +
                            " --no-progress --output ship_landing_bench.csv 2> ship_landing_bench.log";
    double best = 1e30;
    for (int i = 0; i < 3; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const int status = std::system(cmd.c_str());
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (status != 0) {
            std::fprintf(stderr, "bench_ship_landing: the run failed (%s, see ship_landing_bench.log)\n", cmd.c_str());
            return 1;
        }
        if (s < best) best = s;
    }
    const double simulated = 190.0;
    std::printf("ship_landing (190 s simulated, master + 6 FMUs + result CSV): best of 3 %.2f s wall clock, "
                "%.0fx real time (goal: under 5 s) %s\n",
                best, simulated / best, best < 5.0 ? "OK" : "ABOVE GOAL");
    return 0;
}
