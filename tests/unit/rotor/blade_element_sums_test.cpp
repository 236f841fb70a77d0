// blade_element_sums (the vectorised blade-element inner loop, issue 17) against the plain loop it
// replaced: one element at a time, std::atan2, the general section model, sums in segment order.
// The vector pass rounds differently only in its atan2 (one division instead of two) and that is
// ~1e-16 rad; the bound below, 1e-13 of the sum of magnitudes, is what the rotor's regression
// references allow after accumulation (tests/regression), with room for 40 segments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "rotor/blade_element_sums.hpp"

using namespace rotorsim::rotor;

namespace {

struct Reference {
    BladeElementSums sums;
    BladeElementSums magnitude;  // the same sums of |terms|: the scale of the rounding
    int common = 0;              // elements in the vector pass's domain (small angle, |phi| <= 45 deg)
};

Reference plain_loop(const std::vector<double>& r, const std::vector<double>& rb, const std::vector<double>& tw,
                     const std::vector<double>& c_dr, const BladeElementKinematics& b, const SectionPolar& polar,
                     double half_rho, double inv_a) {
    Reference out;
    for (std::size_t j = 0; j < r.size(); ++j) {
        const double vi = b.vi0 + r[j] * b.vi1;
        const double ut = b.at + rb[j] * b.bt - vi * b.kt;
        const double up = b.ap + rb[j] * b.bp + vi * b.kp;
        const double alpha = b.theta + tw[j] - std::atan2(up, ut);
        if (ut > 0 && std::fabs(up) <= ut && std::fabs(alpha - polar.zero_lift_angle) <= polar.blend_start) ++out.common;
        const double uu = std::sqrt(ut * ut + up * up);
        const SectionCoefficients co = section_coefficients(polar, alpha, uu * inv_a);
        const double qu = half_rho * c_dr[j] * uu;
        const double fn = qu * (co.lift * ut - co.drag * up), ft = -qu * (co.lift * up + co.drag * ut);
        out.sums.fn += fn;
        out.sums.ft += ft;
        out.sums.rfn += rb[j] * fn;
        out.sums.rft += rb[j] * ft;
        out.magnitude.fn += std::fabs(fn);
        out.magnitude.ft += std::fabs(ft);
        out.magnitude.rfn += std::fabs(rb[j] * fn);
        out.magnitude.rft += std::fabs(rb[j] * ft);
    }
    return out;
}

struct Blade {
    std::vector<double> r, rb, tw, c_dr;
};

Blade make_blade(std::size_t n, double radius, double hinge, double twist) {
    Blade b;
    for (std::size_t j = 0; j < n; ++j) {
        const double r = hinge + (radius - hinge) * (j + 0.5) / n;
        b.r.push_back(r);
        b.rb.push_back(r - hinge);
        b.tw.push_back(twist * r / radius);
        b.c_dr.push_back(0.54 * (radius - hinge) / n);
    }
    return b;
}

void expect_close(const BladeElementSums& a, const Reference& ref, const char* what) {
    const double tol = 1e-13;
    EXPECT_NEAR(a.fn, ref.sums.fn, tol * ref.magnitude.fn) << what;
    EXPECT_NEAR(a.ft, ref.sums.ft, tol * ref.magnitude.ft) << what;
    EXPECT_NEAR(a.rfn, ref.sums.rfn, tol * ref.magnitude.rfn) << what;
    EXPECT_NEAR(a.rft, ref.sums.rft, tol * ref.magnitude.rft) << what;
}

}  // namespace

TEST(BladeElementSums, matches_the_plain_loop_over_random_blades_in_every_flow_regime) {
    std::mt19937_64 g(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int general_blades = 0, common = 0, elements = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        const std::size_t n = 1 + trial % 40;  // through the vector width and the 32-segment chunk
        const Blade bl = make_blade(n, 7.5, 0.38 * (trial % 2), -0.14);
        SectionPolar polar;
        if (trial % 3 == 0) polar.mach_correction = MachCorrection::prandtl_glauert;
        if (trial % 7 == 0) polar.blend_width = 0.0;  // the thesis's hard switch
        polar.zero_lift_angle = trial % 5 == 0 ? -0.02 : 0.0;
        // Hover to high speed: U_T = Omega r + mu Omega R sin(psi) may reverse inboard; U_P from
        // inflow and flapping; theta from the collective and cyclic, sometimes past the stall blend.
        const double om = 27.0, omR = om * 7.5, mu = 0.5 * (u(g) + 1.0) * (trial % 4 == 0 ? 1.2 : 0.4);
        BladeElementKinematics b;
        b.at = mu * omR * u(g);
        b.bt = om * (1.0 + 0.01 * u(g));
        b.kt = 0.05 * u(g);
        b.ap = (trial % 6 == 0 ? 60.0 : 15.0) * u(g);
        b.bp = 3.0 * u(g);
        b.kp = 1.0;
        b.vi0 = 0.05 * omR * (1.0 + u(g));
        b.vi1 = 0.02 * om * u(g);
        b.theta = (trial % 8 == 0 ? 0.6 : 0.3) * u(g);
        const double half_rho = 0.6125, inv_a = 1.0 / 340.3;
        const SegmentTable table(bl.r, bl.rb, bl.tw, bl.c_dr);
        const double inv_a_used = polar.mach_correction == MachCorrection::none ? 0.0 : inv_a;  // as MainRotor
        const BladeElementSums got = blade_element_sums(table.columns(), b, polar, half_rho, inv_a_used);
        const Reference ref = plain_loop(bl.r, bl.rb, bl.tw, bl.c_dr, b, polar, half_rho, inv_a_used);
        common += ref.common;
        elements += static_cast<int>(n);
        expect_close(got, ref, ("trial " + std::to_string(trial)).c_str());
        if (std::fabs(b.at) > om * 3.0) ++general_blades;
    }
    EXPECT_GT(general_blades, 100);  // the draw does reach reversed flow
    // ... and a good share of the elements are the common kind, so the vector pass is checked too.
    std::printf("%d of %d elements in the vector pass's domain\n", common, elements);
    EXPECT_GT(common, elements / 3);
}

TEST(BladeElementSums, zero_infinite_and_nan_velocities_behave_like_the_plain_loop) {
    const Blade bl = make_blade(15, 7.5, 0.0, -0.14);
    const SegmentTable table(bl.r, bl.rb, bl.tw, bl.c_dr);
    const SectionPolar polar;
    const double inf = std::numeric_limits<double>::infinity();
    BladeElementKinematics still;  // no velocity at all: atan2(0, 0) = 0, zero loads
    const BladeElementSums zero = blade_element_sums(table.columns(), still, polar, 0.6125, 0.0);
    EXPECT_EQ(zero.fn, 0.0);
    EXPECT_EQ(zero.rft, 0.0);
    BladeElementKinematics hover;
    hover.bt = 27.0;
    hover.vi0 = 10.0;
    hover.kp = 1.0;
    hover.theta = 0.2;
    for (double bad : {inf, -inf, std::nan("")}) {
        BladeElementKinematics b = hover;
        b.ap = bad;
        const BladeElementSums got = blade_element_sums(table.columns(), b, polar, 0.6125, 0.0);
        const Reference ref = plain_loop(bl.r, bl.rb, bl.tw, bl.c_dr, b, polar, 0.6125, 0.0);
        EXPECT_EQ(std::isnan(got.fn), std::isnan(ref.sums.fn)) << bad;
        EXPECT_EQ(std::isnan(got.rft), std::isnan(ref.sums.rft)) << bad;
        if (!std::isnan(ref.sums.fn)) {
            EXPECT_EQ(got.fn, ref.sums.fn) << bad;
        }
    }
    // A NaN pitch: the section model's blend weight is NaN and both of its branches are skipped, so
    // the plain loop gives zero loads; so must the vector pass (the FMUs reject NaN inputs before).
    BladeElementKinematics b = hover;
    b.theta = std::nan("");
    const Reference ref = plain_loop(bl.r, bl.rb, bl.tw, bl.c_dr, b, polar, 0.6125, 0.0);
    const BladeElementSums got = blade_element_sums(table.columns(), b, polar, 0.6125, 0.0);
    EXPECT_EQ(got.fn, ref.sums.fn);
    EXPECT_EQ(got.ft, ref.sums.ft);
}

TEST(BladeElementSums, pads_the_columns_to_whole_vectors_with_inert_segments) {
    for (std::size_t n : {1u, 4u, 15u, 16u, 33u}) {
        const Blade bl = make_blade(n, 7.5, 0.0, -0.14);
        const SegmentTable table(bl.r, bl.rb, bl.tw, bl.c_dr);
        const SegmentColumns c = table.columns();
        EXPECT_EQ(c.count, n);
        EXPECT_EQ(c.padded_count % SegmentTable::kVectorWidth, 0u);
        EXPECT_LT(c.padded_count - c.count, SegmentTable::kVectorWidth);
        for (std::size_t j = c.count; j < c.padded_count; ++j) EXPECT_EQ(c.c_dr[j], 0.0);
    }
    EXPECT_THROW(SegmentTable({}, {}, {}, {}), std::invalid_argument);
    EXPECT_THROW(SegmentTable({1.0}, {1.0}, {0.0}, {}), std::invalid_argument);
}
