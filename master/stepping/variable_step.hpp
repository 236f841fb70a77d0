#pragma once
// Error control of the variable communication step (--variable-step). Each step from t is taken
// twice from the same saved FMU states: once as one step of h, once as two of h/2. The coupling
// error of a communication step (inputs held over the step) is O(h^2) locally, so the
// difference of the two results estimates the error of the coarse one and, to first order,
// bounds that of the fine one, which is the one kept. The step is accepted when
//   max_k |fine_k - coarse_k| / (tolerance * max(1, |fine_k|)) <= 1
// over every Real value the master reads (coupled outputs and recorded columns); otherwise the
// states are restored (fmi2SetFMUstate) and the step retried with a smaller h.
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

}  // namespace rotorsim::master::stepping
