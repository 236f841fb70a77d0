// NavigationModel fed by GpsModel in closed loop over a random-acceleration truth whose statistics
// match the filter's model, so the filter must be consistent: its normalised estimation error
// squared (NEES) must follow a chi-square law, and it must beat the raw GPS.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "math/random.hpp"
#include "sensors/gps_model.hpp"
#include "sensors/navigation_model.hpp"

using namespace rotorsim;
using sensors::GpsModel;
using sensors::NavigationModel;

namespace {

// Truth per axis: white-noise acceleration of density q, sampled exactly over h (the filter's
// process model): [dp, dv] ~ N(0, q [[h^3/3, h^2/2], [h^2/2, h]]) via its Cholesky factor.
struct Truth {
    std::array<double, 3> p{}, v{};
    void step(double q, double h, math::Xoshiro256StarStar& rng) {
        const double l11 = std::sqrt(q * h * h * h / 3), l21 = q * h * h / 2 / l11;
        const double l22 = std::sqrt(q * h - l21 * l21);
        for (int i = 0; i < 3; ++i) {
            const double n1 = rng.normal(), n2 = rng.normal();
            p[i] += v[i] * h + l11 * n1;
            v[i] += l21 * n1 + l22 * n2;
        }
    }
};

// Wilson-Hilferty approximation of the chi-square quantile with k degrees of freedom.
double chi2_quantile(double k, double z) {
    const double c = 2.0 / (9.0 * k);
    return k * std::pow(1 - c + z * std::sqrt(c), 3);
}

struct RunResult {
    std::vector<double> nees;              // at each checkpoint
    double filter_ss = 0, gps_ss = 0;      // sums of squared position errors (per axis sample)
    long filter_n = 0, gps_n = 0;
};

// One run of `duration` s at h = 0.025 s, checkpoints every 10 s; errors after 5 s enter the RMS.
RunResult simulate(int run, double duration, double nav_cep_scale = 1.0) {
    const double h = 0.025;
    GpsModel gps;
    gps.seed = 1000 + run;
    NavigationModel nav;
    nav.position_cep50 *= nav_cep_scale;
    nav.velocity_cep50 *= nav_cep_scale;
    gps.initialize(0);
    nav.initialize(0);
    math::Xoshiro256StarStar rng(77 + run);
    Truth truth;
    truth.v = {15.0, -3.0, 0.5};
    std::vector<Truth> history;  // truth at each communication point, for the GPS's own error
    RunResult out;
    const long steps = std::lround(duration / h);
    for (long k = 0; k < steps; ++k) {
        const double t0 = k * h, t1 = t0 + h;
        history.push_back(truth);
        // Navigation steps on the GPS outputs published at t0 (as a master would wire them).
        nav.gps_position = gps.position;
        nav.gps_velocity = gps.velocity;
        nav.gps_fix_time = gps.fix_time;
        nav.gps_fix_count = gps.fix_count;
        gps.true_position = truth.p;
        gps.true_velocity = truth.v;
        gps.end_of_step(t0, t1, {});
        nav.end_of_step(t0, t1, {});
        truth.step(nav.acceleration_psd, h, rng);  // truth at t1
        if (gps.new_fix && t1 > 5) {
            const Truth& then = history[std::lround(gps.fix_time / h)];
            for (int i = 0; i < 3; ++i) out.gps_ss += std::pow(gps.position[i] - then.p[i], 2), ++out.gps_n;
        }
        if (t1 > 5)
            for (int i = 0; i < 3; ++i) out.filter_ss += std::pow(nav.position[i] - truth.p[i], 2), ++out.filter_n;
        if (k % 400 == 399) {  // every 10 s: NEES of [position, velocity], 3 axes, 6 dof
            double e = 0;
            for (int i = 0; i < 3; ++i) {
                const double dp = truth.p[i] - nav.position[i], dv = truth.v[i] - nav.velocity[i];
                const double a = nav.position_variance[i], b = nav.position_velocity_covariance[i],
                             c = nav.velocity_variance[i];
                e += (c * dp * dp - 2 * b * dp * dv + a * dv * dv) / (a * c - b * b);
            }
            out.nees.push_back(e);
        }
    }
    return out;
}

}  // namespace

TEST(Navigation, filter_is_consistent_and_beats_the_raw_gps) {
    // 100 independent runs (GPS seeds and truth seeds) of 40 s. At each checkpoint the sum of the
    // NEES over the runs is chi-square with 600 dof if the covariance is right: 99 % bounds.
    const int runs = 100;
    std::vector<double> sum(4, 0.0);
    double filter_ss = 0, gps_ss = 0;
    long filter_n = 0, gps_n = 0;
    for (int r = 0; r < runs; ++r) {
        const RunResult x = simulate(r, 40.0);
        for (std::size_t j = 0; j < sum.size(); ++j) sum[j] += x.nees[j];
        filter_ss += x.filter_ss, gps_ss += x.gps_ss, filter_n += x.filter_n, gps_n += x.gps_n;
    }
    const double lo = chi2_quantile(6.0 * runs, -2.576), hi = chi2_quantile(6.0 * runs, 2.576);
    for (std::size_t j = 0; j < sum.size(); ++j) {
        EXPECT_GT(sum[j], lo) << "checkpoint " << j;
        EXPECT_LT(sum[j], hi) << "checkpoint " << j;
        std::printf("t = %2zu s: mean NEES %.3f (6 dof, 99 %% bounds %.3f .. %.3f)\n", 10 * (j + 1), sum[j] / runs,
                    lo / runs, hi / runs);
    }
    const double filter_rms = std::sqrt(filter_ss / filter_n), gps_rms = std::sqrt(gps_ss / gps_n);
    std::printf("position error RMS: filter %.4f m, raw GPS %.4f m\n", filter_rms, gps_rms);
    EXPECT_LT(filter_rms, gps_rms);
}

TEST(Navigation, the_nees_check_has_power_an_overconfident_filter_fails_it) {
    // The same runs with the filter believing the GPS twice as accurate as it is.
    const int runs = 100;
    double sum = 0;
    for (int r = 0; r < runs; ++r) sum += simulate(r, 20.0, 0.5).nees[1];
    EXPECT_GT(sum, chi2_quantile(6.0 * runs, 2.576)) << "mean NEES " << sum / runs;
}

TEST(Navigation, a_fix_time_that_does_not_advance_is_refused) {
    NavigationModel nav;
    nav.initialize(0);
    nav.gps_fix_count = 1;
    nav.gps_fix_time = 0.0;
    nav.end_of_step(0.075, 0.1, {});
    EXPECT_TRUE(nav.estimate_valid);
    nav.gps_fix_count = 2;  // a new count with the same time: the wiring is wrong
    EXPECT_THROW(nav.end_of_step(0.1, 0.125, {}), model::ModelError);
}

TEST(Navigation, non_physical_tuning_is_refused_naming_the_parameter) {
    NavigationModel nav;
    nav.acceleration_psd = -1;
    try {
        nav.initialize(0);
        FAIL();
    } catch (const model::ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("acceleration_psd"), std::string::npos);
    }
    nav.acceleration_psd = 0.1;
    nav.position_correlation_time = 0;
    EXPECT_THROW(nav.initialize(0), model::ModelError);
}

TEST(Navigation, first_fix_starts_the_filter_on_the_measurement_with_the_gps_covariance) {
    // Independent number: at the first fix P(position) = sigma_p^2 + r_p^2, sigma_p = CEP50/1.1774.
    NavigationModel nav;
    nav.initialize(0);
    nav.gps_position = {1, 2, 3};
    nav.gps_velocity = {4, 5, 6};
    nav.gps_fix_time = 0.2;
    nav.gps_fix_count = 1;
    nav.end_of_step(0.25, 0.275, {});
    const double sp = 0.65 * 0.3048 / 1.1774100225154747;
    EXPECT_NEAR(nav.velocity[1], 5.0, 1e-12);
    EXPECT_NEAR(nav.position[1], 2.0 + 5.0 * 0.075, 1e-12);  // propagated 0.075 s at the velocity
    // Propagated 0.075 s: P00 + dt^2 P11 + q dt^3 / 3 (P01 = 0 at the start).
    const double sv = 0.1 * 0.3048 / 1.1774100225154747, dt = 0.075;
    EXPECT_NEAR(nav.position_variance[0],
                sp * sp + 1e-4 + dt * dt * (sv * sv + 1e-6) + 0.1 * dt * dt * dt / 3, 1e-12);
}
