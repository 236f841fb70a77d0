#pragma once
// Error control of the variable communication step (--variable-step). Each step from t is taken
// twice from the same saved FMU states: once as one step of h, once as two of h/2. The coupling
// error of a communication step (inputs held over the step) is O(h^2) locally, so the
// difference of the two results estimates the error of the coarse one and, to first order,
// bounds that of the fine one, which is the one kept. The step is accepted when
//   max_k |fine_k - coarse_k| / (tolerance * max(1, |fine_k|)) <= 1
// over every Real value the master reads (coupled outputs and recorded columns); otherwise the
// states are restored (fmi2SetFMUstate) and the step retried with a smaller h.
#include <cstddef>
#include <functional>
#include <vector>

namespace rotorsim::master::stepping {

struct StepControl {
    double tolerance = 1e-6;
    double min_step = 0, max_step = 0;

    // The scaled error of a step (<= 1: accept); infinite if a value is NaN.
    double error(const std::vector<double>& coarse, const std::vector<double>& fine) const;
    // The step to try next after a step of h with scaled error `err` (accepted or not): the
    // local error grows as h^2, so h * sqrt(1/err) would just meet the tolerance; 0.9 of it,
    // at most doubled, at least a fifth, within [min_step, max_step].
    double next(double h, double err) const;
};

enum class StepEnd { Complete, EndedAtEnd, EndedInside };  // an FMU may end the run in a step

// How the driver acts on the system (cosim.cpp provides these).
struct VariableStepSystem {
    std::function<void(double t)> save;     // every FMU state and read value at t
    std::function<void(double t)> restore;  // back to what save(t) kept
    std::function<StepEnd(double t, double t_end)> advance;  // one communication step of the system
    std::function<void(std::vector<double>&)> values;        // every Real value read, in a fixed order
    std::function<void(double t_end)> accepted;  // the step to t_end is kept: its row
    // An FMU ended the run in the step to t_end (its row is written if the step was completed).
    std::function<void(double t_end)> ended;
    std::function<void()> check_interrupt;
};

struct VariableStepStats {
    std::size_t accepted = 0, rejected = 0;
    std::size_t forced = 0;  // accepted at min_step with the error above the tolerance
    double shortest = 0, longest = 0;
};

// Steps from start to stop (the last step ends exactly at stop; no sliver shorter than
// min_step is left before it), the first one of h0 clamped to [min_step, max_step]. An FMU
// ending the run (fmi2Discard + terminated) ends it there, without the second opinion.
VariableStepStats run_variable_steps(const StepControl& ctl, double start, double stop, double h0,
                                     VariableStepSystem& sys);

}  // namespace rotorsim::master::stepping
