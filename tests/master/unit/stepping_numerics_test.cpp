// The numerics of the stepping algorithms on their own: the loop solver (Newton with a
// finite-difference Jacobian, relaxed fixed point) and the variable step's error control.
#include <gtest/gtest.h>

#include <cmath>

#include "master/fmu_instance.hpp"
#include "master/stepping/loop_solver.hpp"
#include "master/stepping/variable_step.hpp"

using namespace rotorsim::master;
using namespace rotorsim::master::stepping;

namespace {

// u = cos(u): the Dottie number.
const LoopEvaluation kCos = [](const std::vector<double>& u, std::vector<double>& g) { g[0] = std::cos(u[0]); };
const double kDottie = 0.7390851332151607;

TEST(LoopSolver, NewtonAndFixedPointSolveANonlinearLoop) {
    for (LoopMethod m : {LoopMethod::Newton, LoopMethod::FixedPoint}) {
        LoopOptions opt;
        opt.method = m;
        opt.tolerance = 1e-13;
        std::vector<double> u{0.0};
        LoopSolveStats st = solve_loop(u, kCos, opt, "x.ssd", {"A.u"}, 0.0);
        EXPECT_NEAR(u[0], kDottie, 1e-12);
        // Newton (fresh and reused matrices alternating here) against the plain iteration's
        // linear rate sin(0.739) = 0.67.
        if (m == LoopMethod::Newton) EXPECT_LE(st.evaluations, 12);
        else EXPECT_GT(st.evaluations, 60);
    }
}

TEST(LoopSolver, TheLastEvaluationIsAtTheSolution) {
    double last = -1;
    LoopEvaluation eval = [&](const std::vector<double>& u, std::vector<double>& g) {
        last = u[0];
        kCos(u, g);
    };
    std::vector<double> u{0.0};
    solve_loop(u, eval, LoopOptions{}, "x.ssd", {"A.u"}, 0.0);
    EXPECT_EQ(last, u[0]);  // the FMUs are left in the state of the accepted u
}

TEST(LoopSolver, AKeptJacobianSavesTheFiniteDifferencesOfTheNextSolve) {
    // A linear loop u = 0.5 v + 1, v = -0.8 u - 1 solved twice: the second solve reuses the matrix.
    LoopEvaluation lin = [](const std::vector<double>& u, std::vector<double>& g) {
        g[0] = 0.5 * u[1] + 1;
        g[1] = -0.8 * u[0] - 1;
    };
    std::vector<double> jac, u{0.0, 0.0};
    LoopSolveStats first = solve_loop(u, lin, LoopOptions{}, "x.ssd", {"A.u", "B.u"}, 0.0, &jac);
    EXPECT_NEAR(u[0], 0.5 / 1.4, 1e-12);
    EXPECT_EQ(jac.size(), 4u);
    u = {3.0, -2.0};
    LoopSolveStats second = solve_loop(u, lin, LoopOptions{}, "x.ssd", {"A.u", "B.u"}, 0.1, &jac);
    EXPECT_NEAR(u[0], 0.5 / 1.4, 1e-12);
    EXPECT_GE(first.evaluations, 4);    // 1 + 2 finite differences + 1
    EXPECT_LE(second.evaluations, 3);   // no finite differences
}

TEST(LoopSolver, AConsistentStartCostsOneEvaluation) {
    std::vector<double> u{kDottie};
    LoopOptions opt;
    opt.tolerance = 1e-10;
    LoopSolveStats st = solve_loop(u, kCos, opt, "x.ssd", {"A.u"}, 0.0);
    EXPECT_EQ(st.evaluations, 1);
    EXPECT_EQ(st.iterations, 0);
}

TEST(LoopSolver, RelaxationMakesADivergingFixedPointConverge) {
    // u = -1.5 u + 5 (fixed point 2): plain iteration diverges, relaxed by 0.4 it contracts (rate 0).
    LoopEvaluation eval = [](const std::vector<double>& u, std::vector<double>& g) { g[0] = -1.5 * u[0] + 5; };
    LoopOptions opt;
    opt.method = LoopMethod::FixedPoint;
    std::vector<double> u{0.0};
    EXPECT_THROW(solve_loop(u, eval, opt, "x.ssd", {"A.u"}, 0.0), SimulationError);
    opt.relaxation = 0.4;
    u = {0.0};
    solve_loop(u, eval, opt, "x.ssd", {"A.u"}, 0.0);
    EXPECT_NEAR(u[0], 2.0, 1e-12);
}

TEST(LoopSolver, FailuresNameTheLoopTheTimeAndTheResidual) {
    LoopEvaluation singular = [](const std::vector<double>& u, std::vector<double>& g) {
        g[0] = u[1] + 1;  // u0 = u1 + 1 and u1 = u0: no solution
        g[1] = u[0];
    };
    std::vector<double> u{0.0, 0.0};
    try {
        solve_loop(u, singular, LoopOptions{}, "x.ssd", {"B.u", "A.u"}, 0.25);
        FAIL() << "no exception";
    } catch (const SimulationError& e) {
        EXPECT_STREQ(e.what(), "x.ssd: algebraic loop (B.u, A.u) has a singular Newton matrix at t=0.25 (residual 1, "
                               "tolerance 1e-10, after 1 Newton iteration)");
    }
    LoopEvaluation nan = [](const std::vector<double>&, std::vector<double>& g) { g[0] = std::nan(""); };
    std::vector<double> v{0.0};
    LoopOptions fp;
    fp.method = LoopMethod::FixedPoint;
    EXPECT_THROW(solve_loop(v, nan, fp, "x.ssd", {"A.u"}, 0.0), SimulationError);
}

TEST(StepControl, ErrorIsMixedAbsoluteAndRelative) {
    StepControl c;
    c.tolerance = 1e-3;
    c.min_step = 1e-4;
    c.max_step = 1;
    EXPECT_DOUBLE_EQ(c.error({0.0}, {5e-4}), 0.5);          // |y| < 1: absolute
    EXPECT_NEAR(c.error({100.0}, {100.05}), 0.05 / (1e-3 * 100.05), 1e-9);  // relative
    EXPECT_TRUE(std::isinf(c.error({0.0}, {std::nan("")})));
}

TEST(StepControl, NextStepFollowsTheSecondOrderLocalError) {
    StepControl c;
    c.tolerance = 1e-3;
    c.min_step = 1e-4;
    c.max_step = 1;
    EXPECT_DOUBLE_EQ(c.next(0.1, 4.0), 0.1 * 0.9 / 2);  // err ~ h^2: h * 0.9 / sqrt(err)
    EXPECT_DOUBLE_EQ(c.next(0.1, 0.0), 0.2);            // at most doubled
    EXPECT_DOUBLE_EQ(c.next(0.1, 1e6), 0.02);           // at least a fifth
    EXPECT_DOUBLE_EQ(c.next(0.9, 0.01), 1.0);           // within max_step
    EXPECT_DOUBLE_EQ(c.next(2e-4, 1e6), 1e-4);          // within min_step
}

}  // namespace
