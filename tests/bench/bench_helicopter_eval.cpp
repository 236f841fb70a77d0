// Cost of one full-vehicle derivative evaluation (RotorcraftModel::derivatives) of the built-in
// Puma in hover-like conditions (collective 0.26 rad, tail collective 0.15 rad, no ground contact),
// and of the main rotor alone (MainRotor::loads + state_derivatives on the same state). Reports
// microseconds per evaluation and the implied real-time factor on one core for RK4 (4 evaluations
// per step) at the model's azimuth_steps (default 200) steps per rotor revolution, as the FMU cuts
// its 0.01 s communication steps.
// The "Time" column is microseconds per evaluation; x_realtime is the real-time factor (Google
// Benchmark prints it as a rate, "/s"). Usage: bench_helicopter_eval [--benchmark_repetitions=N ...]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <numbers>
#include <vector>

#include "ode/fixed_steps.hpp"
#include "vehicle/components/blade_element_rotor.hpp"
#include "vehicle/rotorcraft_model.hpp"

namespace {

using rotorsim::vehicle::RotorcraftModel;

RotorcraftModel make_puma() {
    RotorcraftModel m(rotorsim::vehicle::builtin_configuration("puma"));
    m.control("collective") = 0.26;
    m.control("tail_collective") = 0.15;
    m.contact_mode = 0;
    m.initialize(0);
    return m;
}

// Derivative evaluations per simulated second as Puma.fmu takes them at 0.01 s communication
// steps: RK4 cuts each into fixed_step_count equal steps of at most 2 pi / (Omega N), 4 evaluations
// each (the output evaluation serves the next step's first stage; tests/bench/vehicle_runs.cpp).
double evaluations_per_second(const RotorcraftModel& m) {
    constexpr double communication_step = 0.01;
    return 4.0 * static_cast<double>(rotorsim::ode::fixed_step_count(0.0, communication_step, m.fixed_step())) /
           communication_step;
}

void BM_PumaDerivatives(benchmark::State& st) {
    const RotorcraftModel m = make_puma();
    std::vector<double> x(m.state_size()), xdot(m.state_size());
    m.initial_state(x);
    for (auto _ : st) {
        m.derivatives(0.0, x, xdot);
        benchmark::DoNotOptimize(xdot.data());
        benchmark::ClobberMemory();
    }
    // Real-time factor on one core = 1 s / (evaluations per simulated second x time per evaluation).
    st.counters["x_realtime"] = benchmark::Counter(1.0 / evaluations_per_second(m),
                                                   benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PumaDerivatives)->Unit(benchmark::kMicrosecond);

void BM_PumaMainRotor(benchmark::State& st) {
    const RotorcraftModel m = make_puma();
    std::vector<double> x(m.state_size()), xdot(m.state_size());
    m.initial_state(x);
    // The rotor's inputs as the vehicle builds them (one evaluation gives the air state).
    const rotorsim::vehicle::AirframeState air = m.evaluate(x, xdot).air;
    const std::size_t k = m.component_index("main_rotor");
    const rotorsim::rotor::MainRotor rotor(
        static_cast<const rotorsim::vehicle::BladeElementRotor&>(m.component(k)).rotor().parameters());
    const std::size_t nr = rotor.state_count();
    const std::span<const double> xr(x.data() + m.state_offset(k), nr);
    const std::span<double> xdr(xdot.data() + m.state_offset(k), nr);
    const auto channels = m.channels(k);  // collective, longitudinal_cyclic, lateral_cyclic
    const rotorsim::rotor::MainRotorControls u{channels[0], channels[1], channels[2]};
    const Eigen::Vector3d omega_dot(xdot[3], xdot[4], xdot[5]);
    for (auto _ : st) {
        const rotorsim::rotor::MainRotorLoads l = rotor.loads(xr, u, air);
        rotor.state_derivatives(xr, l, omega_dot, xdr);
        benchmark::DoNotOptimize(xdot.data());
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_PumaMainRotor)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    {
        RotorcraftModel m = make_puma();
        std::printf("Puma: %d segments, %d azimuth steps/rev, RK4 at 0.01 s communication steps -> %.0f "
                    "derivative evaluations per simulated second; 300x real time needs <= %.3f us per evaluation\n",
                    m.parameter("main_rotor.segments").integer, m.azimuth_steps, evaluations_per_second(m),
                    1e6 / (300.0 * evaluations_per_second(m)));
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
