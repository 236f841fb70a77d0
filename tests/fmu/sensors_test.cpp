// The sensor-layer FMUs (Actuators, Gps, Navigation, Imu) through their C ABI only, against the
// same analytic numbers the unit tests use (the long statistical runs are in tests/unit/sensors).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "fmu_loader.hpp"

using namespace rotorsim::test;

namespace {

// Path of one of the product FMUs from the list the build passes in.
std::string product_fmu(const std::string& name) {
    std::stringstream ss(ROTORSIM_TEST_FMUS);
    std::string item;
    while (std::getline(ss, item, ';'))
        if (item.size() > name.size() && item.substr(item.size() - name.size() - 1) == "/" + name) return item;
    return {};
}

}  // namespace

TEST(ActuatorsFmu, step_response_is_the_first_order_lag_of_the_hil_paper) {
    const std::string path = product_fmu("Actuators.fmu");
    ASSERT_FALSE(path.empty());
    LoadedFmu fmu(path);
    const auto& api = fmu.api();
    fmi2Component c = fmu.instantiate();
    ASSERT_NE(c, nullptr);
    // Channel 2 rate-limited at 1 rad/s, to see the limit through the ABI as well.
    const fmi2ValueReference rate_on = fmu.vr("ch2_rate_limit_on"), rate = fmu.vr("ch2_rate_limit");
    const fmi2Boolean on = fmi2True;
    const double limit = 1.0;
    ASSERT_EQ(api.SetBoolean(c, &rate_on, 1, &on), fmi2OK);
    ASSERT_EQ(api.SetReal(c, &rate, 1, &limit), fmi2OK);
    ASSERT_EQ(initialize(api, c, Experiment{0, 1, 0.005}), fmi2OK) << fmu.log_text();
    const fmi2ValueReference cmd[2] = {fmu.vr("ch1_command"), fmu.vr("ch2_command")};
    const fmi2ValueReference pos[2] = {fmu.vr("ch1_position"), fmu.vr("ch2_position")};
    const double step[2] = {0.1, 0.5};
    const double h = 0.005;
    double prev2 = 0;
    for (int k = 0; k < 100; ++k) {
        ASSERT_EQ(api.SetReal(c, cmd, 2, step), fmi2OK);
        ASSERT_EQ(api.DoStep(c, k * h, h, fmi2True), fmi2OK) << fmu.log_text();
        double y[2];
        ASSERT_EQ(api.GetReal(c, pos, 2, y), fmi2OK);
        const double t = (k + 1) * h;
        // 15/(s+15) (HIL paper eq. 72): exact solution, rounding only.
        EXPECT_NEAR(y[0], 0.1 * (1 - std::exp(-15 * t)), 1e-12) << t;
        EXPECT_LE(y[1] - prev2, limit * h * (1 + 1e-12)) << t;
        prev2 = y[1];
    }
    api.FreeInstance(c);
}

TEST(ActuatorsFmu, refuses_a_negative_delay_at_initialization_and_logs_why) {
    LoadedFmu fmu(product_fmu("Actuators.fmu"));
    fmi2Component c = fmu.instantiate();
    const fmi2ValueReference delay = fmu.vr("ch4_delay");
    const double bad = -0.01;
    ASSERT_EQ(fmu.api().SetReal(c, &delay, 1, &bad), fmi2OK);
    EXPECT_EQ(initialize(fmu.api(), c, Experiment{}), fmi2Error);
    EXPECT_NE(fmu.log_text().find("ch4_delay"), std::string::npos) << fmu.log_text();
    fmu.api().FreeInstance(c);
}
