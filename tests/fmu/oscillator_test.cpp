// The export layer's integration, parameter checks and variable types, through the C ABI of the
// Oscillator test FMU (m x'' + c x' + k x = F), against the closed-form solution of a damped
// linear oscillator (any vibrations text, e.g. Meirovitch, Elements of Vibration Analysis, ch. 2).
#include <gtest/gtest.h>

#include <cmath>

#include "fmu_loader.hpp"

using namespace rotorsim::test;

namespace {

// Free response of m x'' + c x' + k x = F (F constant) from x(0) = x0, v(0) = v0, underdamped.
struct Analytic {
    double m, k, c, x0, v0, F;
    double position(double t) const {
        const double wn = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m)), wd = wn * std::sqrt(1 - zeta * zeta);
        const double xs = F / k, a = x0 - xs;
        return xs + std::exp(-zeta * wn * t) * (a * std::cos(wd * t) + (v0 + zeta * wn * a) / wd * std::sin(wd * t));
    }
};

class Oscillator : public testing::Test {
protected:
    Oscillator() : fmu(ROTORSIM_OSCILLATOR_FMU) {}
    double max_error(fmi2Component c, double force, double tolerance_end = 5.0) {
        const fmi2ValueReference pos = fmu.vr("position"), f = fmu.vr("force");
        const Analytic exact{2.0, 50.0, 0.8, 0.1, 0.0, force};
        double worst = 0;
        const double h = 0.01;
        for (int i = 0; i * h < tolerance_end; ++i) {
            EXPECT_EQ(fmu.api().SetReal(c, &f, 1, &force), fmi2OK);
            EXPECT_EQ(fmu.api().DoStep(c, i * h, h, fmi2True), fmi2OK) << fmu.log_text();
            double x;
            fmu.api().GetReal(c, &pos, 1, &x);
            worst = std::max(worst, std::abs(x - exact.position((i + 1) * h)));
        }
        return worst;
    }
    LoadedFmu fmu;
};

}  // namespace

TEST_F(Oscillator, cvode_follows_the_analytic_free_response_within_its_tolerance) {
    fmi2Component c = fmu.instantiate();
    ASSERT_EQ(fmu.api().SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2False, 0.0), fmi2OK);
    ASSERT_EQ(fmu.api().EnterInitializationMode(c), fmi2OK);
    ASSERT_EQ(fmu.api().ExitInitializationMode(c), fmi2OK);
    // Amplitude 0.1 m: relative tolerance 1e-8 must give errors well below a micrometre.
    EXPECT_LT(max_error(c, 0.0), 1e-6);
    fmu.api().FreeInstance(c);
}

TEST_F(Oscillator, tolerance_from_setup_experiment_reaches_the_integrator) {
    double errors[2];
    int i = 0;
    for (double tol : {1e-3, 1e-9}) {
        fmi2Component c = fmu.instantiate();
        ASSERT_EQ(fmu.api().SetupExperiment(c, fmi2True, tol, 0.0, fmi2False, 0.0), fmi2OK);
        ASSERT_EQ(fmu.api().EnterInitializationMode(c), fmi2OK);
        ASSERT_EQ(fmu.api().ExitInitializationMode(c), fmi2OK);
        errors[i++] = max_error(c, 0.0);
        fmu.api().FreeInstance(c);
    }
    EXPECT_GT(errors[0], 100 * errors[1]) << errors[0] << " vs " << errors[1];
}

TEST_F(Oscillator, rk4_option_matches_the_step_response_to_fourth_order) {
    fmi2Component c = fmu.instantiate();
    const fmi2ValueReference use_rk4 = fmu.vr("use_rk4");
    const fmi2Boolean yes = fmi2True;
    ASSERT_EQ(fmu.api().SetBoolean(c, &use_rk4, 1, &yes), fmi2OK);
    ASSERT_EQ(initialize(fmu.api(), c, {}), fmi2OK);
    // RK4 with h = 1 ms on omega_n = 5 rad/s: local error ~ (omega h)^5 / 120 per step, ~1e-12 m.
    EXPECT_LT(max_error(c, 3.0), 1e-9);
    fmu.api().FreeInstance(c);
}

TEST_F(Oscillator, non_physical_parameter_is_refused_at_initialization_naming_it) {
    fmi2Component c = fmu.instantiate();
    const fmi2ValueReference mass = fmu.vr("mass");
    const double negative = -1.0;
    ASSERT_EQ(fmu.api().SetReal(c, &mass, 1, &negative), fmi2OK);
    ASSERT_EQ(fmu.api().SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0), fmi2OK);
    ASSERT_EQ(fmu.api().EnterInitializationMode(c), fmi2OK);
    EXPECT_EQ(fmu.api().ExitInitializationMode(c), fmi2Error);
    EXPECT_NE(fmu.log_text().find("parameter mass"), std::string::npos) << fmu.log_text();
    // The instance can be reset and used with good values.
    ASSERT_EQ(fmu.api().Reset(c), fmi2OK);
    EXPECT_EQ(initialize(fmu.api(), c, {}), fmi2OK) << fmu.log_text();
    fmu.api().FreeInstance(c);
}

TEST_F(Oscillator, parameter_set_in_initialization_mode_shapes_the_initial_outputs) {
    fmi2Component c = fmu.instantiate();
    ASSERT_EQ(fmu.api().SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0), fmi2OK);
    ASSERT_EQ(fmu.api().EnterInitializationMode(c), fmi2OK);
    const fmi2ValueReference x0 = fmu.vr("x0"), pos = fmu.vr("position"), energy = fmu.vr("energy");
    const double start = 0.3;
    ASSERT_EQ(fmu.api().SetReal(c, &x0, 1, &start), fmi2OK);
    double x = 0, e = 0;
    ASSERT_EQ(fmu.api().GetReal(c, &pos, 1, &x), fmi2OK);
    ASSERT_EQ(fmu.api().GetReal(c, &energy, 1, &e), fmi2OK);
    EXPECT_EQ(x, 0.3);
    EXPECT_DOUBLE_EQ(e, 0.5 * 50.0 * 0.3 * 0.3);  // spring energy k x0^2 / 2
    ASSERT_EQ(fmu.api().ExitInitializationMode(c), fmi2OK);
    fmu.api().FreeInstance(c);
}

TEST_F(Oscillator, all_variable_types_read_and_write_through_the_abi) {
    fmi2Component c = fmu.instantiate();
    const fmi2ValueReference label = fmu.vr("label"), steps = fmu.vr("steps_taken"), up = fmu.vr("moving_up");
    const fmi2String name[] = {"my oscillator"};
    ASSERT_EQ(fmu.api().SetString(c, &label, 1, name), fmi2OK);
    ASSERT_EQ(initialize(fmu.api(), c, {}), fmi2OK);
    fmi2String got = nullptr;
    ASSERT_EQ(fmu.api().GetString(c, &label, 1, &got), fmi2OK);
    EXPECT_STREQ(got, "my oscillator");
    run_steps(fmu.api(), c, 0.0, 0.01, 7, {});
    fmi2Integer n = 0;
    ASSERT_EQ(fmu.api().GetInteger(c, &steps, 1, &n), fmi2OK);
    EXPECT_EQ(n, 7);
    fmi2Boolean moving_up = fmi2True;
    ASSERT_EQ(fmu.api().GetBoolean(c, &up, 1, &moving_up), fmi2OK);
    EXPECT_EQ(moving_up, fmi2False);  // released from +0.1 m, it first moves down
    // A tunable parameter may change between steps; a fixed one may not.
    const fmi2ValueReference damping = fmu.vr("damping"), stiffness = fmu.vr("stiffness");
    const double value = 2.0;
    EXPECT_EQ(fmu.api().SetReal(c, &damping, 1, &value), fmi2OK);
    EXPECT_EQ(fmu.api().SetReal(c, &stiffness, 1, &value), fmi2Error);
    fmu.api().FreeInstance(c);
}

TEST_F(Oscillator, stop_time_is_enforced) {
    fmi2Component c = fmu.instantiate();
    ASSERT_EQ(fmu.api().SetupExperiment(c, fmi2False, 0, 0.0, fmi2True, 0.05), fmi2OK);
    ASSERT_EQ(fmu.api().EnterInitializationMode(c), fmi2OK);
    ASSERT_EQ(fmu.api().ExitInitializationMode(c), fmi2OK);
    run_steps(fmu.api(), c, 0.0, 0.01, 5, {});
    EXPECT_EQ(fmu.api().DoStep(c, 0.05, 0.01, fmi2True), fmi2Error);
    EXPECT_NE(fmu.log_text().find("stopTime"), std::string::npos);
    fmu.api().FreeInstance(c);
}
