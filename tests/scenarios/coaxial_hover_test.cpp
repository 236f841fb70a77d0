// scenarios/coaxial_hover.ssd through rotorsim-master: HoverController.fmu holding Coaxial.fmu in
// hover for 30 s (the acceptance test the ducted-fan vehicle will get: "a hover held by a simple
// attitude/position controller FMU through the master for 30 s stays within 1 m"). Three runs:
// the trimmed hover; a 5 m/s step of wind at 2 s, against the same step with no controller; and
// every trim of the controller's .ssv 0.5 deg wrong, which the integrators must absorb. Bounds:
// 1 m horizontal and vertical (the acceptance figure) in every run, 0.5 deg of heading in the first
// two (the mistrimmed pedal alone turns the nose 1.6 deg); measured values are printed (and in the
// comments). Each run takes about 0.5 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "result_csv.hpp"

using namespace rotorsim::test;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kCoaxialSsp = std::string(ROTORSIM_FMU_DIR) + "/../scenarios/coaxial_hover.ssp";
const char* const kControls[4] = {"collective", "longitudinal_cyclic", "lateral_cyclic", "pedal"};

struct Excursion {
    double horizontal = 0, vertical = 0, heading_deg = 0;              // peaks over the run
    double end_horizontal = 0, end_vertical = 0, end_heading_deg = 0;  // at the last row
    double time_of_horizontal = 0;
    bool finite = true;
};

// Deviation of heli.{north, east, down, heading} from their first row.
Excursion excursion(const ResultCsv& r, const std::string& prefix = "heli.") {
    const auto n = r.column(prefix + "north"), e = r.column(prefix + "east"), d = r.column(prefix + "down"),
               psi = r.column(prefix + "heading"), t = r.column("time");
    Excursion x;
    for (std::size_t k = 0; k < n.size(); ++k) {
        const double h = std::hypot(n[k] - n[0], e[k] - e[0]), v = std::abs(d[k] - d[0]);
        const double p = std::abs(std::remainder(psi[k] - psi[0], 2 * kPi)) * 180 / kPi;
        x.finite = x.finite && std::isfinite(h) && std::isfinite(v) && std::isfinite(p);
        if (h > x.horizontal) x.horizontal = h, x.time_of_horizontal = t[k];
        x.vertical = std::max(x.vertical, v);
        x.heading_deg = std::max(x.heading_deg, p);
        x.end_horizontal = h, x.end_vertical = v, x.end_heading_deg = p;
    }
    return x;
}

std::string record_options() {
    std::string o;
    for (const char* v : {"heli.north", "heli.east", "heli.down", "heli.heading"}) o += std::string(" --record-only ") + v;
    for (const char* c : kControls)
        o += std::string(" --record-only heli.trim_") + c + " --record-only hover." + c;
    return o;
}

// Runs the scenario (or another target) and returns the result file; fails the test on a non-zero exit.
std::string run_coaxial(const std::string& tag, const std::string& target, const std::string& options) {
    const std::string out = std::string(ROTORSIM_WORK_DIR) + "/coaxial_hover_" + tag + ".csv";
    const std::string cmd = std::string(ROTORSIM_MASTER) + " run " + target + " --no-progress " + options +
                            " --output " + out;
    EXPECT_EQ(run(cmd), 0) << cmd;
    return out;
}

std::string coaxial_events_file(const std::string& tag, const std::string& text) {
    const std::string path = std::string(ROTORSIM_WORK_DIR) + "/coaxial_hover_" + tag + ".events";
    std::ofstream(path) << text;
    return path;
}

void print(const char* what, const Excursion& x) {
    std::printf("%s: peak %.4f m horizontal (at %.2f s), %.4f m vertical, %.4f deg heading; at the end %.4f m, %.4f m, "
                "%.4f deg\n",
                what, x.horizontal, x.time_of_horizontal, x.vertical, x.heading_deg, x.end_horizontal, x.end_vertical,
                x.end_heading_deg);
}

}  // namespace

// Measured: 0 m, 0 m, 0 deg (a few 1e-12): the vehicle starts exactly trimmed and the controller
// starts exactly on that trim, so this run checks that the connection adds nothing of its own
// (signs, trims, heading-axes rotation at the 30 deg heading, start latch).
TEST(CoaxialHover, holds_the_trimmed_hover_for_30_s_within_1_m_starting_on_the_vehicle_trim) {
    const ResultCsv r(run_coaxial("nominal", kCoaxialSsp, record_options()));
    ASSERT_NEAR(r.column("time").back(), 30.0, 1e-9);
    const Excursion x = excursion(r);
    print("trimmed hover", x);
    EXPECT_TRUE(x.finite);
    EXPECT_LT(x.horizontal, 1.0);
    EXPECT_LT(x.vertical, 1.0);
    EXPECT_LT(x.heading_deg, 0.5);
    // coaxial_hover.ssv's trims are the vehicle's: a stale value there would start a transient.
    for (const char* c : kControls)
        EXPECT_NEAR(r.column(std::string("hover.") + c)[0], r.column(std::string("heli.trim_") + c)[0], 1e-9) << c;
}

// Measured: peak 0.2475 m horizontal at 7.0 s, 0.0765 m vertical, 0.052 deg heading; 0.0135 m
// from the start at 30 s (the integrator's slow root, 0.13 1/s). Without the controller the same
// step throws the trimmed coaxial away: 51 m from the start at 10 s, 19 deg off its heading.
TEST(CoaxialHover, recovers_from_a_5_m_s_wind_step_that_throws_the_uncontrolled_vehicle_away) {
    const std::string wind = coaxial_events_file("wind", "at 2 step heli.wind_north 5\n");
    const Excursion x = excursion(ResultCsv(run_coaxial("wind", kCoaxialSsp, record_options() + " --events " + wind)));
    print("wind_north +5 m/s at 2 s", x);
    EXPECT_TRUE(x.finite);
    EXPECT_LT(x.horizontal, 1.0);
    EXPECT_LT(x.vertical, 1.0);
    EXPECT_LT(x.heading_deg, 0.5);
    EXPECT_GT(x.horizontal, 0.05) << "the step should have moved the vehicle";
    EXPECT_LT(x.end_horizontal, 0.1 * x.horizontal) << "not recovering";

    // The same vehicle and step, no controller: the trim held.
    const std::string open_wind = coaxial_events_file("open_wind", "at 2 step wind_north 5\n");
    const std::string fmu = std::string(ROTORSIM_FMU_DIR) + "/Coaxial.fmu";
    const Excursion open = excursion(ResultCsv(run_coaxial(
        "open_loop", fmu,
        "--stop 10 --step 0.01 --set trim_speed=0 --set initial_altitude=100 --set initial_heading=0.5235987755982988"
        " --record-only north --record-only east --record-only down --record-only heading --events " + open_wind)),
        "");
    print("no controller, wind_north +5 m/s at 2 s (10 s)", open);
    EXPECT_GT(open.horizontal, 10.0);
}

// Measured: peak 0.269 m horizontal, 0.189 m vertical, 1.61 deg heading (the 0.5 deg pedal error
// against N_theta_d = 18.9 1/s2); at 30 s 0.011 m, 1e-4 m, 4e-4 deg, and the controls within
// 2e-6 rad of the vehicle's trim.
TEST(CoaxialHover, integrators_absorb_a_half_degree_error_in_every_trim) {
    const double d = 0.5 * kPi / 180;
    std::map<std::string, double> trim = {{"collective", 0.25278113261845825},
                                          {"longitudinal_cyclic", 0.0},
                                          {"lateral_cyclic", 0.0},
                                          {"pedal", -0.0027472228444503084}};
    std::string sets;
    for (const auto& [name, value] : trim) {
        char buf[96];
        std::snprintf(buf, sizeof buf, " --set hover.%s_trim=%.17g", name.c_str(), value + d);
        sets += buf;
    }
    const ResultCsv r(run_coaxial("mistrim", kCoaxialSsp, record_options() + sets));
    const Excursion x = excursion(r);
    print("every trim 0.5 deg off", x);
    EXPECT_TRUE(x.finite);
    EXPECT_LT(x.horizontal, 1.0);
    EXPECT_LT(x.vertical, 1.0);
    EXPECT_LT(x.end_horizontal, 0.05);
    EXPECT_LT(x.end_vertical, 0.01);
    EXPECT_LT(x.end_heading_deg, 0.01);
    for (const char* c : kControls) {
        const double found = r.column(std::string("hover.") + c).back(), truth = r.column(std::string("heli.trim_") + c)[0];
        EXPECT_NEAR(found, truth, 1e-4) << c << ": the integrators did not find the trim";
    }
}
