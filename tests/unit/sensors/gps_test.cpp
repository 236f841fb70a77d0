// GpsModel: timing, error statistics against the HIL paper's parameters, repeatability, geodetic
// output against closed-form WGS-84 geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sensors/gps_model.hpp"
#include "sensors/wgs84.hpp"

using rotorsim::sensors::GpsModel;

namespace {

constexpr double kFt = 0.3048;
const std::array<double, 3> kVelocity = {12.0, -4.0, 0.5};  // constant-velocity truth, m/s

struct Fix {
    double delivered, time;
    std::array<double, 6> error;  // measured minus truth at the sampled instant
};

// Constant-velocity run of `duration` s at communication step h; returns every delivered fix.
std::vector<Fix> run(GpsModel& g, double duration, double h = 0.025) {
    g.initialize(0.0);
    std::vector<Fix> fixes;
    const long steps = std::lround(duration / h);
    for (long k = 0; k < steps; ++k) {
        const double t0 = k * h;
        for (int i = 0; i < 3; ++i) {
            g.true_position[i] = 100.0 * i + kVelocity[i] * t0;
            g.true_velocity[i] = kVelocity[i];
        }
        g.end_of_step(t0, t0 + h, {});
        if (g.new_fix) {
            Fix f{t0 + h, g.fix_time, {}};
            for (int i = 0; i < 3; ++i) {
                f.error[i] = g.position[i] - (100.0 * i + kVelocity[i] * g.fix_time);
                f.error[i + 3] = g.velocity[i] - kVelocity[i];
            }
            fixes.push_back(f);
        }
    }
    return fixes;
}

double mean(const std::vector<double>& x) {
    double s = 0;
    for (double v : x) s += v;
    return s / x.size();
}
double correlation(const std::vector<double>& a, const std::vector<double>& b, std::size_t lag = 0) {
    const double ma = mean(a), mb = mean(b);
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i + lag < a.size(); ++i) sab += (a[i] - ma) * (b[i + lag] - mb);
    for (std::size_t i = 0; i < a.size(); ++i) saa += (a[i] - ma) * (a[i] - ma), sbb += (b[i] - mb) * (b[i] - mb);
    return sab / std::sqrt(saa * sbb);
}
std::vector<double> channel(const std::vector<Fix>& f, int i) {
    std::vector<double> x;
    for (const auto& v : f) x.push_back(v.error[i]);
    return x;
}

}  // namespace

TEST(Gps, fixes_arrive_every_fifth_of_a_second_each_75_ms_late) {
    GpsModel g;  // HIL paper: 5 Hz, 0.075 s latency
    const auto fixes = run(g, 600.0);
    ASSERT_EQ(fixes.size(), 3000u);  // samples at 0, 0.2, ..., 599.8 all delivered by 600 s
    for (std::size_t k = 0; k < fixes.size(); ++k) {
        EXPECT_NEAR(fixes[k].time, 0.2 * k, 1e-9);
        EXPECT_NEAR(fixes[k].delivered - fixes[k].time, 0.075, 1e-9);
    }
    EXPECT_EQ(g.fix_count, 3000);
}

TEST(Gps, error_sigma_and_correlation_time_match_the_hil_paper_parameters) {
    // 20000 s = 1e5 fixes. Expected sampling error (AR(1) effective sample size): sigma ~0.5-1 %,
    // correlation time ~1-2 %; the tolerance is 10 %.
    GpsModel g;
    const auto fixes = run(g, 20000.0, 0.025);
    const double sigma[2] = {0.65 * kFt / std::sqrt(2 * std::numbers::ln2), 0.1 * kFt / std::sqrt(2 * std::numbers::ln2)};
    const double tau[2] = {0.5, 2.5};
    for (int i = 0; i < 6; ++i) {
        const auto x = channel(fixes, i);
        double ss = 0;
        for (double v : x) ss += v * v;
        const double s = std::sqrt(ss / x.size());
        const double rho = correlation(x, x, 1);  // lag 0.2 s
        const double t_hat = -0.2 / std::log(rho);
        const int kind = i / 3;
        EXPECT_NEAR(s / sigma[kind], 1.0, 0.10) << "channel " << i;
        EXPECT_NEAR(t_hat / tau[kind], 1.0, 0.10) << "channel " << i;
        // And the whole autocorrelation function, at lag 1 s: exp(-1/T).
        EXPECT_NEAR(correlation(x, x, 5), std::exp(-1.0 / tau[kind]), 0.03) << "channel " << i;
        std::printf("channel %d: sigma %.5f (expected %.5f, %+.2f %%), T %.4f s (expected %.1f, %+.2f %%)\n", i, s,
                    sigma[kind], 100 * (s / sigma[kind] - 1), t_hat, tau[kind], 100 * (t_hat / tau[kind] - 1));
    }
    // The paper's accuracy is a CEP50: half the horizontal position fixes within 0.65 ft.
    int inside = 0;
    for (const auto& f : fixes) inside += std::hypot(f.error[0], f.error[1]) <= 0.65 * kFt;
    const double fraction = double(inside) / fixes.size();
    EXPECT_NEAR(fraction, 0.5, 0.05);
    std::printf("fraction of horizontal fixes within 0.65 ft: %.4f\n", fraction);
}

TEST(Gps, same_seed_same_output_different_seeds_uncorrelated) {
    GpsModel a, b, c;
    c.seed = 2;
    const auto fa = run(a, 4000.0, 0.025), fb = run(b, 4000.0, 0.025), fc = run(c, 4000.0, 0.025);
    ASSERT_EQ(fa.size(), fc.size());
    for (std::size_t k = 0; k < fa.size(); ++k) ASSERT_EQ(fa[k].error, fb[k].error);
    // 2e4 fixes; effective sample size >= ~800 for the 2.5 s channel, so |r| of two independent
    // series is below 4 / sqrt(800) = 0.14 with overwhelming probability; position channels ~0.06.
    for (int i = 0; i < 6; ++i) {
        const double r = correlation(channel(fa, i), channel(fc, i));
        EXPECT_LT(std::abs(r), i < 3 ? 0.06 : 0.14) << "channel " << i;
        EXPECT_NE(fa[10].error[i], fc[10].error[i]);
    }
}

TEST(Gps, geodetic_output_matches_closed_form_wgs84_geometry) {
    using namespace rotorsim::sensors;
    GpsModel g;
    g.errors_on = false;
    g.require_aligned_steps = false;  // 0.1 s steps: delivery quantised, irrelevant here
    // On the equator at longitude 0, a point d east in the tangent plane is at ECEF (a, d, 0):
    // longitude atan(d / a), latitude 0, height sqrt(a^2 + d^2) - a, exactly.
    g.initialize(0.0);
    g.true_position = {0.0, 5000.0, 0.0};
    g.end_of_step(0.0, 0.1, {});
    g.end_of_step(0.1, 0.2, {});  // latency 0.075: delivered at 0.1 s
    const double a = wgs84::kSemiMajorAxis;
    EXPECT_NEAR(g.longitude, std::atan(5000.0 / a), 1e-14);
    EXPECT_NEAR(g.latitude, 0.0, 1e-14);
    EXPECT_NEAR(g.altitude, std::sqrt(a * a + 5000.0 * 5000.0) - a, 1e-6);
    // At 45 deg, 300 m up: height +300 m; 1000 m north: dlat = 1000 / M(45 deg), M the meridian
    // radius of curvature a (1 - e^2) / (1 - e^2 sin^2)^1.5 (relative error ~1e-6 from curvature).
    GpsModel n;
    n.errors_on = false;
    n.require_aligned_steps = false;
    n.reference_latitude = std::numbers::pi / 4;
    n.reference_longitude = 0.3;
    n.reference_altitude = 50.0;
    n.initialize(0.0);
    n.true_position = {1000.0, 0.0, -300.0};
    n.end_of_step(0.0, 0.1, {});
    const double e2 = wgs84::kEccentricitySquared, s2 = 0.5;
    const double m = a * (1 - e2) / std::pow(1 - e2 * s2, 1.5);
    EXPECT_NEAR((n.latitude - std::numbers::pi / 4) / (1000.0 / (m + 350.0)), 1.0, 1e-5);
    EXPECT_NEAR(n.longitude, 0.3, 1e-12);
    EXPECT_NEAR(n.altitude, 350.0, 0.1);  // + d^2 / 2R = 0.08 m above the tangent plane
    // Round trip geodetic -> ECEF -> geodetic near the pole, where the iteration is hardest.
    const wgs84::Geodetic p{1.5707, -2.0, 1234.5};
    const auto q = wgs84::from_ecef(wgs84::to_ecef(p));
    EXPECT_NEAR(q.latitude, p.latitude, 1e-12);
    EXPECT_NEAR(q.longitude, p.longitude, 1e-12);
    EXPECT_NEAR(q.altitude, p.altitude, 1e-6);
}

TEST(Gps, misaligned_steps_are_refused_unless_quantised_timing_is_accepted) {
    GpsModel g;
    g.initialize(0.0);
    // Step 0.03 s: the fix due at 0.075 falls inside [0.06, 0.09].
    EXPECT_NO_THROW(g.end_of_step(0.0, 0.03, {}));
    EXPECT_NO_THROW(g.end_of_step(0.03, 0.06, {}));
    EXPECT_THROW(g.end_of_step(0.06, 0.09, {}), rotorsim::model::ModelError);
    GpsModel q;
    q.require_aligned_steps = false;
    const auto fixes = run(q, 60.0, 0.03);
    for (const auto& f : fixes) {
        EXPECT_GE(f.delivered - f.time, 0.075 - 1e-9);
        EXPECT_LT(f.delivered - f.time, 0.075 + 0.03);
    }
    EXPECT_EQ(fixes.size(), 300u);
}

TEST(Gps, non_physical_parameters_are_refused_naming_them) {
    GpsModel g;
    g.sample_period = 0;
    EXPECT_THROW(g.initialize(0), rotorsim::model::ModelError);
    g.sample_period = 0.2;
    g.position_cep50 = -1;
    try {
        g.initialize(0);
        FAIL();
    } catch (const rotorsim::model::ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("position_cep50"), std::string::npos);
    }
    g.position_cep50 = 0.2;
    g.velocity_correlation_time = 0;
    EXPECT_THROW(g.initialize(0), rotorsim::model::ModelError);
    g.velocity_correlation_time = 2.5;
    g.latency = -0.01;
    EXPECT_THROW(g.initialize(0), rotorsim::model::ModelError);
}

TEST(Gps, archive_restores_generator_errors_and_pending_fixes_bit_for_bit) {
    GpsModel a;
    a.initialize(0.0);
    double t = 0;
    for (; t < 1.05 - 1e-9; t += 0.025) a.end_of_step(t, t + 0.025, {});  // a fix is pending now
    rotorsim::model::StateArchive save;
    a.archive(save);
    GpsModel b;  // parameters equal (defaults), never initialized
    rotorsim::model::StateArchive load(save.bytes().data(), save.bytes().size());
    b.archive(load);
    b.fix_count = a.fix_count;
    for (int k = 0; k < 200; ++k, t += 0.025) {
        a.end_of_step(t, t + 0.025, {});
        b.end_of_step(t, t + 0.025, {});
        ASSERT_EQ(a.position, b.position);
        ASSERT_EQ(a.velocity, b.velocity);
        ASSERT_EQ(a.fix_time, b.fix_time);
    }
}
