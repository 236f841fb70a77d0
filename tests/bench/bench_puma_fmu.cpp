// Real-time factor of Puma.fmu (15 blade segments, 200 azimuth steps per revolution, 0.01 s
// communication step) through its C ABI, as an importer runs it, against the same model
// integrated natively in this process (the reference: what the FMU layer costs on top), and the
// cost of one derivative evaluation along the same flight (and at bench_helicopter_eval's
// hover-like state). Issue 17 goals: at least 300x real time
// on one core, at most 0.6 us per evaluation. The flight: trimmed level flight at 40 m/s with the
// trimmed controls held (the FMU's start). Every vehicle: bench_vehicle_fmu.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "vehicle_runs.hpp"

using namespace rotorsim;
using namespace rotorsim::bench;

int main() {
    constexpr double kStep = 0.01, kSeconds = 20.0, kGoal = 300.0, kEvaluationGoal = 0.6e-6;
    const BenchVehicle& puma = bench_vehicles().front();
    RunResult best_fmu, best_native;
    for (int r = 0; r < 3; ++r) {  // best of three: the machine is shared
        const RunResult f = fmu_run(puma, {kSeconds, kStep, false});
        if (!f.ok) {
            std::printf("%s\n", f.error.c_str());
            return 1;
        }
        if (f.realtime_factor > best_fmu.realtime_factor) best_fmu = f;
        const RunResult n = native_run(puma, {kSeconds, kStep, false});
        if (n.realtime_factor > best_native.realtime_factor) best_native = n;
    }
    auto m = make_native(puma);
    const auto settings = integration_settings(*m, kStep);
    const auto states = flight_states(*m, 0.2);
    double evaluation = 1e30;
    for (int r = 0; r < 3; ++r) evaluation = std::min(evaluation, seconds_per_evaluation(*m, states));
    // bench_helicopter_eval's state: the untrimmed start with collective 0.26, tail collective 0.15 rad.
    vehicle::RotorcraftModel hover_model(vehicle::builtin_configuration("puma"));
    hover_model.control("collective") = 0.26;
    hover_model.control("tail_collective") = 0.15;
    hover_model.contact_mode = 0;
    hover_model.initialize(0);
    std::vector<std::vector<double>> hover_state(1, std::vector<double>(hover_model.state_size()));
    hover_model.initial_state(hover_state[0]);
    double hover = 1e30;
    for (int r = 0; r < 3; ++r) hover = std::min(hover, seconds_per_evaluation(hover_model, hover_state));
    std::printf("Puma.fmu, %d segments, %s, %g s of trimmed flight at %g m/s:\n",
                m->parameter("main_rotor.segments").integer, settings.text.c_str(), kSeconds, puma.trim_speed);
    std::printf("  through the FMI C ABI : %7.1f x real time\n", best_fmu.realtime_factor);
    std::printf("  native model (ref)    : %7.1f x real time\n", best_native.realtime_factor);
    std::printf("  FMU / native          : %7.3f\n", best_fmu.realtime_factor / best_native.realtime_factor);
    std::printf("  derivative evaluation : %7.3f us along the flight (%zu states); %.3f us at bench_helicopter_eval's "
                "hover-like state\n", 1e6 * evaluation, states.size(), 1e6 * hover);
    std::printf("  goal (issue 17)       : %7.1f x real time -> %s; <= %.1f us per evaluation -> %s along the flight, "
                "%s hover-like\n", kGoal, best_fmu.realtime_factor >= kGoal ? "met" : "NOT met", 1e6 * kEvaluationGoal,
                evaluation <= kEvaluationGoal ? "met" : "NOT met", hover <= kEvaluationGoal ? "met" : "NOT met");
    return 0;
}
