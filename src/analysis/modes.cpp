#include "analysis/modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "math/linear_algebra.hpp"

namespace rotorsim::analysis {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kVelocityScale = 10.0;  // m/s that weigh like 1 rad

enum class Group { longitudinal, lateral, heading, rotor };

Group group_of(const std::string& n) {
    if (n == "u" || n == "w" || n == "q" || n == "theta") return Group::longitudinal;
    if (n == "v" || n == "p" || n == "phi" || n == "r") return Group::lateral;
    if (n == "psi") return Group::heading;
    return Group::rotor;
}

}  // namespace

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a) {
    Eigen::VectorXcd ev = math::eigenvalues(a);
    std::vector<std::complex<double>> v(ev.data(), ev.data() + ev.size());
    std::sort(v.begin(), v.end(), [](auto x, auto y) {
        return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
    });
    for (std::size_t i = 0; i < v.size(); ++i) ev(static_cast<Eigen::Index>(i)) = v[i];
    return ev;
}

std::vector<Mode> modal_analysis(const Eigen::MatrixXd& a, const std::vector<std::string>& names) {
    const auto decomposition = math::eigen_decomposition(a);
    const Eigen::VectorXcd& ev = decomposition.values;
    const Eigen::MatrixXcd& vec = decomposition.vectors;
    const Eigen::Index n = a.rows();
    const bool named = static_cast<Eigen::Index>(names.size()) == n &&
                       std::count(names.begin(), names.end(), "u") == 1 &&
                       std::count(names.begin(), names.end(), "p") == 1;

    std::vector<Mode> modes;
    std::vector<double> share_w, share_qt, share_pphi, share_r, share_heading, share_rotor;
    for (Eigen::Index i = 0; i < n; ++i) {
        const std::complex<double> l = ev(i);
        const double scale_im = std::max(1.0, std::abs(l));
        if (l.imag() < -1e-12 * scale_im) continue;  // the conjugate is reported
        Mode m;
        m.eigenvalue = std::abs(l.imag()) <= 1e-12 * scale_im ? std::complex<double>(l.real(), 0.0) : l;
        m.oscillatory = m.eigenvalue.imag() != 0.0;
        const double re = m.eigenvalue.real(), im = std::abs(m.eigenvalue.imag());
        m.natural_frequency = std::abs(m.eigenvalue);
        m.damped_frequency = im;
        m.damping_ratio = m.natural_frequency > 0 ? -re / m.natural_frequency : 0.0;
        m.period = m.oscillatory ? 2.0 * M_PI / im : kInf;
        m.time_to_half = re < 0 ? std::log(2.0) / -re : kInf;
        m.time_to_double = re > 0 ? std::log(2.0) / re : kInf;
        m.time_constant = (!m.oscillatory && re != 0.0) ? -1.0 / re : 0.0;
        // Scaled eigenvector, largest component 1.
        Eigen::VectorXcd v = vec.col(i);
        Eigen::VectorXd mag(n);
        for (Eigen::Index k = 0; k < n; ++k) {
            double s = 1.0;
            if (named) {
                const auto& nm = names[static_cast<std::size_t>(k)];
                if (nm == "u" || nm == "v" || nm == "w") s = 1.0 / kVelocityScale;
            }
            mag(k) = std::abs(v(k)) * s;
        }
        Eigen::Index kmax = 0;
        mag.maxCoeff(&kmax);
        if (std::abs(v(kmax)) > 0) v /= v(kmax);
        m.eigenvector = v;
        double lon = 0, lat = 0, hdg = 0, rot = 0, w = 0, qt = 0, pphi = 0, r = 0;
        if (named) {
            for (Eigen::Index k = 0; k < n; ++k) {
                const auto& nm = names[static_cast<std::size_t>(k)];
                const double e = mag(k) * mag(k);
                switch (group_of(nm)) {
                    case Group::longitudinal: lon += e; break;
                    case Group::lateral: lat += e; break;
                    case Group::heading: hdg += e; break;
                    case Group::rotor: rot += e; break;
                }
                if (nm == "w") w = e;
                if (nm == "q" || nm == "theta") qt += e;
                if (nm == "p" || nm == "phi") pphi += e;
                if (nm == "r") r = e;
            }
        }
        m.longitudinal_share = lon + lat > 0 ? lon / (lon + lat) : 0.0;
        m.name = named ? "" : "mode";
        modes.push_back(m);
        share_w.push_back(w);
        share_qt.push_back(qt);
        share_pphi.push_back(pphi);
        share_r.push_back(r);
        share_heading.push_back(hdg / std::max(1e-300, lon + lat + hdg + rot));
        share_rotor.push_back(rot / std::max(1e-300, lon + lat + hdg + rot));
    }

    if (named) {
        std::vector<std::size_t> lon_osc, lat_osc, lat_real;
        // A strongly coupled oscillation (e.g. the nonuniform-inflow hover phugoid) counts as
        // longitudinal when it is the most longitudinal oscillation, has a share >= 0.3 and no
        // oscillation is predominantly longitudinal.
        std::size_t most_lon = modes.size();
        bool any_lon_osc = false;
        for (std::size_t i = 0; i < modes.size(); ++i) {
            if (!modes[i].oscillatory || share_rotor[i] > 0.5) continue;
            if (modes[i].longitudinal_share >= 0.5) any_lon_osc = true;
            if (most_lon == modes.size() || modes[i].longitudinal_share > modes[most_lon].longitudinal_share) most_lon = i;
        }
        for (std::size_t i = 0; i < modes.size(); ++i) {
            Mode& m = modes[i];
            const bool coupled_lon = !any_lon_osc && i == most_lon && m.longitudinal_share >= 0.3;
            if (share_rotor[i] > 0.5) {
                m.name = "rotor";
            } else if (m.natural_frequency < 1e-7) {
                m.name = share_heading[i] > 0.5 ? "heading" : "neutral";
            } else if (m.longitudinal_share >= 0.5 || coupled_lon) {
                if (m.oscillatory) lon_osc.push_back(i);
                else m.name = share_w[i] > share_qt[i] ? "heave subsidence" : "pitch subsidence";
            } else {
                if (m.oscillatory) lat_osc.push_back(i);
                else lat_real.push_back(i);
            }
        }
        auto by_frequency = [&](std::size_t x, std::size_t y) {
            return modes[x].natural_frequency < modes[y].natural_frequency;
        };
        std::sort(lon_osc.begin(), lon_osc.end(), by_frequency);
        for (std::size_t k = 0; k < lon_osc.size(); ++k) modes[lon_osc[k]].name = k == 0 ? "phugoid" : "short period";
        // Dutch roll: the least damped lateral oscillation.
        std::sort(lat_osc.begin(), lat_osc.end(),
                  [&](std::size_t x, std::size_t y) { return modes[x].damping_ratio < modes[y].damping_ratio; });
        for (std::size_t k = 0; k < lat_osc.size(); ++k) modes[lat_osc[k]].name = k == 0 ? "Dutch roll" : "lateral oscillation";
        std::sort(lat_real.begin(), lat_real.end(), by_frequency);
        for (std::size_t k = 0; k < lat_real.size(); ++k) modes[lat_real[k]].name = "yaw subsidence";
        if (!lat_real.empty()) modes[lat_real.front()].name = "spiral";
        for (std::size_t k = lat_real.size(); k-- > 1;) {
            const std::size_t i = lat_real[k];
            if (share_pphi[i] > share_r[i]) {
                modes[i].name = "roll subsidence";
                break;
            }
        }
    }
    std::stable_sort(modes.begin(), modes.end(),
                     [](const Mode& x, const Mode& y) { return x.eigenvalue.real() > y.eigenvalue.real(); });
    return modes;
}

}  // namespace rotorsim::analysis
