#include "master/stepping/loop_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "master/fmu_instance.hpp"

namespace rotorsim::master::stepping {
namespace {

std::string join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
    return out;
}

// Solves a x = b in place (Gaussian elimination, partial pivoting); false if a is singular
// relative to its largest entry (the Jacobian of a loop of gains with a*c = 1 is exactly that).
bool solve_linear(std::vector<double>& a, std::vector<double>& b, std::size_t n) {
    double scale = 0;
    for (double v : a) scale = std::max(scale, std::abs(v));
    if (!(scale > 0) || !std::isfinite(scale)) return false;
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t p = k;
        for (std::size_t i = k + 1; i < n; ++i)
            if (std::abs(a[i * n + k]) > std::abs(a[p * n + k])) p = i;
        if (std::abs(a[p * n + k]) <= 1e-12 * scale) return false;
        if (p != k) {
            for (std::size_t j = 0; j < n; ++j) std::swap(a[k * n + j], a[p * n + j]);
            std::swap(b[k], b[p]);
        }
        for (std::size_t i = k + 1; i < n; ++i) {
            double f = a[i * n + k] / a[k * n + k];
            for (std::size_t j = k; j < n; ++j) a[i * n + j] -= f * a[k * n + j];
            b[i] -= f * b[k];
        }
    }
    for (std::size_t k = n; k-- > 0;) {
        double s = b[k];
        for (std::size_t j = k + 1; j < n; ++j) s -= a[k * n + j] * b[j];
        b[k] = s / a[k * n + k];
    }
    return true;
}

}  // namespace

double loop_residual(const std::vector<double>& u, const std::vector<double>& g) {
    double r = 0;
    for (std::size_t k = 0; k < u.size(); ++k) {
        double e = std::abs(g[k] - u[k]) / std::max(1.0, std::abs(u[k]));
        if (std::isnan(e)) return std::numeric_limits<double>::infinity();
        r = std::max(r, e);
    }
    return r;
}

LoopSolveStats solve_loop(std::vector<double>& u, const LoopEvaluation& eval, const LoopOptions& opt,
                          const std::string& where, const std::vector<std::string>& names, double t,
                          std::vector<double>* jacobian) {
    const std::size_t n = u.size();
    LoopSolveStats st;
    std::vector<double> g(n), gp(n), up(n), jac, lu, rhs;
    auto evaluate = [&](const std::vector<double>& x, std::vector<double>& out) {
        ++st.evaluations;
        eval(x, out);
    };
    auto failure = [&](const std::string& why) {
        return SimulationError(fmt::format("{}: algebraic loop ({}) {} at t={} (residual {:.3g}, tolerance {:g}, "
                                           "after {} {} iteration{})",
                                           where, join(names), why, t, loop_residual(u, g), opt.tolerance,
                                           st.iterations, opt.method == LoopMethod::Newton ? "Newton" : "fixed-point",
                                           st.iterations == 1 ? "" : "s"));
    };
    // Jacobian of r(u) = G(u) - u by forward differences, one evaluation per unknown.
    auto fresh_jacobian = [&] {
        jac.assign(n * n, 0);
        for (std::size_t j = 0; j < n; ++j) {
            up = u;
            double d = 1.4901161193847656e-08 * std::max(1.0, std::abs(u[j]));  // sqrt(eps)
            up[j] += d;
            d = up[j] - u[j];  // the step actually representable
            evaluate(up, gp);
            for (std::size_t i = 0; i < n; ++i) jac[i * n + j] = (gp[i] - g[i]) / d - (i == j ? 1.0 : 0.0);
        }
    };
    // The previous solve's Jacobian is tried first: between communication steps it rarely
    // changes much (for a linear loop not at all), and each fresh one costs n step evaluations.
    bool have_jac = false, jac_fresh = false;
    if (jacobian && jacobian->size() == n * n) {
        jac = *jacobian;
        have_jac = true;
    }
    evaluate(u, g);
    double res = loop_residual(u, g);
    while (res > opt.tolerance) {
        if (st.iterations >= opt.max_iterations) throw failure("did not converge");
        ++st.iterations;
        if (opt.method == LoopMethod::FixedPoint) {
            for (std::size_t k = 0; k < n; ++k) u[k] += opt.relaxation * (g[k] - u[k]);
        } else {
            if (!have_jac) {
                fresh_jacobian();
                have_jac = jac_fresh = true;
            }
            for (;;) {
                lu = jac;
                rhs.resize(n);
                for (std::size_t i = 0; i < n; ++i) rhs[i] = -(g[i] - u[i]);
                if (solve_linear(lu, rhs, n)) break;
                if (jac_fresh) throw failure("has a singular Newton matrix");
                fresh_jacobian();  // a reused matrix that has become singular: take a fresh one
                jac_fresh = true;
            }
            for (std::size_t k = 0; k < n; ++k) u[k] += rhs[k];
        }
        for (double x : u)
            if (!std::isfinite(x)) throw failure("diverged");
        evaluate(u, g);  // always last: the FMUs end at the accepted u
        const double before = res;
        res = loop_residual(u, g);
        // A reused matrix that no longer cuts the residual 100-fold is refreshed at the next iteration
        // (a fresh one converges quadratically; a linear loop keeps its matrix for good).
        if (opt.method == LoopMethod::Newton && !jac_fresh && res > 0.01 * before) have_jac = false;
        jac_fresh = false;
    }
    if (jacobian && opt.method == LoopMethod::Newton && have_jac) *jacobian = jac;
    return st;
}

}  // namespace rotorsim::master::stepping
