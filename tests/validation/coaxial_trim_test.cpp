// The coaxial helicopter of src/vehicle/data/coaxial.toml (issue 10): a configuration no code
// knows about, defined only by its data file, trimmed from hover to 40 m/s with the yaw balanced
// by differential collective; its hover power against coaxial momentum theory; and the mirror
// symmetry of the lateral-directional trim when both rotor senses are reversed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "analysis/rotorcraft_trim.hpp"
#include "vehicle/components/blade_element_rotor.hpp"
#include "vehicle/data_table.hpp"
#include "vehicle/rotorcraft_model.hpp"

using namespace rotorsim;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<analysis::TrimResult> sweep_0_to_40(vehicle::RotorcraftModel& m) {
    std::vector<analysis::FlightCondition> points;
    for (double v : {0.0, 10.0, 20.0, 30.0, 40.0}) {
        analysis::FlightCondition fc;
        fc.speed = v;
        points.push_back(fc);
    }
    return analysis::trim_sweep(m, points);
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
    return s;
}

}  // namespace

TEST(CoaxialHelicopter, trims_from_hover_to_40_mps_with_zero_net_yaw_moment) {
    vehicle::RotorcraftModel m(vehicle::builtin_configuration("coaxial"));
    const auto trims = sweep_0_to_40(m);
    for (const auto& t : trims) {
        ASSERT_TRUE(t.converged) << t.message;
        // Every raw residual (accelerations, flap accelerations, inflow rates) below 1e-8.
        for (std::size_t i = 0; i < t.residuals.size(); ++i)
            EXPECT_LT(std::abs(t.residuals[i]), 1e-8) << t.residual_names[i] << " at " << t.condition.speed << " m/s";
        // Zero net yaw moment: r_dot (residual 5) vanishes, and it is the differential collective
        // that balances the two rotor torques (no tail rotor): the torques are equal and opposite
        // to within the small yaw moments of the fins and fuselage.
        EXPECT_EQ(t.residual_names[5], "r_dot");
        EXPECT_LT(std::abs(t.derivatives[5]), 1e-8);
        const double qu = t.output("upper_rotor.torque"), ql = t.output("lower_rotor.torque");
        EXPECT_GT(qu, 0.0);
        EXPECT_GT(ql, 0.0);
        if (t.condition.speed == 0.0) {
            EXPECT_NEAR(qu, ql, 1e-3 * qu) << "hover: nothing else makes a yaw moment";
        }
    }
}

// Hover power against momentum theory with the coaxial interference factor. kappa_int = 1.2657:
// Leishman's momentum theory for a torque-balanced coaxial with the lower rotor in the fully
// developed slipstream of the upper (Leishman & Syal, "Figure of merit definition for coaxial
// rotors", JAHS 53(3), 2008; Leishman & Ananthan, AHS Forum 62, 2006), the induced power relative
// to the two rotors' isolated induced powers at the same thrusts. Profile power per rotor
// sigma Cd0/8 rho A (Omega R)^3 with the section's Cd0 = 0.0087. The model's interference is the
// momentum/continuity form (lower rotor sees the upper's induced velocity as a climb), which is
// not the formula the factor comes from: agreement within 10 % is the check.
TEST(CoaxialHelicopter, hover_power_is_within_10_percent_of_coaxial_momentum_theory) {
    vehicle::RotorcraftModel m(vehicle::builtin_configuration("coaxial"));
    analysis::FlightCondition hover;
    const auto t = analysis::trim(m, hover);
    ASSERT_TRUE(t.converged) << t.message;
    const auto& upper = static_cast<const vehicle::BladeElementRotor&>(m.component(m.component_index("upper_rotor")));
    const auto& p = upper.rotor().parameters();
    const double rho = 1.225, area = kPi * p.radius * p.radius, tip = p.rotor_speed * p.radius;
    const double tu = t.output("upper_rotor.thrust"), tl = t.output("lower_rotor.thrust");
    const double kappa_int = 1.2657;
    const double induced = kappa_int * (std::pow(tu, 1.5) + std::pow(tl, 1.5)) / std::sqrt(2.0 * rho * area);
    const double sigma = p.blade_count * p.chord / (kPi * p.radius);
    const double profile = 2.0 * sigma * 0.0087 / 8.0 * rho * area * tip * tip * tip;
    const double expected = induced + profile;
    const double power = t.output("upper_rotor.power") + t.output("lower_rotor.power");
    std::printf("coaxial hover: T_u %.0f N, T_l %.0f N (upper %.1f %%), power %.1f kW, momentum theory %.1f kW "
                "(induced %.1f, profile %.1f), ratio %.3f\n",
                tu, tl, 100.0 * tu / (tu + tl), power / 1e3, expected / 1e3, induced / 1e3, profile / 1e3, power / expected);
    EXPECT_NEAR(power / expected, 1.0, 0.10);
    // Torque balance puts more thrust on the upper rotor: the same momentum theory gives
    // T_u/T_l = 1.4376, 59.0 % on the upper rotor (coaxial-sources.md §2.1, after Leishman & Syal).
    EXPECT_GT(tu, tl);
    EXPECT_NEAR(tu / (tu + tl), 0.590, 0.02);
    // The thrusts carry the weight (hover, no download model: the fuselage sees no rotor wake).
    EXPECT_NEAR(tu + tl, m.mass * 9.80665, 0.01 * m.mass * 9.80665);
}

// Reversing both rotor senses (and with them the mirrored lateral cyclic mixing) is the mirror
// image of the vehicle in its x-z plane: the lateral-directional trim (v, p, r, roll, lateral
// cyclic, pedal) changes sign, the longitudinal trim is unchanged. Level forward flight at
// 30 m/s (the fins and fuselage are symmetric).
TEST(CoaxialHelicopter, reversing_both_rotor_senses_mirrors_the_lateral_directional_trim) {
    const std::string text(vehicle::builtin_vehicle_data("coaxial"));
    std::string mirrored = replace_all(text, "rotation = 1 ", "rotation = X ");
    mirrored = replace_all(mirrored, "rotation = -1\n", "rotation = 1\n");
    mirrored = replace_all(mirrored, "rotation = X ", "rotation = -1 ");
    mirrored = replace_all(mirrored, "{ control = \"lateral_cyclic\", gain = 1.0 }", "{ control = \"lateral_cyclic\", gain = Y }");
    mirrored = replace_all(mirrored, "{ control = \"lateral_cyclic\", gain = -1.0 }", "{ control = \"lateral_cyclic\", gain = 1.0 }");
    mirrored = replace_all(mirrored, "{ control = \"lateral_cyclic\", gain = Y }", "{ control = \"lateral_cyclic\", gain = -1.0 }");
    mirrored = replace_all(mirrored, "{ control = \"pedal\", gain = 1.0 }", "{ control = \"pedal\", gain = Z }");
    mirrored = replace_all(mirrored, "{ control = \"pedal\", gain = -1.0 }", "{ control = \"pedal\", gain = 1.0 }");
    mirrored = replace_all(mirrored, "{ control = \"pedal\", gain = Z }", "{ control = \"pedal\", gain = -1.0 }");
    ASSERT_NE(mirrored, text);
    vehicle::RotorcraftModel a(vehicle::builtin_configuration("coaxial"));
    vehicle::RotorcraftModel b(vehicle::read_configuration(vehicle::DataTable(mirrored, "coaxial-mirrored.toml")));
    analysis::FlightCondition fc;
    fc.speed = 30.0;
    // Continuation from hover for both (a cold start at 30 m/s would do as well; this is the
    // same path for the two).
    const auto ta = sweep_0_to_40(a)[3], tb = sweep_0_to_40(b)[3];
    ASSERT_TRUE(ta.converged && tb.converged);
    const double tol = 1e-7;
    EXPECT_NEAR(tb.control("collective"), ta.control("collective"), tol);
    EXPECT_NEAR(tb.control("longitudinal_cyclic"), ta.control("longitudinal_cyclic"), tol);
    EXPECT_NEAR(tb.pitch, ta.pitch, tol);
    EXPECT_NEAR(tb.u, ta.u, 1e-6);
    EXPECT_NEAR(tb.w, ta.w, 1e-6);
    EXPECT_NEAR(tb.control("lateral_cyclic"), -ta.control("lateral_cyclic"), tol);
    EXPECT_NEAR(tb.control("pedal"), -ta.control("pedal"), tol);
    EXPECT_NEAR(tb.roll, -ta.roll, tol);
    EXPECT_NEAR(tb.v, -ta.v, 1e-6);
    // The roll and pedal trims are not trivially zero, so the check has something to mirror.
    EXPECT_GT(std::abs(ta.roll), 1e-4);
    EXPECT_GT(std::abs(ta.control("pedal")), 1e-4);
}
