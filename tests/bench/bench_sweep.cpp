// 100 ship landings (scenarios/ship_landing.ssp at sea state 3, a different wave seed each, 190 s
// simulated) through `rotorsim-master sweep`, with --jobs 2 against --jobs 1 in the same process:
// the wall-clock ratio is what the local worker pool buys on the machine (issue 14 goal: at least
// 1.8x on 2 cores). The summaries of both must be identical (the runs do not depend on the pool).
// BENCH_SWEEP_RUNS=N changes the number of landings (default 100; about 4 min at --jobs 1).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

double sweep(int jobs, int runs, const std::string& out) {
    const std::string cmd = std::string(BENCH_MASTER) + " sweep " + BENCH_SSP + " --samples " + std::to_string(runs) +
                            " --seed 1 --seed-param ship.seed --no-progress --jobs " + std::to_string(jobs) +
                            " --metric 't_td=time_when(heli.contact_force > 0)' -o " + out +
                            " -- --set ship.sea_state=3 2> " + out + ".log";
    const auto t0 = std::chrono::steady_clock::now();
    if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "bench_sweep: the sweep failed (%s, see %s.log)\n", cmd.c_str(), out.c_str());
        std::exit(1);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main() {
    int runs = 100;
    if (const char* n = std::getenv("BENCH_SWEEP_RUNS")) runs = std::max(1, std::atoi(n));
    const double one = sweep(1, runs, "sweep_bench_jobs1.csv");
    const double two = sweep(2, runs, "sweep_bench_jobs2.csv");
    const bool same = read_file("sweep_bench_jobs1.csv") == read_file("sweep_bench_jobs2.csv");
    const double ratio = one / two;
    std::printf("sweep of %d ship landings (190 s each): --jobs 1 %.1f s, --jobs 2 %.1f s wall clock: %.2fx "
                "(goal: at least 1.8x on 2 cores) %s; summaries %s; %.0f simulated s per wall s at --jobs 2\n",
                runs, one, two, ratio, ratio >= 1.8 ? "OK" : "BELOW GOAL", same ? "identical" : "DIFFER",
                190.0 * runs / two);
    return same ? 0 : 1;
}
