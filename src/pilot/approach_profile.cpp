#include "pilot/approach_profile.hpp"

#include <cmath>
#include <stdexcept>

namespace rotorsim::pilot {

namespace {
constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const char* name, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("approach profile: ") + name + " " + what);
}
}  // namespace

void Axis::add(double duration, double c0, double c1, double s1, double w) {
    Segment s;
    s.start = end_time();
    s.duration = duration;
    s.c0 = c0, s.c1 = c1, s.s1 = s1, s.w = w;
    if (segments_.empty()) {
        s.v0 = v_start_, s.x0 = x_start_;
    } else {
        const auto e = at(s.start);
        s.v0 = e[1], s.x0 = e[2];
    }
    segments_.push_back(s);
}

std::array<double, 3> Axis::at(double t) const {
    if (segments_.empty() || t <= segments_.front().start) {
        const double tau = segments_.empty() ? t : t - segments_.front().start;
        return {0.0, v_start_, x_start_ + v_start_ * tau};
    }
    // The segment containing t (the last one past the end, evaluated at its end, then coasting).
    const Segment* s = &segments_.back();
    for (const auto& g : segments_)
        if (t < g.start + g.duration) {
            s = &g;
            break;
        }
    double tau = t - s->start;
    double coast = 0.0;
    if (tau > s->duration) coast = tau - s->duration, tau = s->duration;
    double a = s->c0, v = s->v0 + s->c0 * tau, x = s->x0 + s->v0 * tau + 0.5 * s->c0 * tau * tau;
    if (s->w != 0.0) {
        const double w = s->w, c = std::cos(w * tau), sn = std::sin(w * tau);
        a += s->c1 * c + s->s1 * sn;
        v += s->c1 * sn / w + s->s1 * (1.0 - c) / w;
        x += s->c1 * (1.0 - c) / (w * w) + s->s1 * (tau / w - sn / (w * w));
    }
    if (coast > 0.0) return {0.0, v, x + v * coast};
    return {a, v, x};
}

namespace {

// Phase I vertical axis (down positive) for a transition fraction c_t; returns the descent.
Axis vertical_phase1(const ApproachParameters& p, double t1, double ct, ApproachDerived& d) {
    d.transition_fraction = ct;
    d.dt1 = d.dt3 = ct * t1;
    d.dt2 = (1.0 - 2.0 * ct) * t1;
    d.ax2 = (p.ship_speed - p.initial_speed) / ((1.0 - ct) * t1);                // (7.24)
    d.az2 = std::abs(d.ax2) * std::tan(std::abs(p.glide_path_angle));           // (7.25)
    d.az1 = 2.0 * d.az2 * (1.0 - 1.25 * ct) / ct;                               // (7.26) in closed form
    Axis z(0.0, -p.initial_height);
    const double w1 = 2.0 * kPi / d.dt1;
    // (7.18): rise to a_z1, fall to -a_z2 (tau from t12: cos(w1 (tau + dt1/2)) = -cos(w1 tau)), hold, return.
    z.add(0.5 * d.dt1, 0.5 * d.az1, -0.5 * d.az1, 0, w1);
    z.add(0.5 * d.dt1, 0.5 * (d.az1 - d.az2), 0.5 * (d.az1 + d.az2), 0, w1);
    z.add(d.dt2, -d.az2, 0, 0, 0);
    z.add(d.dt3, -0.5 * d.az2, -0.5 * d.az2, 0, kPi / d.dt3);
    return z;
}

}  // namespace

ApproachProfile::ApproachProfile(const ApproachParameters& p) : p_(p) {
    require(p.initial_speed > p.ship_speed, "initial_speed", "must exceed ship_speed");
    require(p.ship_speed >= 0, "ship_speed", "must be >= 0");
    require(p.initial_separation > 0, "initial_separation", "must be > 0");
    require(p.glide_path_angle < 0 && p.glide_path_angle > -0.5 * kPi, "glide_path_angle", "must be in (-90, 0) deg");
    require(p.initial_height > p.final_height, "initial_height", "must exceed final_height");
    require(p.sidestep_acceleration > 0, "sidestep_acceleration", "must be > 0");
    require(p.descent_mean_speed > 0, "descent_mean_speed", "must be > 0");
    require(p.hold_after_approach >= 0, "hold_after_approach", "must be >= 0");
    require(p.hold_before_descent >= 0, "hold_before_descent", "must be >= 0");

    auto& d = d_;
    d.phase1_time = 2.0 * p.initial_separation / (p.initial_speed - p.ship_speed);                  // (7.22)
    d.distance = p.initial_separation * (p.initial_speed + p.ship_speed) / (p.initial_speed - p.ship_speed);  // (7.23)
    const double dh = p.initial_height - p.final_height;
    // Solve (7.27) for c_t by bisection ((7.26) is satisfied in closed form by a_z1); the thesis
    // uses Newton on (c_t, a_z1), which has the same root. The descent falls monotonically with c_t.
    auto descent = [&](double ct) {
        ApproachDerived tmp;
        Axis z = vertical_phase1(p, d.phase1_time, ct, tmp);
        return z.at(d.phase1_time)[2] + p.initial_height;
    };
    double lo = 1e-3, hi = 0.499;
    const double glo = descent(lo) - dh, ghi = descent(hi) - dh;
    require(glo > 0 && ghi < 0, "glide_path_angle",
            "and initial/final height: no transition fraction in (0, 0.5) reaches the final height");
    for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
        const double mid = 0.5 * (lo + hi);
        (descent(mid) - dh > 0 ? lo : hi) = mid;
    }
    down_ = vertical_phase1(p, d.phase1_time, 0.5 * (lo + hi), d);

    along_ = Axis(p.initial_speed, 0.0);
    along_.add(d.dt1, 0.5 * d.ax2, -0.5 * d.ax2, 0, kPi / d.dt1);  // (7.17)
    along_.add(d.dt2, d.ax2, 0, 0, 0);
    along_.add(d.dt3, 0.5 * d.ax2, 0.5 * d.ax2, 0, kPi / d.dt3);

    d.t_phase1_end = d.phase1_time;
    d.t_phase2_start = d.t_phase1_end + p.hold_after_approach;
    const double dy = p.initial_lateral_offset;
    const double ay = dy >= 0 ? p.sidestep_acceleration : -p.sidestep_acceleration;
    d.sidestep_segment = std::sqrt(std::abs(dy) / p.sidestep_acceleration);  // (7.31)
    d.sidestep_max_speed = 0.5 * std::sqrt(p.sidestep_acceleration * std::abs(dy));  // (7.30)
    d.phase2_time = 3.0 * d.sidestep_segment;
    d.t_phase2_end = d.t_phase2_start + d.phase2_time;
    across_ = Axis(0.0, 0.0);
    if (dy != 0.0) {
        const double w = 2.0 * kPi / d.sidestep_segment;
        across_.hold(d.t_phase2_start);
        across_.add(d.sidestep_segment, 0.5 * ay, -0.5 * ay, 0, w);  // (7.28)
        across_.hold(d.sidestep_segment);
        across_.add(d.sidestep_segment, -0.5 * ay, 0.5 * ay, 0, w);
    }

    d.t_phase3_start = d.t_phase2_end + p.hold_before_descent;
    d.descent_height = p.final_height - p.deck_height - p.gear_cg_height + p.touchdown_overshoot;
    require(d.descent_height > 0, "final_height", "must be above deck_height + gear_cg_height - touchdown_overshoot");
    d.phase3_time = d.descent_height / p.descent_mean_speed;
    d.descent_max_acceleration = 2.0 * kPi * p.descent_mean_speed * p.descent_mean_speed / d.descent_height;
    d.t_phase3_end = d.t_phase3_start + d.phase3_time;
    down_.hold(d.t_phase3_start - down_.end_time());
    down_.add(d.phase3_time, 0, 0, d.descent_max_acceleration, 2.0 * kPi / d.phase3_time);  // (7.32) without the 1/2
}

ReferenceSample ApproachProfile::at(double t) const {
    ReferenceSample r;
    const auto& d = d_;
    r.phase = t < d.t_phase1_end ? 1 : t < d.t_phase2_end ? 2 : t < d.t_phase3_end ? 3 : 4;
    const auto x = along_.at(t), y = across_.at(t), z = down_.at(t);
    const double c = std::cos(p_.ship_heading), s = std::sin(p_.ship_heading);
    r.position = {c * x[2] - s * y[2], s * x[2] + c * y[2], z[2]};
    r.velocity = {c * x[1] - s * y[1], s * x[1] + c * y[1], z[1]};
    r.acceleration = {c * x[0] - s * y[0], s * x[0] + c * y[0], z[0]};
    r.heading = p_.ship_heading;
    r.heading_rate = 0.0;
    return r;
}

std::array<double, 3> ApproachProfile::nominal_spot_position(double t) const {
    const double c = std::cos(p_.ship_heading), s = std::sin(p_.ship_heading);
    const double along = p_.initial_separation + p_.ship_speed * t, right = p_.initial_lateral_offset;
    return {c * along - s * right, s * along + c * right, -p_.deck_height};
}

std::array<double, 3> ApproachProfile::nominal_spot_velocity() const {
    return {p_.ship_speed * std::cos(p_.ship_heading), p_.ship_speed * std::sin(p_.ship_heading), 0.0};
}

ReferenceSample follow_deck(const ApproachProfile& profile, double t, const std::array<double, 3>& spot_position,
                            const std::array<double, 3>& spot_velocity) {
    ReferenceSample r = profile.at(t);
    const auto& d = profile.derived();
    const double t0 = d.t_phase1_end, t1 = d.t_phase2_end;
    double w = 0.0, w_dot = 0.0;
    if (t >= t1) {
        w = 1.0;
    } else if (t > t0) {
        const double s = (t - t0) / (t1 - t0);
        w = 0.5 * (1.0 - std::cos(kPi * s));
        w_dot = 0.5 * kPi * std::sin(kPi * s) / (t1 - t0);
    }
    const auto sp = profile.nominal_spot_position(t);
    const auto sv = profile.nominal_spot_velocity();
    for (int k = 0; k < 3; ++k) {
        const double dp = spot_position[static_cast<std::size_t>(k)] - sp[static_cast<std::size_t>(k)];
        const double dv = spot_velocity[static_cast<std::size_t>(k)] - sv[static_cast<std::size_t>(k)];
        r.position[static_cast<std::size_t>(k)] += w * dp;
        r.velocity[static_cast<std::size_t>(k)] += w * dv + w_dot * dp;
    }
    return r;
}

}  // namespace rotorsim::pilot
