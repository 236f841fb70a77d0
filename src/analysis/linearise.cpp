#include "analysis/linearise.hpp"

#include <algorithm>
#include <stdexcept>

namespace rotorsim::analysis {
namespace {

// One column of a Jacobian, d f / d v_j, by central or one-sided differences.
template <class Eval>
Eigen::VectorXd difference(const Eval& eval, double v0, const Perturbation& p, const Eigen::VectorXd& f0) {
    if (p.step == 0.0) throw std::invalid_argument("linearise: zero perturbation");
    if (p.one_sided) {
        Eigen::VectorXd fp = eval(v0 + p.step);
        return (fp - f0) / p.step;
    }
    const double h = std::abs(p.step);
    Eigen::VectorXd fp = eval(v0 + h);
    Eigen::VectorXd fm = eval(v0 - h);
    return (fp - fm) / (2.0 * h);
}

}  // namespace

LinearModel linearise(const StateFunction& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& u0,
                      const std::vector<Perturbation>& state_steps,
                      const std::vector<Perturbation>& input_steps) {
    const Eigen::Index n = x0.size(), m = u0.size();
    if (static_cast<Eigen::Index>(state_steps.size()) != n || static_cast<Eigen::Index>(input_steps.size()) != m)
        throw std::invalid_argument("linearise: one perturbation per state and per input is needed");
    LinearModel lin;
    lin.x0 = x0;
    lin.u0 = u0;
    lin.A.resize(n, n);
    lin.B.resize(n, m);
    Eigen::VectorXd f0(n);
    f(x0, u0, f0);
    for (Eigen::Index j = 0; j < n; ++j) {
        auto eval = [&](double v) {
            Eigen::VectorXd x = x0, out(n);
            x(j) = v;
            f(x, u0, out);
            return out;
        };
        lin.A.col(j) = difference(eval, x0(j), state_steps[static_cast<std::size_t>(j)], f0);
    }
    for (Eigen::Index j = 0; j < m; ++j) {
        auto eval = [&](double v) {
            Eigen::VectorXd u = u0, out(n);
            u(j) = v;
            f(x0, u, out);
            return out;
        };
        lin.B.col(j) = difference(eval, u0(j), input_steps[static_cast<std::size_t>(j)], f0);
    }
    return lin;
}

LinearModel linearise_model(model::Model& mdl, double t, const Eigen::VectorXd& x0,
                            const std::vector<ModelInput>& inputs, std::vector<Perturbation> state_steps,
                            std::vector<std::string> state_names) {
    const Eigen::Index n = x0.size();
    if (state_steps.empty()) state_steps.assign(static_cast<std::size_t>(n), Perturbation{});
    Eigen::VectorXd u0(static_cast<Eigen::Index>(inputs.size()));
    std::vector<Perturbation> input_steps;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        u0(static_cast<Eigen::Index>(i)) = inputs[i].member(mdl);
        input_steps.push_back(inputs[i].perturbation);
    }
    auto f = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& xdot) {
        for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i].member(mdl) = u(static_cast<Eigen::Index>(i));
        xdot.resize(n);
        mdl.derivatives(t, std::span<const double>(x.data(), static_cast<std::size_t>(n)),
                        std::span<double>(xdot.data(), static_cast<std::size_t>(n)));
    };
    LinearModel lin;
    try {
        lin = linearise(f, x0, u0, state_steps, input_steps);
    } catch (...) {
        for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i].member(mdl) = u0(static_cast<Eigen::Index>(i));
        throw;
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i].member(mdl) = u0(static_cast<Eigen::Index>(i));
    lin.state_names = std::move(state_names);
    for (const auto& in : inputs) lin.input_names.push_back(in.name);
    return lin;
}

LinearModel eliminate_quasi_static(const LinearModel& full, const std::vector<int>& fast) {
    const int n = static_cast<int>(full.A.rows());
    std::vector<int> slow;
    for (int i = 0; i < n; ++i)
        if (std::find(fast.begin(), fast.end(), i) == fast.end()) slow.push_back(i);
    const int ns = static_cast<int>(slow.size()), nf = static_cast<int>(fast.size());
    const int m = static_cast<int>(full.B.cols());
    Eigen::MatrixXd a11(ns, ns), a12(ns, nf), a21(nf, ns), a22(nf, nf), b1(ns, m), b2(nf, m);
    for (int i = 0; i < ns; ++i) {
        for (int j = 0; j < ns; ++j) a11(i, j) = full.A(slow[i], slow[j]);
        for (int j = 0; j < nf; ++j) a12(i, j) = full.A(slow[i], fast[j]);
        b1.row(i) = full.B.row(slow[i]);
    }
    for (int i = 0; i < nf; ++i) {
        for (int j = 0; j < ns; ++j) a21(i, j) = full.A(fast[i], slow[j]);
        for (int j = 0; j < nf; ++j) a22(i, j) = full.A(fast[i], fast[j]);
        b2.row(i) = full.B.row(fast[i]);
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(a22);
    if (nf > 0 && !lu.isInvertible())
        throw std::runtime_error("quasi-static elimination: the fast-state block A22 is singular");
    LinearModel r;
    if (nf > 0) {
        r.A = a11 - a12 * lu.solve(a21);
        r.B = b1 - a12 * lu.solve(b2);
    } else {
        r.A = a11;
        r.B = b1;
    }
    r.input_names = full.input_names;
    r.u0 = full.u0;
    r.x0.resize(ns);
    for (int i = 0; i < ns; ++i) {
        if (full.x0.size() == n) r.x0(i) = full.x0(slow[i]);
        if (static_cast<int>(full.state_names.size()) == n) r.state_names.push_back(full.state_names[slow[i]]);
    }
    if (full.x0.size() != n) r.x0.resize(0);
    return r;
}

LinearModel select_states(const LinearModel& full, const std::vector<int>& keep) {
    const int k = static_cast<int>(keep.size());
    LinearModel r;
    r.A.resize(k, k);
    r.B.resize(k, full.B.cols());
    for (int i = 0; i < k; ++i) {
        for (int j = 0; j < k; ++j) r.A(i, j) = full.A(keep[i], keep[j]);
        r.B.row(i) = full.B.row(keep[i]);
        if (full.state_names.size() == static_cast<std::size_t>(full.A.rows()))
            r.state_names.push_back(full.state_names[static_cast<std::size_t>(keep[i])]);
    }
    if (full.x0.size() == full.A.rows()) {
        r.x0.resize(k);
        for (int i = 0; i < k; ++i) r.x0(i) = full.x0(keep[i]);
    }
    r.input_names = full.input_names;
    r.u0 = full.u0;
    return r;
}

}  // namespace rotorsim::analysis
