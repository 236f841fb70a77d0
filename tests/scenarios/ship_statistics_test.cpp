// ShipMotion.fmu stepped by rotorsim-master: the deck-motion statistics of a run against the
// spectrum its parameters ask for (issue 2, "Done when"). Two levels:
//  - exactly: the generated sinusoids carry the requested variance (sum of A^2/2 = Hs^2/16,
//    ../shared/notes/ship-motion.md section 6.6), read through the FMU's C ABI;
//  - statistically: the sample RMS of heave, roll and pitch in the master's CSV converge to the
//    expected RMS of the components, sqrt(sum (A|H|)^2 / 2), with a tolerance set by the run length.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "fmu_loader.hpp"
#include "result_csv.hpp"

using namespace rotorsim::test;

namespace {

const std::string kShipFmu = std::string(ROTORSIM_FMU_DIR) + "/ShipMotion.fmu";

double rms(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s / static_cast<double>(v.size()));
}

struct Expected {
    double hs_requested, hs_components, heave, roll, pitch;
};

// The FMU's own account of its components, read through the C ABI after initialization.
Expected expected_statistics() {
    LoadedFmu fmu(kShipFmu);
    fmi2Component c = fmu.instantiate();
    EXPECT_EQ(initialize(fmu.api(), c, default_experiment(fmu.md())), fmi2OK) << fmu.log_text();
    const std::vector<fmi2ValueReference> vrs = {
        fmu.vr("used_significant_wave_height"), fmu.vr("component_significant_wave_height"),
        fmu.vr("expected_heave_rms"), fmu.vr("expected_roll_rms"), fmu.vr("expected_pitch_rms")};
    double v[5];
    EXPECT_EQ(fmu.api().GetReal(c, vrs.data(), vrs.size(), v), fmi2OK);
    fmu.api().FreeInstance(c);
    return {v[0], v[1], v[2], v[3], v[4]};
}

ResultCsv run_ship(double stop, double step, const std::string& name) {
    const std::string out = std::string(ROTORSIM_WORK_DIR) + "/" + name + ".csv";
    const std::string cmd = std::string(ROTORSIM_MASTER) + " run " + kShipFmu + " --stop " + std::to_string(stop) +
                            " --step " + std::to_string(step) + " --output " + out;
    EXPECT_EQ(run(cmd), 0) << cmd;
    return ResultCsv(out);
}

}  // namespace

TEST(ShipStatistics, generated_sinusoids_carry_exactly_the_requested_wave_variance) {
    const Expected e = expected_statistics();
    EXPECT_DOUBLE_EQ(e.hs_requested, 3.25);  // sea state 5: Bales North Atlantic mean Hs (note 1.4)
    // Equal-energy strata over the whole spectrum: sum A^2/2 = m0 = Hs^2/16 up to rounding.
    EXPECT_NEAR(e.hs_components, e.hs_requested, 1e-9 * e.hs_requested);
}

TEST(ShipStatistics, master_run_writes_the_deck_motion_on_the_requested_grid) {
    const ResultCsv r = run_ship(100, 0.05, "ship_100s");
    ASSERT_EQ(r.rows.size(), 2001u);
    const auto t = r.column("time");
    for (std::size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(t[i], 0.05 * static_cast<double>(i), 1e-12);
    for (const char* c : {"spot_position_north", "spot_velocity_down", "spot_acceleration_down", "deck_roll",
                          "deck_pitch", "deck_heading", "deck_body_rate_p"})
        EXPECT_NO_THROW(r.column(c)) << c;
    // The ship sails north at 5 m/s: the spot's mean northward speed over 100 s is 5 m/s.
    const auto north = r.column("spot_position_north");
    EXPECT_NEAR((north.back() - north.front()) / 100.0, 5.0, 0.05);
}

// 100 s hold only about 14 heave and 10 roll cycles, so the sample RMS scatters by tens of
// percent around the component RMS (note 6.6). The spread of the sample RMS computed in closed
// form for these components is about 3 % (one sigma) over 3600 s (tests/unit/ship), so about
// 3 % * sqrt(36) = 18 % over 100 s: 40 % is a bound of a little over two sigma.
TEST(ShipStatistics, hundred_second_run_scatters_around_the_expected_rms) {
    const Expected e = expected_statistics();
    const ResultCsv r = run_ship(100, 0.05, "ship_100s_stats");
    const double heave = rms(r.column("ship_heave")), roll = rms(r.column("deck_roll")),
                 pitch = rms(r.column("deck_pitch"));
    RecordProperty("heave_ratio", std::to_string(heave / e.heave));
    RecordProperty("roll_ratio", std::to_string(roll / e.roll));
    RecordProperty("pitch_ratio", std::to_string(pitch / e.pitch));
    EXPECT_NEAR(2 * heave, 2 * e.heave, 0.4 * 2 * e.heave) << "significant heave amplitude";
    EXPECT_NEAR(roll, e.roll, 0.4 * e.roll);
    EXPECT_NEAR(pitch, e.pitch, 0.4 * e.pitch);
}

// Over an hour the estimate tightens: the closed-form spread of the sample RMS of these components
// is 2.7-3.5 % (one sigma) over 3600 s (tests/unit/ship/ship_motion_statistics_test.cpp), so 10 %
// is about three sigma. (The unit test checks 4 sigma < 5 % over 36,000 s on the model itself.)
TEST(ShipStatistics, hour_long_run_matches_the_expected_rms_within_ten_percent) {
    const Expected e = expected_statistics();
    const ResultCsv r = run_ship(3600, 0.2, "ship_3600s");
    const double heave = rms(r.column("ship_heave")), roll = rms(r.column("deck_roll")),
                 pitch = rms(r.column("deck_pitch"));
    std::printf("3600 s: heave %.4f / %.4f m, roll %.5f / %.5f rad, pitch %.5f / %.5f rad (sample / expected)\n",
                heave, e.heave, roll, e.roll, pitch, e.pitch);
    EXPECT_NEAR(2 * heave, 2 * e.heave, 0.1 * 2 * e.heave) << "significant heave amplitude";
    EXPECT_NEAR(roll, e.roll, 0.1 * e.roll);
    EXPECT_NEAR(pitch, e.pitch, 0.1 * e.pitch);
}
