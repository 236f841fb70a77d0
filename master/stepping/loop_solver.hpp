#pragma once
// Solving an algebraic loop (a cycle through direct feedthrough) between co-simulation FMUs.
//
// Why the design is what it is (FMI 2.0 CS, section 4.2.4): in initialization mode the master
// may interleave fmi2Set and fmi2Get, so a loop at t0 is solved by iterating set/get on the
// loop's inputs (no step, no rollback). At a communication point after initialization
// ("slaveInitialized"/stepComplete) the standard forbids an fmi2Get after an fmi2Set without an
// fmi2DoStep in between: a CS FMU computes its outputs in fmi2DoStep, not in fmi2Get, so the
// set/get iteration of case (i) is not available there. What makes the loop consistent over a
// step is then to repeat the step: the unknowns u are the loop's inputs held over
// [t_i, t_{i+1}], one evaluation restores every member's FMU state saved at t_i
// (fmi2SetFMUstate), sets u, steps and reads the outputs at t_{i+1}, and the solver drives
// G(u) - u to zero, G(u) being what the connections deliver from those outputs. The row at
// t_{i+1} then has inputs equal to the connected outputs (an implicit coupling, like backward
// Euler). That needs canGetAndSetFMUstate on every member; without it the loop runs with a
// one-step delay after initialization (cosim.cpp says so in one line).
#include <functional>
#include <string>
#include <vector>

namespace rotorsim::master::stepping {

enum class LoopMethod { Newton, FixedPoint };

struct LoopOptions {
    LoopMethod method = LoopMethod::Newton;
    double tolerance = 1e-10;  // converged when |G(u)_k - u_k| <= tolerance * max(1, |u_k|) for every k
    int max_iterations = 100;  // Newton or fixed-point iterations (each costs 1 + n / 1 evaluations)
    double relaxation = 1.0;   // fixed point: u <- u + relaxation * (G(u) - u)
};

// g = G(u): apply u to the loop's inputs, compute (set/get, or restore + step + get) and return
// the values the connections now deliver to the same inputs.
using LoopEvaluation = std::function<void(const std::vector<double>& u, std::vector<double>& g)>;

struct LoopSolveStats {
    int iterations = 0;
    int evaluations = 0;
};

// Solves u = G(u) starting from `u` (updated in place). The last evaluation made is always at the
// returned u, so the FMUs are left in the state that belongs to the solution. Throws
// SimulationError "<where>: algebraic loop <names> did not converge at t=<t> ..." (one line,
// naming the unknowns and the residual) when it does not converge or the Newton matrix is singular.
// `jacobian` (may be null): the Newton matrix (n x n, row-major) to start from, if it has that
// size, and the last one used on return, so consecutive solves of one loop reuse it; a reused
// matrix is refreshed as soon as an iteration with it reduces the residual less than 100-fold.
LoopSolveStats solve_loop(std::vector<double>& u, const LoopEvaluation& eval, const LoopOptions& opt,
                          const std::string& where, const std::vector<std::string>& names, double t,
                          std::vector<double>* jacobian = nullptr);

// Scaled residual max_k |r_k| / max(1, |u_k|) (infinite if any is NaN).
double loop_residual(const std::vector<double>& u, const std::vector<double>& g);

}  // namespace rotorsim::master::stepping
