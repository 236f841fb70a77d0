// scenarios/ducted_fan_hover.ssd through rotorsim-master (issue 13): HoverController.fmu holding
// DuctedFan.fmu, whose hover is unstable (the pendulum pair at 0.83 +- 2.20i), in hover for 30 s
// through a wind step; the uncontrolled vehicle from the same start leaves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "result_csv.hpp"

using namespace rotorsim::test;

namespace {

const std::string kDuctedFanSsp = std::string(ROTORSIM_FMU_DIR) + "/../scenarios/ducted_fan_hover.ssp";

struct Peak {
    double horizontal = 0, vertical = 0, end_horizontal = 0;
    bool finite = true;
};

Peak peak(const ResultCsv& r, const std::string& prefix) {
    const auto n = r.column(prefix + "north"), e = r.column(prefix + "east"), d = r.column(prefix + "down");
    Peak p;
    for (std::size_t k = 0; k < n.size(); ++k) {
        const double h = std::hypot(n[k] - n[0], e[k] - e[0]), v = std::abs(d[k] - d[0]);
        p.finite = p.finite && std::isfinite(h) && std::isfinite(v);
        p.horizontal = std::max(p.horizontal, h);
        p.vertical = std::max(p.vertical, v);
        p.end_horizontal = h;
    }
    return p;
}

std::string run_ducted_fan(const std::string& tag, const std::string& target, const std::string& options) {
    const std::string out = std::string(ROTORSIM_WORK_DIR) + "/ducted_fan_hover_" + tag + ".csv";
    const std::string cmd = std::string(ROTORSIM_MASTER) + " run " + target + " --no-progress " + options + " --output " + out;
    EXPECT_EQ(run(cmd), 0) << cmd;
    return out;
}

std::string ducted_fan_events_file(const std::string& tag, const std::string& text) {
    const std::string path = std::string(ROTORSIM_WORK_DIR) + "/ducted_fan_hover_" + tag + ".events";
    std::ofstream(path) << text;
    return path;
}

}  // namespace

// Measured: a 2 m/s step of wind_north at 2 s gives a peak of about 0.7 m (3 m/s: 1.06 m, 1 m/s:
// 0.35 m), recovered to the millimetre by 30 s. Without the controller the same step (10 s)
// carries the trimmed vehicle far away.
TEST(DuctedFanHover, holds_the_hover_within_1_m_for_30_s_through_a_2_m_s_wind_step) {
    const std::string wind = ducted_fan_events_file("wind", "at 2 step heli.wind_north 2\n");
    const Peak x = peak(ResultCsv(run_ducted_fan("wind", kDuctedFanSsp,
                                             "--record-only heli.north --record-only heli.east --record-only heli.down"
                                             " --events " + wind)),
                        "heli.");
    std::printf("wind_north +2 m/s at 2 s: peak %.3f m horizontal, %.3f m vertical, %.4f m at 30 s\n", x.horizontal,
                x.vertical, x.end_horizontal);
    EXPECT_TRUE(x.finite);
    EXPECT_LT(x.horizontal, 1.0);
    EXPECT_LT(x.vertical, 1.0);
    EXPECT_GT(x.horizontal, 0.1) << "the step should have moved the vehicle";
    EXPECT_LT(x.end_horizontal, 0.1 * x.horizontal) << "not recovering";

    const std::string open_wind = ducted_fan_events_file("open_wind", "at 2 step wind_north 2\n");
    const Peak open = peak(ResultCsv(run_ducted_fan("open_loop", std::string(ROTORSIM_FMU_DIR) + "/DuctedFan.fmu",
                                                "--stop 10 --step 0.01 --set trim_speed=0 --set initial_altitude=100"
                                                " --record-only north --record-only east --record-only down --events " +
                                                    open_wind)),
                           "");
    std::printf("no controller, same step: peak %.3f m horizontal in 10 s\n", open.horizontal);
    EXPECT_GT(open.horizontal, 10.0);
}
