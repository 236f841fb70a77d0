// The rigid (non-flapping) blade-element rotor of the ducted fan (rotor/rigid_rotor.hpp) against
// closed-form blade-element theory and its own symmetries.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotor/rigid_rotor.hpp"

using namespace rotorsim::rotor;

namespace {

// Rectangular blades from the shaft, a linear section with no drag and no stall: the conditions
// of the closed-form ("level-1") integrals.
RigidRotorParameters linear_rotor() {
    RigidRotorParameters p;
    p.blade_count = 3;
    p.radius = 0.5;
    p.rotor_speed = 324.6;
    p.root_cutout = 0.0;
    p.root_chord = p.tip_chord = 0.08;
    p.twist = -0.1745;
    p.section.lift_slope = 5.73;
    p.section.cd0 = p.section.cd1 = p.section.cd2 = 0.0;
    p.section.blend_start = 1.5;  // rad: never reached, the section stays linear
    p.section.blend_width = 0.0;
    p.radial_points = 16;
    p.azimuth_points = 32;
    return p;
}

}  // namespace

// Padfield, Helicopter Flight Dynamics (2nd ed.) eq. 3.64 (uniform inflow, no flapping):
// C_T / (a sigma) = 1/2 [theta0 (1/3 + mu^2/2) + theta_tw/4 (1 + mu^2) + (mu_z - lambda_0)/2].
// The blade element keeps the exact inflow angle and U^2 = U_T^2 + U_P^2, which the closed form
// linearises: at lambda = 0.01 the difference is of order lambda^2, well under 0.2 %.
TEST(RigidRotor, thrust_matches_closed_form_blade_element_theory_in_hover_and_edgewise_flight) {
    const RigidRotor rotor(linear_rotor());
    const auto& p = rotor.parameters();
    const double tip = p.rotor_speed * p.radius, rho = 1.225;
    const double sigma = p.blade_count * p.root_chord / (std::numbers::pi * p.radius);
    EXPECT_NEAR(rotor.solidity(), sigma, 1e-12);
    // mu <= 0.1: the closed form ignores the reverse-flow circle, which the element model does not.
    for (double mu : {0.0, 0.05, 0.1}) {
        RigidRotorInput in;
        in.u = mu * tip;
        in.theta0 = 0.2;
        in.axial_inflow = 0.01 * tip;
        in.density = rho;
        const double ct = rotor.loads(in).thrust() / (rho * rotor.disc_area() * tip * tip);
        const double closed = 0.5 * p.section.lift_slope * sigma *
                              (in.theta0 * (1.0 / 3.0 + mu * mu / 2.0) + p.twist / 4.0 * (1.0 + mu * mu) - 0.01 / 2.0);
        EXPECT_GT(closed, 0.0);
        EXPECT_NEAR(ct, closed, 2e-3 * closed) << "mu = " << mu;
    }
}

// A rigid rotor's hub moment is in phase with the cyclic pitch: theta1c (more pitch at psi = 0,
// the tail) gives M_y = -N_b rho c a Omega^2 theta1c R^4 / 16 in hover (the integral of
// r dL cos psi with dL = 1/2 rho (Omega r)^2 c a theta1c cos psi), and no rolling moment.
TEST(RigidRotor, cyclic_pitch_gives_the_in_phase_hub_moment_of_closed_form_theory) {
    const RigidRotor rotor(linear_rotor());
    const auto& p = rotor.parameters();
    RigidRotorInput in;
    in.theta0 = 0.12;
    in.theta1c = 0.02;
    in.axial_inflow = 0.001 * p.rotor_speed * p.radius;
    const auto l = rotor.loads(in);
    const double closed = -p.blade_count * 1.225 * p.root_chord * p.section.lift_slope * p.rotor_speed * p.rotor_speed *
                          in.theta1c * std::pow(p.radius, 4) / 16.0;
    EXPECT_NEAR(l.moment[1], closed, 2e-3 * std::fabs(closed));
    EXPECT_LT(std::fabs(l.moment[0]), 1e-9 * std::fabs(closed)) << "theta1c alone rolls nothing in hover";
}

// The azimuth grid is a multiple of 4: an edgewise velocity turned 90 deg about the shaft turns
// the in-plane force and hub moment with it, to rounding (the basis of the hover symmetry X_u =
// Y_v, L_v = -M_u of seed 002 eq. 8).
TEST(RigidRotor, loads_turn_with_the_edgewise_velocity_by_90_degrees) {
    RigidRotorParameters p = linear_rotor();
    p.section = SectionPolar{};  // the real polar, with drag and the large-angle blend
    p.section.lift_slope = 5.73;
    p.azimuth_points = 16;
    p.radial_points = 8;
    p.root_cutout = 0.05;
    p.tip_chord = 0.06;
    const RigidRotor rotor(p);
    RigidRotorInput a;
    a.theta0 = 0.35;
    a.axial_inflow = 25.0;
    a.u = 7.0;
    a.q = 0.3;
    RigidRotorInput b = a;  // the same flight turned by +90 deg: x -> y, y -> -x
    b.u = 0.0;
    b.v = 7.0;
    b.q = 0.0;
    b.p = -0.3;
    const auto la = rotor.loads(a), lb = rotor.loads(b);
    const double f = std::fabs(la.thrust()), m = std::fabs(la.torque());
    EXPECT_NEAR(lb.force[1], la.force[0], 1e-12 * f);
    EXPECT_NEAR(lb.force[0], -la.force[1], 1e-12 * f);
    EXPECT_NEAR(lb.force[2], la.force[2], 1e-12 * f);
    EXPECT_NEAR(lb.moment[1], la.moment[0], 1e-12 * m * 10);
    EXPECT_NEAR(lb.moment[0], -la.moment[1], 1e-12 * m * 10);
    EXPECT_NEAR(lb.moment[2], la.moment[2], 1e-12 * m);
}

// The ducted fan's quadrature (16 Gauss points, 16 azimuths) against a fine one (48, 32) at its
// hover blade angles: the inner sections sit in the large-angle blend, so the radial integrand is
// only piecewise smooth and Gauss converges slowly (measured: 8 points 1 %, 16 points 0.15 %).
TEST(RigidRotor, the_data_files_quadrature_is_within_0_2_percent_of_a_fine_one) {
    RigidRotorParameters coarse;
    coarse.section.lift_slope = 5.73;
    coarse.tip_chord = 0.0889;
    coarse.twist = -0.1745;
    coarse.radial_points = 16;
    RigidRotorParameters fine = coarse;
    fine.radial_points = 48;
    fine.azimuth_points = 32;
    const RigidRotor rc(coarse), rf(fine);
    for (double u : {0.0, 10.0}) {
        RigidRotorInput in;
        in.theta0 = 0.42;
        in.theta1c = -0.1;
        in.axial_inflow = 28.0;
        in.u = u;
        const auto a = rc.loads(in), b = rf.loads(in);
        EXPECT_NEAR(a.thrust(), b.thrust(), 2e-3 * std::fabs(b.thrust())) << u;
        EXPECT_NEAR(a.torque(), b.torque(), 2e-3 * std::fabs(b.torque())) << u;
        EXPECT_NEAR(a.moment[1], b.moment[1], 2e-3 * std::fabs(b.moment[1])) << u;
    }
}

TEST(RigidRotor, refuses_an_azimuth_grid_without_the_quarter_points) {
    RigidRotorParameters p;
    p.azimuth_points = 18;
    EXPECT_THROW(RigidRotor{p}, std::exception);
}
