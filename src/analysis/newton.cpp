#include "analysis/newton.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace rotorsim::analysis {
namespace {

Eigen::VectorXd or_default(const Eigen::VectorXd& v, Eigen::Index n, double value) {
    if (v.size() == n) return v;
    return Eigen::VectorXd::Constant(n, value);
}

std::string name_of(const std::vector<std::string>& names, int i, const char* fallback) {
    if (i >= 0 && static_cast<std::size_t>(i) < names.size()) return names[static_cast<std::size_t>(i)];
    return std::string(fallback) + "[" + std::to_string(i) + "]";
}

bool all_finite(const Eigen::VectorXd& v) { return v.allFinite(); }

}  // namespace

Eigen::MatrixXd numerical_jacobian(const ResidualFunction& f, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& perturbation, bool central,
                                   const Eigen::VectorXd& f0, int* evaluations) {
    const Eigen::Index n = x.size();
    Eigen::MatrixXd jac(f0.size(), n);
    Eigen::VectorXd xp = x, fp(f0.size()), fm(f0.size());
    for (Eigen::Index j = 0; j < n; ++j) {
        const double h = perturbation(j);
        xp(j) = x(j) + h;
        f(xp, fp);
        if (central) {
            xp(j) = x(j) - h;
            f(xp, fm);
            jac.col(j) = (fp - fm) / (2.0 * h);
            if (evaluations) *evaluations += 2;
        } else {
            jac.col(j) = (fp - f0) / h;
            if (evaluations) *evaluations += 1;
        }
        xp(j) = x(j);
    }
    return jac;
}

NewtonResult solve_newton(const ResidualFunction& f, const Eigen::VectorXd& x0,
                          const NewtonOptions& o) {
    const Eigen::Index n = x0.size();
    const Eigen::VectorXd xscale = or_default(o.unknown_scale, n, 1.0);
    const Eigen::VectorXd max_step =
        or_default(o.max_step, n, std::numeric_limits<double>::infinity());

    NewtonResult res;
    res.x = x0;
    Eigen::VectorXd fx(n);
    f(res.x, fx);
    res.function_evaluations = 1;
    if (fx.size() != n) {
        res.message = "residual size " + std::to_string(fx.size()) + " differs from the number of unknowns " +
                      std::to_string(n);
        res.residual = fx;
        return res;
    }
    const Eigen::VectorXd rscale = or_default(o.residual_scale, n, 1.0);
    auto weighted = [&](const Eigen::VectorXd& r) { return r.cwiseQuotient(rscale); };
    auto measure = [&](const Eigen::VectorXd& r, int& worst) {
        Eigen::VectorXd w = weighted(r).cwiseAbs();
        Eigen::Index k = 0;
        const double m = w.maxCoeff(&k);
        worst = static_cast<int>(k);
        return m;
    };

    auto finish = [&](bool ok, const std::string& why) {
        res.converged = ok;
        res.residual = fx;
        res.weighted_max = measure(fx, res.worst_residual);
        std::ostringstream s;
        s.precision(3);
        if (ok) {
            s << "converged in " << res.iterations << " iterations, max weighted residual " << res.weighted_max
              << " (" << name_of(o.residual_names, res.worst_residual, "f") << ")";
        } else {
            s << why << " after " << res.iterations << " iterations; worst residual "
              << name_of(o.residual_names, res.worst_residual, "f") << " = " << fx(res.worst_residual)
              << " (weighted " << res.weighted_max << ", tolerance " << o.tolerance << ")"
              << "; Jacobian condition " << res.jacobian_condition;
        }
        res.message = s.str();
        return res;
    };

    if (!all_finite(fx)) return finish(false, "non-finite residual at the initial guess");
    int worst = 0;
    double current = measure(fx, worst);
    res.history.push_back(current);
    if (current <= o.tolerance) return finish(true, "");

    Eigen::VectorXd h = o.perturbation.size() == n ? o.perturbation : Eigen::VectorXd(n);
    Eigen::MatrixXd jac;
    int jacobian_age = 1 << 20;
    for (res.iterations = 1; res.iterations <= o.max_iterations; ++res.iterations) {
        if (o.perturbation.size() != n)
            for (Eigen::Index j = 0; j < n; ++j) h(j) = 1e-6 * std::max(xscale(j), std::abs(res.x(j)));
        if (jacobian_age >= o.jacobian_reuse + 1) {
            jac = numerical_jacobian(f, res.x, h, o.central_differences, fx, &res.function_evaluations);
            jacobian_age = 0;
        }
        ++jacobian_age;
        // Weighted, scaled system: (W J S) dz = -W f, dx = S dz.
        const Eigen::MatrixXd js = rscale.cwiseInverse().asDiagonal() * jac * xscale.asDiagonal();
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(js, Eigen::ComputeThinU | Eigen::ComputeThinV);
        const auto& sv = svd.singularValues();
        res.jacobian_condition = sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1)
                                                       : std::numeric_limits<double>::infinity();
        if (!js.allFinite()) {
            --res.iterations;
            return finish(false, "non-finite Jacobian");
        }
        if (!(res.jacobian_condition < 1e14)) {
            --res.iterations;
            return finish(false, "singular Jacobian (a fold or an unknown with no effect)");
        }
        Eigen::VectorXd dx = xscale.cwiseProduct(svd.solve(-weighted(fx)));
        double clip = 1.0;
        for (Eigen::Index j = 0; j < n; ++j)
            if (std::abs(dx(j)) > max_step(j)) clip = std::min(clip, max_step(j) / std::abs(dx(j)));
        dx *= clip;

        const double norm0 = weighted(fx).squaredNorm();
        double alpha = 1.0;
        Eigen::VectorXd xt(n), ft(n);
        bool accepted = false;
        for (int ls = 0; ls <= o.max_line_search; ++ls) {
            xt = res.x + alpha * dx;
            f(xt, ft);
            ++res.function_evaluations;
            if (all_finite(ft) && weighted(ft).squaredNorm() <= (1.0 - 1e-4 * alpha) * norm0) {
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if (!accepted) {
            if (jacobian_age > 1) {  // a reused Jacobian: retry with a fresh one
                jacobian_age = 1 << 20;
                continue;
            }
            return finish(false, "line search found no decrease (no solution nearby, or a fold)");
        }
        res.x = xt;
        fx = ft;
        current = measure(fx, worst);
        res.history.push_back(current);
        if (current <= o.tolerance) return finish(true, "");
    }
    res.iterations = o.max_iterations;
    return finish(false, "no convergence");
}

}  // namespace rotorsim::analysis
