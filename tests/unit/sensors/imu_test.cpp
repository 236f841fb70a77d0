// ImuModel: stationary readings, error statistics against the parameters, AHRS error growth.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "math/rotation.hpp"
#include "sensors/imu_model.hpp"

using rotorsim::sensors::ImuModel;

namespace {

constexpr double g0 = 9.80665;

// Stationary run: body rates `w`, specific force of a body at rest with roll `phi`; calls `each`
// after every delivered sample.
template <class F>
void stationary(ImuModel& m, double duration, F each, std::array<double, 3> w = {}, double phi = 0.0) {
    const double h = 0.005;
    m.initialize(0);
    for (long k = 0; k < std::lround(duration / h); ++k) {
        m.body_rate = w;
        m.specific_force = {0.0, -g0 * std::sin(phi), -g0 * std::cos(phi)};
        const int before = m.sample_count;
        m.end_of_step(k * h, (k + 1) * h, {});
        if (m.sample_count != before) each();
    }
}

double stddev(const std::vector<double>& x) {
    double s = 0, ss = 0;
    for (double v : x) s += v, ss += v * v;
    const double n = static_cast<double>(x.size());
    return std::sqrt(ss / n - (s / n) * (s / n));
}

}  // namespace

TEST(Imu, stationary_level_unit_reads_minus_g_on_z_and_no_earth_rate) {
    ImuModel m;
    m.errors_on = false;
    stationary(m, 1.0, [&] {
        EXPECT_EQ(m.accel[2], -g0);
        EXPECT_EQ(m.accel[0], 0.0);
        EXPECT_EQ(m.gyro[0], 0.0);  // earth rate (7.3e-5 rad/s) deliberately absent: flat earth
        EXPECT_EQ(m.gyro[2], 0.0);
    });
    EXPECT_EQ(m.sample_count, 100);  // 100 Hz; the sample of t = 0.995 s arrives at 1.000 s
    EXPECT_NEAR(m.sample_time, 0.99, 1e-9);
    // With errors, the mean of 60 s of z readings is -g (1 + s) + b: within a few bias sigmas.
    ImuModel e;
    double sum = 0;
    int n = 0;
    stationary(e, 60.0, [&] { sum += e.accel[2], ++n; });
    EXPECT_NEAR(sum / n, -g0, 5 * (e.accel_bias_sigma + g0 * e.accel_scale_factor_sigma));
}

TEST(Imu, white_noise_matches_the_noise_density) {
    // Bias and scale off: readings minus truth are the white noise, sigma = N / sqrt(dt).
    // 1e5 independent samples: relative sampling error of sigma 0.2 %; tolerance 10 %.
    ImuModel m;
    m.gyro_bias_sigma = m.gyro_bias_random_walk = m.gyro_scale_factor_sigma = 0;
    m.accel_bias_sigma = m.accel_bias_random_walk = m.accel_scale_factor_sigma = 0;
    std::vector<double> gx, az;
    stationary(m, 1000.0, [&] { gx.push_back(m.gyro[0]), az.push_back(m.accel[2] + g0); });
    const double sg = m.gyro_noise_density / std::sqrt(0.01), sa = m.accel_noise_density / std::sqrt(0.01);
    EXPECT_NEAR(stddev(gx) / sg, 1.0, 0.10);
    EXPECT_NEAR(stddev(az) / sa, 1.0, 0.10);
    std::printf("gyro noise %.4e (expected %.4e), accel noise %.4e (expected %.4e)\n", stddev(gx), sg,
                stddev(az), sa);
}

TEST(Imu, bias_random_walk_increments_match_the_parameter) {
    // Noise, turn-on bias and scale off: a reading is truth + b, and b steps by K sqrt(dt) n.
    ImuModel m;
    m.gyro_noise_density = m.accel_noise_density = 0;
    m.gyro_bias_sigma = m.accel_bias_sigma = m.gyro_scale_factor_sigma = m.accel_scale_factor_sigma = 0;
    std::vector<double> dg, da;
    double pg = 0, pa = 0;
    bool first = true;
    stationary(m, 1000.0, [&] {
        if (!first) dg.push_back(m.gyro[1] - pg), da.push_back(m.accel[0] - pa);
        pg = m.gyro[1], pa = m.accel[0], first = false;
    });
    EXPECT_NEAR(stddev(dg) / (m.gyro_bias_random_walk * 0.1), 1.0, 0.10);
    EXPECT_NEAR(stddev(da) / (m.accel_bias_random_walk * 0.1), 1.0, 0.10);
    // Over 100 s the walk spreads as K sqrt(100 s): 10 independent windows per 1000 s are too few
    // for 10 %, so this is left to the increments above.
}

TEST(Imu, turn_on_bias_and_scale_factor_spread_over_units_match_the_parameters) {
    // 2000 units (seeds), noise and walk off: two samples (rate 0 then 1 rad/s, force -g then
    // -2g) give b and s of each. Relative sampling error of sigma 1.6 %; tolerance 10 %.
    std::vector<double> b[6], s[6];
    for (int seed = 1; seed <= 2000; ++seed) {
        ImuModel m;
        m.seed = seed;
        m.gyro_noise_density = m.accel_noise_density = m.gyro_bias_random_walk = m.accel_bias_random_walk = 0;
        m.latency = 0;
        m.initialize(0);
        m.body_rate = {0, 0, 0};
        m.specific_force = {0, 0, 0};
        m.end_of_step(0, 0.01, {});
        std::array<double, 6> r0;
        for (int i = 0; i < 3; ++i) r0[i] = m.gyro[i], r0[i + 3] = m.accel[i];
        m.body_rate = {1, 1, 1};
        m.specific_force = {1, 1, 1};
        m.end_of_step(0.01, 0.02, {});
        for (int i = 0; i < 3; ++i) {
            b[i].push_back(r0[i]), s[i].push_back(m.gyro[i] - r0[i] - 1);
            b[i + 3].push_back(r0[i + 3]), s[i + 3].push_back(m.accel[i] - r0[i + 3] - 1);
        }
    }
    ImuModel d;
    for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(stddev(b[i]) / (i < 3 ? d.gyro_bias_sigma : d.accel_bias_sigma), 1.0, 0.10) << i;
        EXPECT_NEAR(stddev(s[i]) / (i < 3 ? d.gyro_scale_factor_sigma : d.accel_scale_factor_sigma), 1.0, 0.10) << i;
    }
}

TEST(Imu, ahrs_levels_roll_and_pitch_while_heading_drifts_with_the_z_gyro_bias) {
    // Stationary at roll 0.1 rad, noise and walk off so only the turn-on biases act. Small-angle
    // theory of the complementary filter: roll error -> b_x T, pitch error -> b_y T (bounded),
    // yaw(t) = b_z (t - first sample) (no reference), T = levelling time constant.
    ImuModel m;
    m.seed = 5;
    m.gyro_noise_density = m.accel_noise_density = m.gyro_bias_random_walk = m.accel_bias_random_walk = 0;
    m.accel_bias_sigma = m.gyro_scale_factor_sigma = m.accel_scale_factor_sigma = 0;
    m.gyro_bias_sigma = 1e-3;  // rad/s, large so the effects stand out
    stationary(m, 200.0, [] {}, {}, 0.1);
    const double T = m.levelling_time_constant, elapsed = m.sample_time;
    EXPECT_NEAR(m.roll - 0.1, m.bias(0) * T, 0.05 * std::abs(m.bias(0) * T));
    EXPECT_NEAR(m.pitch, m.bias(1) * T, 0.05 * std::abs(m.bias(1) * T) + 1e-5);
    // Heading: the z gyro is tilted 0.1 rad from the vertical; with no levelling of yaw the Euler
    // yaw rate is (q sin phi + r cos phi) / cos theta ~ b_z cos(0.1) + b_y sin(0.1).
    const double rate = m.bias(2) * std::cos(0.1) + m.bias(1) * std::sin(0.1);
    EXPECT_NEAR(m.yaw, rate * elapsed, 0.05 * std::abs(rate * elapsed));
    std::printf("after %.0f s: roll error %.3e (b_x T %.3e), yaw %.3e (expected %.3e)\n", elapsed, m.roll - 0.1,
                m.bias(0) * T, m.yaw, rate * elapsed);
}

TEST(Imu, non_physical_parameters_are_refused_naming_them) {
    ImuModel m;
    m.sample_period = 0;
    EXPECT_THROW(m.initialize(0), rotorsim::model::ModelError);
    m.sample_period = 0.01;
    m.gyro_noise_density = -1;
    try {
        m.initialize(0);
        FAIL();
    } catch (const rotorsim::model::ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("gyro_noise_density"), std::string::npos);
    }
    m.gyro_noise_density = 0;
    m.initialize(0);
    EXPECT_THROW(m.end_of_step(0, 0.0125, {}), rotorsim::model::ModelError) << "delivery at 0.005 inside";
}

TEST(Imu, archive_restores_generator_biases_and_ahrs_bit_for_bit) {
    ImuModel a;
    double t = 0;
    a.initialize(0);
    a.specific_force = {0, 0, -g0};
    a.body_rate = {0.01, -0.02, 0.03};
    for (int k = 0; k < 101; ++k, t += 0.005) a.end_of_step(t, t + 0.005, {});
    rotorsim::model::StateArchive save;
    a.archive(save);
    ImuModel b;
    b.body_rate = a.body_rate;
    b.specific_force = a.specific_force;
    rotorsim::model::StateArchive load(save.bytes().data(), save.bytes().size());
    b.archive(load);
    // Outputs are plain members that the FMU layer saves itself; copy them as it would.
    b.gyro = a.gyro, b.accel = a.accel, b.yaw = a.yaw;
    for (int k = 0; k < 200; ++k, t += 0.005) {
        a.end_of_step(t, t + 0.005, {});
        b.end_of_step(t, t + 0.005, {});
        ASSERT_EQ(a.gyro, b.gyro);
        ASSERT_EQ(a.accel, b.accel);
        ASSERT_EQ(a.yaw, b.yaw);
    }
}
