#include "analysis/padfield_derivatives.hpp"

#include <algorithm>
#include <stdexcept>

namespace rotorsim::analysis {

const std::vector<std::string>& StabilityDerivatives::force_names() {
    static const std::vector<std::string> n{"X", "Z", "M", "Y", "L", "N"};
    return n;
}
const std::vector<std::string>& StabilityDerivatives::state_names() {
    static const std::vector<std::string> n{"u", "w", "q", "v", "p", "r"};
    return n;
}

double StabilityDerivatives::operator()(const std::string& name) const {
    const auto us = name.find('_');
    if (us == std::string::npos) throw std::out_of_range("derivative name without '_': " + name);
    const std::string f = name.substr(0, us), x = name.substr(us + 1);
    const auto& fn = force_names();
    const auto fi = std::find(fn.begin(), fn.end(), f);
    if (fi == fn.end()) throw std::out_of_range("unknown force/moment in " + name);
    const auto row = fi - fn.begin();
    const auto& sn = state_names();
    if (auto si = std::find(sn.begin(), sn.end(), x); si != sn.end()) return stability(row, si - sn.begin());
    if (auto ci = std::find(input_names.begin(), input_names.end(), x); ci != input_names.end())
        return control(row, ci - input_names.begin());
    throw std::out_of_range("unknown state or control in " + name);
}

StabilityDerivatives padfield_derivatives(const LinearModel& lin, const RigidBodyTrimState& t) {
    auto index = [&](const std::string& n) {
        const auto it = std::find(lin.state_names.begin(), lin.state_names.end(), n);
        if (it == lin.state_names.end()) throw std::invalid_argument("padfield_derivatives: no state " + n);
        return static_cast<Eigen::Index>(it - lin.state_names.begin());
    };
    // Body-axis order u v w p q r for the kinematic Jacobian.
    const Eigen::Index idx[6] = {index("u"), index("v"), index("w"), index("p"), index("q"), index("r")};
    Eigen::Matrix<double, 6, 6> kin = Eigen::Matrix<double, 6, 6>::Zero();
    // Translational: (r v - q w, p w - r u, q u - p v).
    kin(0, 1) = t.r;  kin(0, 2) = -t.q; kin(0, 4) = -t.w; kin(0, 5) = t.v;
    kin(1, 0) = -t.r; kin(1, 2) = t.p;  kin(1, 3) = t.w;  kin(1, 5) = -t.u;
    kin(2, 0) = t.q;  kin(2, 1) = -t.p; kin(2, 3) = -t.v; kin(2, 4) = t.u;
    // Rotational: d/dw of -I^-1 (w x I w) = -I^-1 ([w x] I - [(I w) x]).
    Eigen::Matrix3d inertia;
    inertia << t.ixx, 0, -t.ixz, 0, t.iyy, 0, -t.ixz, 0, t.izz;
    const Eigen::Vector3d om(t.p, t.q, t.r);
    auto skew = [](const Eigen::Vector3d& a) {
        Eigen::Matrix3d s;
        s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
        return s;
    };
    kin.block<3, 3>(3, 3) = -inertia.inverse() * (skew(om) * inertia - skew(inertia * om));

    // Padfield order: rows X Z M Y L N <- body rows u w q v p r (0 2 4 1 3 5 in u v w p q r order).
    const int body_of_padfield[6] = {0, 2, 4, 1, 3, 5};
    StabilityDerivatives d;
    d.input_names = lin.input_names;
    d.control.resize(6, lin.B.cols());
    for (int i = 0; i < 6; ++i) {
        const int bi = body_of_padfield[i];
        for (int j = 0; j < 6; ++j) {
            const int bj = body_of_padfield[j];
            d.stability(i, j) = lin.A(idx[bi], idx[bj]) - kin(bi, bj);
        }
        d.control.row(i) = lin.B.row(idx[bi]);
    }
    return d;
}

}  // namespace rotorsim::analysis
