// Helicopter trim against the thesis's qualitative results (digest §10.7-10.9), the spec's
// prototype oracles (helicopter-model-spec.md §10.1, "(P)") and published data (NASA CR-3144,
// Padfield flight test via puma-bo105-config.md §3).
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

#include "analysis/rotorcraft_trim.hpp"
#include "analysis/published_trim_data.hpp"
#include "test_angles.hpp"

using namespace rotorsim;
using analysis::FlightCondition;
using analysis::TrimResult;

namespace {

using rotorsim::test::kDegPerRad;
constexpr double kKt = 1852.0 / 3600.0;

std::vector<TrimResult> sweep(const std::string& vehicle, double v0, double v1, double dv, double chi = 0.0,
                              int inflow = 0) {
    vehicle::RotorcraftModel m(vehicle::builtin_configuration(vehicle));
    m.parameter("main_rotor.inflow_model").integer = inflow;
    m.initialize(0);
    std::vector<FlightCondition> pts;
    for (double v = v0; v <= v1 + 1e-9; v += dv) {
        FlightCondition f;
        f.speed = v;
        f.chi = chi;
        pts.push_back(f);
    }
    return analysis::trim_sweep(m, pts);
}

double max_raw_residual(const TrimResult& r) {
    double x = 0;
    for (double v : r.residuals) x = std::max(x, std::abs(v));
    return x;
}

const TrimResult& at(const std::vector<TrimResult>& s, double v) {
    for (const auto& r : s)
        if (std::abs(r.condition.speed - v) < 1e-6) return r;
    throw std::runtime_error("speed not in sweep");
}

}  // namespace

TEST(PumaTrim, forward_sweep_0_to_80_mps_converges_everywhere_with_the_thesis_trends) {
    const auto s = sweep("puma", 0, 80, 2);
    ASSERT_EQ(s.size(), 41u);
    for (const auto& r : s) {
        ASSERT_TRUE(r.converged) << r.message;
        EXPECT_LT(max_raw_residual(r), 1e-7) << r.message;  // thesis Table C.1 fuselage accuracy
    }
    // Power bucket (thesis §5.4.1, Fig. 5.5): collective minimum inside the range, well below both ends.
    auto it = std::min_element(s.begin(), s.end(),
                               [](auto& a, auto& b) { return a.control("collective") < b.control("collective"); });
    EXPECT_GT(it->condition.speed, 25.0);
    EXPECT_LT(it->condition.speed, 50.0);
    EXPECT_GT((s.front().control("collective") - it->control("collective")) * kDegPerRad, 1.5);
    EXPECT_GT((s.back().control("collective") - it->control("collective")) * kDegPerRad, 1.5);
    // Longitudinal cyclic moves forward at every step (R-frame theta1s decreasing; Fig. 5.6).
    for (std::size_t i = 1; i < s.size(); ++i)
        EXPECT_LT(s[i].control("longitudinal_cyclic"), s[i - 1].control("longitudinal_cyclic")) << i;
    // Lateral cyclic bump near 15-20 m/s (Fig. 5.7): a local maximum there and a local minimum after it.
    std::size_t imax = 0;
    for (std::size_t i = 1; i < 20; ++i)
        if (s[i].control("lateral_cyclic") > s[imax].control("lateral_cyclic")) imax = i;
    EXPECT_GE(s[imax].condition.speed, 12.0);
    EXPECT_LE(s[imax].condition.speed, 22.0);
    std::size_t imin = imax;
    for (std::size_t i = imax; i < 30; ++i)
        if (s[i].control("lateral_cyclic") < s[imin].control("lateral_cyclic")) imin = i;
    EXPECT_GT(s[imin].condition.speed, 28.0);
    EXPECT_LT(s[imin].control("lateral_cyclic"), s[imax].control("lateral_cyclic") - 0.1 / kDegPerRad);
    EXPECT_GT(s.back().control("lateral_cyclic"), s[imin].control("lateral_cyclic"));

    // Spec §10.1 (P) table, Puma 5805 kg, psi1 = 0, 3-state inflow; the spec expects agreement to
    // about 0.05 deg below 40 m/s and 0.2 deg above.
    struct Row { double v, th0, th1s, th1c, thT, pitch, roll; };
    const Row rows[] = {{0, 15.15, 3.40, 0.54, 9.46, 1.59, 2.79},     {20, 13.11, 1.85, 2.05, 4.87, 1.08, 1.26},
                        {40, 12.55, 0.51, 1.78, 2.68, -0.17, 0.80},   {60, 13.86, -1.65, 2.05, 2.63, -1.82, 0.91},
                        {80, 17.20, -5.80, 2.89, 3.59, -3.63, 1.44}};
    for (const auto& row : rows) {
        const auto& r = at(s, row.v);
        const double tol = row.v < 40 ? 0.05 : 0.2;
        EXPECT_NEAR(r.control("collective") * kDegPerRad, row.th0, tol) << row.v;
        EXPECT_NEAR(r.control("longitudinal_cyclic") * kDegPerRad, row.th1s, tol) << row.v;
        EXPECT_NEAR(r.control("lateral_cyclic") * kDegPerRad, row.th1c, tol) << row.v;
        EXPECT_NEAR(r.control("tail_collective") * kDegPerRad, row.thT, tol) << row.v;
        EXPECT_NEAR(r.pitch * kDegPerRad, row.pitch, tol) << row.v;
        EXPECT_NEAR(r.roll * kDegPerRad, row.roll, tol) << row.v;
    }
}

TEST(PumaTrim, sideward_flight_both_sides_converges_and_reports_the_tail_rotor_fold) {
    for (double side : {+1.0, -1.0}) {
        const auto s = sweep("puma", 0, 30, 2, side * std::numbers::pi / 2);
        bool lower_seen = false;
        for (const auto& r : s) {
            ASSERT_TRUE(r.converged) << r.message;
            EXPECT_LT(max_raw_residual(r), 1e-7);
            EXPECT_LT(std::abs(r.control("tail_collective") * kDegPerRad), 30.0) << r.condition.speed;  // bounded
            if (r.output("tail_rotor.lower_branch") != 0) lower_seen = true;
        }
        if (side > 0) {
            // Spec §6.2/§10.1 (P): the normal branch folds near 20.5 m/s; beyond it only the lower
            // branch exists, and the sweep must say that it changed branch.
            EXPECT_TRUE(lower_seen);
            EXPECT_FALSE(at(s, 20).output("tail_rotor.lower_branch") != 0);
            EXPECT_TRUE(at(s, 22).output("tail_rotor.lower_branch") != 0);
            EXPECT_NE(at(s, 22).note.find("branch changed"), std::string::npos) << at(s, 22).note;
            EXPECT_TRUE(at(s, 20).output("tail_rotor.vortex_ring") != 0);  // flagged before the fold
            EXPECT_NEAR(at(s, 10).control("tail_collective") * kDegPerRad, 6.19, 0.05);
            EXPECT_NEAR(at(s, 20).control("tail_collective") * kDegPerRad, 1.33, 0.05);
            EXPECT_NEAR(at(s, 30).control("tail_collective") * kDegPerRad, -14.58, 0.2);
            EXPECT_NEAR(at(s, 30).roll * kDegPerRad, 10.10, 0.2);
            EXPECT_NEAR(at(s, 30).control("collective") * kDegPerRad, 14.35, 0.2);
        } else {
            EXPECT_FALSE(lower_seen);
            for (std::size_t i = 1; i < s.size(); ++i)
                EXPECT_GT(s[i].control("tail_collective"), s[i - 1].control("tail_collective"));
            EXPECT_NEAR(at(s, 20).control("tail_collective") * kDegPerRad, 16.14, 0.05);
            EXPECT_NEAR(at(s, 30).control("tail_collective") * kDegPerRad, 22.96, 0.2);
            EXPECT_NEAR(at(s, 30).roll * kDegPerRad, -5.86, 0.2);
        }
    }
}

TEST(PumaTrim, a_failed_trim_names_the_residual_and_the_condition) {
    // Far beyond the envelope (150 m/s) from a cold start: must fail loudly, not return a trim.
    vehicle::RotorcraftModel m(vehicle::builtin_configuration("puma"));
    FlightCondition f;
    f.speed = 150;
    analysis::TrimOptions o;
    o.max_iterations = 15;
    try {
        analysis::trim(m, f, o);
        FAIL() << "expected TrimError";
    } catch (const analysis::TrimError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("V = 150"), std::string::npos) << w;
        EXPECT_NE(w.find("worst residual"), std::string::npos) << w;
        EXPECT_FALSE(e.result.converged);
        EXPECT_FALSE(e.result.worst_residual.empty());
    }
}

TEST(PumaTrim, trim_repeats_every_90_deg_of_first_blade_azimuth) {
    // Thesis §5.4.3 Fig. 5.12, V = 60 m/s: "after 90 degrees, the exact same trim values are found".
    vehicle::RotorcraftModel m(vehicle::builtin_configuration("puma"));
    auto trim_at = [&](double psi1_deg) {
        FlightCondition f;
        f.speed = 60;
        f.psi1 = psi1_deg / kDegPerRad;
        return analysis::trim(m, f);
    };
    for (double p : {0.0, 30.0, 55.0}) {
        const auto a = trim_at(p), b = trim_at(p + 90.0), c = trim_at(p + 270.0);
        EXPECT_NEAR(a.control("collective"), b.control("collective"), 1e-9);
        EXPECT_NEAR(a.control("longitudinal_cyclic"), b.control("longitudinal_cyclic"), 1e-9);
        EXPECT_NEAR(a.control("lateral_cyclic"), c.control("lateral_cyclic"), 1e-9);
        EXPECT_NEAR(a.control("tail_collective"), c.control("tail_collective"), 1e-9);
        EXPECT_NEAR(a.roll, b.roll, 1e-9);
        EXPECT_NEAR(a.pitch, c.pitch, 1e-9);
    }
    // Within the period the trim does move (spec §10: spread 0.30 deg theta1s at 60 m/s).
    EXPECT_GT(std::abs(trim_at(0).control("longitudinal_cyclic") - trim_at(30).control("longitudinal_cyclic")) * kDegPerRad,
              0.05);
}

TEST(PumaTrim, steady_turn_and_climb_trim_to_zero_derivatives) {
    vehicle::RotorcraftModel m(vehicle::builtin_configuration("puma"));
    FlightCondition turn;
    turn.speed = 40;
    turn.turn_rate = 6.0 / kDegPerRad;  // rate-one-ish turn to starboard
    const auto t = analysis::trim(m, turn);
    EXPECT_LT(max_raw_residual(t), 1e-7);
    // Coordinated-turn bank: tan(phi) ~ V psi_dot / g (within a few deg: sideslip, rotor side force).
    EXPECT_NEAR(t.roll * kDegPerRad, std::atan(40 * 6.0 / kDegPerRad / 9.80665) * kDegPerRad, 3.0);
    FlightCondition climb;
    climb.speed = 30;
    climb.gamma = 5.0 / kDegPerRad;
    const auto c = analysis::trim(m, climb);
    FlightCondition level = climb;
    level.gamma = 0;
    const auto l = analysis::trim(m, level);
    EXPECT_LT(max_raw_residual(c), 1e-7);
    EXPECT_GT(c.output("main_rotor.power") - l.output("main_rotor.power"), 0.8 * 5805 * 9.80665 * 30 * std::sin(5.0 / kDegPerRad));
}

TEST(Bo105Trim, hover_at_the_cr3144_loading_matches_the_published_trim) {
    // NASA CR-3144 Table III-3 CASE 29 (hover, sea level, 2096 kg, mid cg; inertias Fig. III-3b).
    const auto& pub = analysis::published::bo105_cr3144_hover;
    vehicle::RotorcraftModel m(vehicle::builtin_configuration("bo105"));
    m.mass = pub.mass, m.ixx = pub.ixx, m.iyy = pub.iyy, m.izz = pub.izz, m.ixz = pub.ixz;
    m.initialize(0);
    const auto r = analysis::trim(m, FlightCondition{});
    EXPECT_NEAR(r.control("collective") * kDegPerRad, pub.collective, 1.5);
    EXPECT_NEAR(r.pitch * kDegPerRad, pub.pitch, 1.5);
    EXPECT_NEAR(r.roll * kDegPerRad, pub.roll, 1.5);
    EXPECT_NEAR(r.control("longitudinal_cyclic") * kDegPerRad, -pub.b1s, 1.5);
    EXPECT_NEAR(r.control("lateral_cyclic") * kDegPerRad, -pub.a1s, 1.5);
    EXPECT_NEAR(r.control("tail_collective") * kDegPerRad, pub.tail_collective, 1.5);
    RecordProperty("theta0_deg", std::to_string(r.control("collective") * kDegPerRad));
    RecordProperty("pitch_deg", std::to_string(r.pitch * kDegPerRad));
    RecordProperty("roll_deg", std::to_string(r.roll * kDegPerRad));
}

TEST(Bo105Trim, forward_flight_against_the_digitised_padfield_flight_test) {
    // Model (2200 kg, 3-state inflow) against Padfield (1996) Figs 4.10/4.6 as digitised (config
    // notes §3). Stated tolerance, from the model's known deficits (spec §10.1: no rotor wake on the
    // tailplane, uniform tail-rotor inflow, no tip loss; flight-test stick includes rigging): per
    // point theta0 1.5 deg, theta1s 2.0, theta1c 1.5, theta_T 3.0, pitch 2.0; mean bias theta0,
    // theta1s, theta_T and pitch 0.5 deg, theta1c 1.0 deg (the spec's prototype: -0.05, +0.25,
    // +0.23, -0.02, -0.78).
    const auto s = sweep("bo105", 0, 125 * kKt, 5 * kKt);
    for (const auto& r : s) ASSERT_TRUE(r.converged) << r.message;
    using Field = std::function<double(const TrimResult&)>;  // one trim quantity, rad
    auto model_at = [&](double kt, const Field& field) {
        const double v = kt * kKt;
        for (std::size_t i = 1; i < s.size(); ++i)
            if (s[i].condition.speed >= v) {
                const double t = (v - s[i - 1].condition.speed) / (s[i].condition.speed - s[i - 1].condition.speed);
                return ((1 - t) * field(s[i - 1]) + t * field(s[i])) * kDegPerRad;
            }
        return field(s.back()) * kDegPerRad;
    };
    auto control = [](const char* name) { return Field([name](const TrimResult& r) { return r.control(name); }); };
    auto check = [&](const auto& table, const Field& field, double tol_point, double tol_mean, const char* what) {
        double sum = 0;
        for (const auto& [kt, value] : table) {
            const double d = model_at(kt, field) - value;
            EXPECT_LT(std::abs(d), tol_point) << what << " at " << kt << " kt: model " << model_at(kt, field)
                                              << ", flight test " << value;
            sum += d;
        }
        const double mean = sum / static_cast<double>(table.size());
        EXPECT_LT(std::abs(mean), tol_mean) << what << " mean bias " << mean;
        RecordProperty(std::string(what) + "_mean_bias_deg", std::to_string(mean));
    };
    namespace pub = analysis::published;
    check(pub::bo105_collective, control("collective"), 1.5, 0.5, "theta0");
    check(pub::bo105_longitudinal_cyclic, control("longitudinal_cyclic"), 2.0, 0.5, "theta1s");
    check(pub::bo105_lateral_cyclic, control("lateral_cyclic"), 1.5, 1.0, "theta1c");
    check(pub::bo105_tail_collective, control("tail_collective"), 3.0, 0.5, "thetaT");
    check(pub::bo105_pitch, Field([](const TrimResult& r) { return r.pitch; }), 2.0, 0.5, "pitch");
}
