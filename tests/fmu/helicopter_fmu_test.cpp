// Puma.fmu and Bo105.fmu through the C ABI: bad parameters refused at initialization with the
// parameter named in the log, and a hover-guess flight that behaves like a helicopter.
#include <gtest/gtest.h>

#include <cmath>

#include "fmu_loader.hpp"

using namespace rotorsim::test;

namespace {

class HelicopterFmu : public testing::TestWithParam<const char*> {
protected:
    void SetUp() override { fmu = std::make_unique<LoadedFmu>(std::string(ROTORSIM_FMU_DIR) + "/" + GetParam() + ".fmu"); }
    // Sets one parameter, initializes, and returns the ExitInitializationMode status.
    fmi2Status init_with(const char* name, double real_value, int int_value, bool is_integer) {
        fmi2Component c = fmu->instantiate();
        const fmi2ValueReference vr = fmu->vr(name);
        if (is_integer)
            fmu->api().SetInteger(c, &vr, 1, &int_value);
        else
            fmu->api().SetReal(c, &vr, 1, &real_value);
        const fmi2Status s = initialize(fmu->api(), c, {});
        fmu->api().FreeInstance(c);
        return s;
    }
    std::unique_ptr<LoadedFmu> fmu;
};

}  // namespace

TEST_P(HelicopterFmu, non_physical_parameters_are_refused_at_initialization_with_the_reason) {
    EXPECT_EQ(init_with("mass", -100.0, 0, false), fmi2Error);
    EXPECT_NE(fmu->log_text().find("parameter mass"), std::string::npos) << fmu->log_text();
    EXPECT_EQ(init_with("segments", 0, 0, true), fmi2Error);
    EXPECT_NE(fmu->log_text().find("parameter segments"), std::string::npos) << fmu->log_text();
    EXPECT_EQ(init_with("inflow_model", 0, 9, true), fmi2Error);
    EXPECT_NE(fmu->log_text().find("parameter inflow_model"), std::string::npos) << fmu->log_text();
    EXPECT_EQ(init_with("Ixx", -1.0, 0, false), fmi2Error);
    EXPECT_EQ(init_with("initial_altitude", 1e6, 0, false), fmi2Error);
    EXPECT_NE(fmu->log_text().find("initial_altitude"), std::string::npos) << fmu->log_text();
}

TEST_P(HelicopterFmu, lands_on_the_ground_under_its_own_weight_and_rests_on_its_gear) {
    // Collective at flat pitch (zero blade pitch at 3/4 radius: theta0 = -0.75 theta_tw with the
    // -0.14 rad twist of both data files) gives almost no thrust, so the helicopter drops 1 m onto
    // the ground and settles on its gear; at rest the gear carries the weight less the small
    // residual rotor thrust (measured: within 0.02 %; asserted within 1 %). (At theta0 = 0 the twisted blades
    // push down with over twice the weight: physics, not a gear problem.)
    fmi2Component c = fmu->instantiate();
    const fmi2ValueReference alt = fmu->vr("initial_altitude");
    const double one_metre_above = 1.0 + 2.0;  // gear is <= 2 m below the cg in both data files
    fmu->api().SetReal(c, &alt, 1, &one_metre_above);
    ASSERT_EQ(initialize(fmu->api(), c, {}), fmi2OK) << fmu->log_text();
    const std::vector<fmi2ValueReference> out = {fmu->vr("contact_force"), fmu->vr("altitude"), fmu->vr("velocity_down")};
    const fmi2ValueReference collective = fmu->vr("collective");
    const double flat_pitch = 0.75 * 0.14;
    fmu->api().SetReal(c, &collective, 1, &flat_pitch);
    const auto rows = run_steps(fmu->api(), c, 0.0, 0.01, 600, out);
    double mass = 0;
    const fmi2ValueReference m = fmu->vr("mass");
    fmu->api().GetReal(c, &m, 1, &mass);
    EXPECT_NEAR(rows.back()[0], mass * 9.80665, 0.01 * mass * 9.80665) << "gear load at rest";
    EXPECT_NEAR(rows.back()[2], 0.0, 0.01) << "at rest";
    double peak = 0;
    for (const auto& r : rows) peak = std::max(peak, r[0]);
    EXPECT_GT(peak, 1.2 * mass * 9.80665) << "a 1 m drop loads the gear beyond the static weight";
    fmu->api().FreeInstance(c);
}

TEST_P(HelicopterFmu, starts_trimmed_and_holds_the_trim_for_five_seconds) {
    // Issue 4: with the trimmed controls held, 5 s stay within 0.2 m/s and 0.2 deg of the trim
    // (no start-up transient). Puma from hover to 70 m/s; Bo105 to 60 m/s: beyond that the model
    // Bo105 has an aperiodic pitch divergence (time to double 0.65 s at 70 m/s; no rotor wake on
    // the tailplane, spec §12) that leaves 0.2 deg within 5 s from any residual at all; its growth
    // rate is checked against the linear model in tests/unit/trimmed_start.
    const std::vector<double> speeds = std::string(GetParam()) == "Puma" ? std::vector<double>{0.0, 20.0, 40.0, 70.0}
                                                                         : std::vector<double>{0.0, 20.0, 40.0, 60.0};
    for (double speed : speeds) {
        fmi2Component c = fmu->instantiate();
        const fmi2ValueReference sp = fmu->vr("trim_speed"), alt = fmu->vr("initial_altitude");
        const double altitude = 500.0;
        fmu->api().SetReal(c, &sp, 1, &speed);
        fmu->api().SetReal(c, &alt, 1, &altitude);
        ASSERT_EQ(initialize(fmu->api(), c, {}), fmi2OK) << fmu->log_text();
        const std::vector<fmi2ValueReference> out = {fmu->vr("u"), fmu->vr("v"), fmu->vr("w"), fmu->vr("roll"),
                                                     fmu->vr("pitch"), fmu->vr("heading"), fmu->vr("airspeed")};
        std::vector<double> start(out.size());
        fmu->api().GetReal(c, out.data(), out.size(), start.data());
        EXPECT_NEAR(start[6], speed, 1e-6) << "the trim is at the requested airspeed";
        const auto rows = run_steps(fmu->api(), c, 0.0, 0.01, 500, out);
        double worst_speed = 0, worst_angle = 0;
        for (const auto& row : rows) {
            for (int i = 0; i < 3; ++i) worst_speed = std::max(worst_speed, std::abs(row[i] - start[i]));
            for (int i = 3; i < 6; ++i) worst_angle = std::max(worst_angle, std::abs(row[i] - start[i]));
        }
        EXPECT_LT(worst_speed, 0.2) << GetParam() << " at " << speed << " m/s";
        EXPECT_LT(worst_angle * 180 / M_PI, 0.2) << GetParam() << " at " << speed << " m/s";
        std::printf("%s at %4.0f m/s: max deviation over 5 s %.4f m/s, %.4f deg\n", GetParam(), speed, worst_speed,
                    worst_angle * 180 / M_PI);
        fmu->api().FreeInstance(c);
    }
}

TEST_P(HelicopterFmu, trimmed_controls_are_outputs_and_the_inputs_start_at_them) {
    fmi2Component c = fmu->instantiate();
    const fmi2ValueReference sp = fmu->vr("trim_speed");
    const double speed = 30.0;
    fmu->api().SetReal(c, &sp, 1, &speed);
    ASSERT_EQ(initialize(fmu->api(), c, {}), fmi2OK);
    const std::vector<fmi2ValueReference> trim = {fmu->vr("trim_collective"), fmu->vr("trim_longitudinal_cyclic"),
                                                  fmu->vr("trim_lateral_cyclic"), fmu->vr("trim_tail_collective")};
    const std::vector<fmi2ValueReference> inputs = {fmu->vr("collective"), fmu->vr("longitudinal_cyclic"),
                                                    fmu->vr("lateral_cyclic"), fmu->vr("tail_collective")};
    std::vector<double> a(4), b(4);
    fmu->api().GetReal(c, trim.data(), 4, a.data());
    fmu->api().GetReal(c, inputs.data(), 4, b.data());
    EXPECT_EQ(a, b);
    EXPECT_GT(a[0], 0.1) << "a collective of several degrees";
    fmu->api().FreeInstance(c);
}

TEST_P(HelicopterFmu, a_trim_that_cannot_converge_refuses_initialization_with_the_reason) {
    fmi2Component c = fmu->instantiate();
    const fmi2ValueReference sp = fmu->vr("trim_speed");
    const double too_fast = 150.0;  // far beyond either aircraft's envelope (retreating-blade stall)
    fmu->api().SetReal(c, &sp, 1, &too_fast);
    EXPECT_EQ(initialize(fmu->api(), c, {}), fmi2Error);
    EXPECT_NE(fmu->log_text().find("trim"), std::string::npos) << fmu->log_text();
    fmu->api().FreeInstance(c);
}

INSTANTIATE_TEST_SUITE_P(Helicopters, HelicopterFmu, testing::Values("Puma", "Bo105"),
                         [](const auto& info) { return std::string(info.param); });

// Issue 6: "The constrained system's eigenvalues are computed at start-up and logged"; the
// helicopters log their start trim the same way (Model::initialization_report, logEvents).
TEST(StartUpReports, pilot_logs_its_constrained_eigenvalues_and_the_helicopter_its_trim) {
    LoadedFmu pilot(std::string(ROTORSIM_FMU_DIR) + "/SycosPilot.fmu");
    fmi2Component c = pilot.instantiate("pilot", true);
    ASSERT_EQ(initialize(pilot.api(), c, default_experiment(pilot.md())), fmi2OK) << pilot.log_text();
    EXPECT_NE(pilot.log_text().find("SYCOS constrained system at 20 m/s"), std::string::npos) << pilot.log_text();
    pilot.api().FreeInstance(c);

    LoadedFmu puma(std::string(ROTORSIM_FMU_DIR) + "/Puma.fmu");
    c = puma.instantiate("puma", true);
    ASSERT_EQ(initialize(puma.api(), c, {}), fmi2OK);
    EXPECT_NE(puma.log_text().find("converged"), std::string::npos) << puma.log_text();
    puma.api().FreeInstance(c);
    // With logging off nothing of it is sent (debug categories follow loggingOn).
    LoadedFmu quiet(std::string(ROTORSIM_FMU_DIR) + "/Puma.fmu");
    c = quiet.instantiate("quiet", false);
    ASSERT_EQ(initialize(quiet.api(), c, {}), fmi2OK);
    EXPECT_TRUE(quiet.log().empty()) << quiet.log_text();
    quiet.api().FreeInstance(c);
}
