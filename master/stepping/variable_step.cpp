#include "master/stepping/variable_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotorsim::master::stepping {

double StepControl::error(const std::vector<double>& coarse, const std::vector<double>& fine) const {
    double e = 0;
    for (std::size_t k = 0; k < fine.size(); ++k) {
        double d = std::abs(fine[k] - coarse[k]) / (tolerance * std::max(1.0, std::abs(fine[k])));
        if (std::isnan(d)) return std::numeric_limits<double>::infinity();
        e = std::max(e, d);
    }
    return e;
}

double StepControl::next(double h, double err) const {
    double factor = err > 0 ? 0.9 / std::sqrt(err) : 2.0;
    factor = std::clamp(factor, 0.2, 2.0);
    return std::clamp(h * factor, min_step, max_step);
}

VariableStepStats run_variable_steps(const StepControl& ctl, double start, double stop, double h0,
                                     VariableStepSystem& sys) {
    VariableStepStats st;
    std::vector<double> coarse, fine;
    double t = start, h = std::clamp(h0, ctl.min_step, ctl.max_step);
    st.shortest = h;
    while (t < stop) {
        sys.check_interrupt();
        double t_end = t + h;
        if (stop - t_end < ctl.min_step) t_end = stop;
        const double hh = t_end - t;
        sys.save(t);
        if (sys.advance(t, t_end) != StepEnd::Complete) {
            sys.ended(t_end);
            break;
        }
        sys.values(coarse);
        sys.restore(t);
        const double t_mid = t + 0.5 * hh;
        StepEnd e = sys.advance(t, t_mid);
        if (e == StepEnd::Complete) {
            e = sys.advance(t_mid, t_end);
            if (e != StepEnd::Complete) {
                sys.ended(t_end);
                break;
            }
        } else {
            sys.ended(t_mid);
            break;
        }
        sys.values(fine);
        const double err = ctl.error(coarse, fine);
        // At the smallest step allowed (h as asked: t + h - t may round a little above it).
        if (err <= 1 || h <= ctl.min_step || hh <= ctl.min_step) {
            if (err > 1) ++st.forced;
            ++st.accepted;
            st.shortest = std::min(st.shortest, hh);
            st.longest = std::max(st.longest, hh);
            t = t_end;
            sys.accepted(t_end);
        } else {
            ++st.rejected;
            sys.restore(t);
        }
        h = ctl.next(hh, err);
    }
    return st;
}

}  // namespace rotorsim::master::stepping
