// scenarios/sensors_loop.ssd through rotorsim-master: ship landing spot -> Gps.fmu -> Navigation.fmu.
// Beyond the stored-reference regression (tests/scenarios/CMakeLists.txt), the physics of the
// run itself: GPS timing of the HIL paper and a filter that beats the raw GPS on a moving deck.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "fmu_loader.hpp"
#include "result_csv.hpp"

using namespace rotorsim::test;

TEST(SensorsLoop, gps_timing_and_filter_accuracy_on_the_moving_deck) {
    const std::string ssp = std::string(ROTORSIM_FMU_DIR) + "/../scenarios/sensors_loop.ssp";
    const std::string out = std::string(ROTORSIM_WORK_DIR) + "/sensors_loop_physics.csv";
    const std::string cmd = std::string(ROTORSIM_MASTER) + " run " + ssp +
                            " --algorithm jacobi --no-progress --output " + out;
    ASSERT_EQ(run(cmd), 0) << cmd;
    const ResultCsv r(out);
    std::map<std::string, std::size_t> col;
    for (std::size_t i = 0; i < r.columns.size(); ++i) col[r.columns[i]] = i;
    const double h = 0.025;
    const char* ax[3] = {"n", "e", "d"};
    const char* ship_ax[3] = {"north", "east", "down"};
    double nav_ss = 0, gps_ss = 0, last_count = 0;
    long n = 0;
    for (std::size_t k = 0; k < r.rows.size(); ++k) {
        const auto& row = r.rows[k];
        const double t = row[0], fix_time = row[col.at("gps.fix_time")], count = row[col.at("gps.fix_count")];
        if (count != last_count) {  // a fix arrived at t: every 0.2 s, 0.075 s after its sample
            EXPECT_NEAR(fix_time, 0.2 * (count - 1), 1e-9);
            EXPECT_NEAR(t - fix_time, 0.075, 1e-9);
            last_count = count;
        }
        if (t < 5) continue;
        const auto& then = r.rows[std::lround(fix_time / h)];
        for (int i = 0; i < 3; ++i) {
            const std::size_t truth = col.at(std::string("ship.spot_position_") + ship_ax[i]);
            nav_ss += std::pow(row[col.at(std::string("nav.position_") + ax[i])] - row[truth], 2);
            gps_ss += std::pow(row[col.at(std::string("gps.position_") + ax[i])] - then[truth], 2);
            ++n;
        }
    }
    EXPECT_EQ(last_count, 100);  // 20 s at 5 Hz
    const double nav_rms = std::sqrt(nav_ss / n), gps_rms = std::sqrt(gps_ss / n);
    std::printf("moving deck: filter RMS %.4f m, raw GPS RMS %.4f m\n", nav_rms, gps_rms);
    EXPECT_LT(nav_rms, gps_rms);
}
