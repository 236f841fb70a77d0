#pragma once
// Fixed-step co-simulation of a Scenario: instantiation and initialization in the order the
// FMI 2.0 standard prescribes (fmi2-cs-facts.md section 12), then communication steps on the
// grid t_i = t0 + i*h (never accumulated, so no drift), Gauss-Seidel or Jacobi.
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "master/result_writer.hpp"
#include "master/run_guard.hpp"
#include "master/scenario.hpp"

namespace rotorsim::master {

class TestInputs;  // test_inputs.hpp

enum class Algorithm { GaussSeidel, Jacobi };

struct RunOptions {
    double start = 0, stop = 0, step = 0;
    Algorithm algorithm = Algorithm::GaussSeidel;
    bool log_debug = false;  // --log: loggingOn and all categories
    bool progress = false;   // progress line on stderr
    bool refuse_loops = false;
    bool isolate = false;                 // --isolate: every instance in a worker process of its own
    std::optional<double> step_timeout;  // --step-timeout seconds per FMI call (used by --isolate)
    const std::atomic<bool>* interrupted = nullptr;  // set from a signal handler: stop cleanly
    CallWatch* call_watch = nullptr;  // told of every FMU call: names the call a signal or timeout ends
    const TestInputs* test_inputs = nullptr;  // --events/--input: values set at each communication point
};

struct RunResult {
    std::size_t steps = 0;       // communication steps completed
    double end_time = 0;         // time of the last row written
    bool ended_by_fmu = false;   // an FMU returned Discard + terminated (a normal early end)
    std::string note;            // why it ended early, for the user
};

// Runs `s`, handing one row per communication point to `out` (or none if out is null; decimation
// by --output-interval is the writer's job, see output_interval.hpp).
// Throws SimulationError/InputError; rows already written stay in `out`.
RunResult run_scenario(Scenario& s, const RunOptions& opt, ResultWriter* out);

// Number of steps for [start, stop] with step h; throws InputError naming `file` if
// stop - start is not a whole number of steps (within 1e-9 relative).
std::size_t step_count(double start, double stop, double h, const std::string& file);

}  // namespace rotorsim::master
