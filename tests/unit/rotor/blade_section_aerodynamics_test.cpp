// Section aerodynamics at any angle (helicopter-model-spec.md §4.5, CHOICES 6-8).
#include <gtest/gtest.h>

#include <cmath>

#include "rotor/blade_section_aerodynamics.hpp"
#include "rotor_test_support.hpp"

using rotorsim::rotor::section_coefficients;
using rotorsim::rotor::SectionPolar;
using rotorsim::rotor::wrap_angle;
using rotor_test::kDeg;
using rotor_test::kPi;

namespace {
SectionPolar bo105_polar() {
    SectionPolar p;
    p.lift_slope = 6.113;
    return p;
}
}  // namespace

TEST(BladeSectionAerodynamics, small_angle_branch_is_linear_lift_and_bailey_polar_spec_4_5_MT) {
    const SectionPolar p = bo105_polar();
    for (double a_deg : {-10.0, -3.0, 0.0, 4.0, 13.9}) {
        const double a = a_deg * kDeg;
        const auto c = section_coefficients(p, a, 0.0);
        EXPECT_NEAR(c.lift, 6.113 * a, 1e-14);
        EXPECT_NEAR(c.drag, 0.0087 - 0.0216 * a + 0.4 * a * a, 1e-15);
    }
}

TEST(BladeSectionAerodynamics, flat_plate_values_at_large_angles_spec_4_5_CHOICE_7_MT) {
    const SectionPolar p = bo105_polar();
    const auto c90 = section_coefficients(p, 90.0 * kDeg, 0.0);
    EXPECT_NEAR(c90.lift, 0.0, 1e-14);
    EXPECT_NEAR(c90.drag, 2.0, 1e-14);  // C_d(90 deg) = D + E = 2 (flat plate)
    const auto c45 = section_coefficients(p, -45.0 * kDeg, 0.0);
    EXPECT_NEAR(c45.lift, -1.1, 1e-14);
    EXPECT_NEAR(c45.drag, 1.0, 1e-14);
    // Reversed flow: C_d floored at c_d0 at exactly 180 deg, lift zero.
    const auto c180 = section_coefficients(p, kPi, 0.0);
    EXPECT_NEAR(c180.lift, 0.0, 1e-14);
    EXPECT_NEAR(c180.drag, 0.0087, 1e-15);
}

TEST(BladeSectionAerodynamics, hard_switch_reproduces_thesis_jump_at_14_deg_spec_4_5_CHOICE_8) {
    SectionPolar p = bo105_polar();
    p.blend_width = 0.0;
    const double a = 14.0 * kDeg;
    EXPECT_NEAR(section_coefficients(p, a, 0.0).lift, 1.49, 0.005);          // thesis: 1.49
    EXPECT_NEAR(section_coefficients(p, a + 1e-9, 0.0).lift, 0.52, 0.005);   // thesis: 0.52
}

TEST(BladeSectionAerodynamics, coefficients_are_finite_periodic_and_continuous_at_any_angle_incl_reversed_flow) {
    const SectionPolar p = bo105_polar();
    // Continuity: the largest jump over a 1e-7 rad step anywhere in [-3pi, 3pi] (through +-180 deg and
    // the blend edges) is bounded by the largest slope (|dC_l/dalpha| <= a0 + blend term ~ 10) x step.
    const double h = 1e-7;
    double worst = 0.0;
    for (double a = -3.0 * kPi; a < 3.0 * kPi; a += 0.37e-3) {
        const auto c0 = section_coefficients(p, a, 0.0), c1 = section_coefficients(p, a + h, 0.0);
        ASSERT_TRUE(std::isfinite(c0.lift) && std::isfinite(c0.drag));
        worst = std::fmax(worst, std::fmax(std::fabs(c1.lift - c0.lift), std::fabs(c1.drag - c0.drag)));
        // 2 pi periodic
        const auto cp = section_coefficients(p, a + 2.0 * kPi, 0.0);
        ASSERT_NEAR(cp.lift, c0.lift, 1e-12);
        ASSERT_NEAR(cp.drag, c0.drag, 1e-12);
    }
    EXPECT_LT(worst, 20.0 * h);
    // Exactly at +-180 deg from both sides.
    const auto a = section_coefficients(p, kPi - 1e-9, 0.0), b = section_coefficients(p, -kPi + 1e-9, 0.0);
    EXPECT_NEAR(a.lift, b.lift, 1e-8);
    EXPECT_NEAR(a.drag, b.drag, 1e-12);
    EXPECT_NEAR(wrap_angle(kPi), kPi, 1e-15);
    EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-15);
    EXPECT_NEAR(wrap_angle(7.0 * kPi / 2.0), -kPi / 2.0, 1e-14);
}

TEST(BladeSectionAerodynamics, prandtl_glauert_option_raises_lift_slope_by_one_over_root_one_minus_m2) {
    SectionPolar p = bo105_polar();
    p.mach_correction = rotorsim::rotor::MachCorrection::prandtl_glauert;
    const double a = 5.0 * kDeg;
    EXPECT_NEAR(section_coefficients(p, a, 0.6).lift, 6.113 * a / 0.8, 1e-13);
    EXPECT_NEAR(section_coefficients(p, a, 0.0).lift, 6.113 * a, 1e-13);
}
