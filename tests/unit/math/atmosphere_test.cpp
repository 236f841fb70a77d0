// Tests of the ISA atmosphere (src/math/atmosphere.hpp), helicopter-model-spec.md §3 (MT oracles)
// and the ISA standard values of ICAO Doc 7488 / ISO 2533 (identical to the U.S. Standard
// Atmosphere 1976 below 32 km), tabulated against geopotential altitude (CHOICE 2).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "math/atmosphere.hpp"

using rotorsim::math::isa;

// Tolerances: half a unit in the last printed digit of the table value, so a wrong constant or
// exponent (e.g. 5.2559 -> 5.25, or R = 287.0) fails.
TEST(Atmosphere, isa_sea_level_matches_icao_standard_values) {
    const auto a = isa(0.0);
    EXPECT_NEAR(a.temperature, 288.15, 1e-12);
    EXPECT_NEAR(a.pressure, 101325.0, 1e-9);
    EXPECT_NEAR(a.density, 1.2250, 5e-5);        // spec §3 and ICAO: 1.2250 kg/m^3
    EXPECT_NEAR(a.speed_of_sound, 340.294, 5e-4);  // ICAO: 340.294 m/s
}

TEST(Atmosphere, isa_troposphere_density_matches_spec_section3_oracles) {
    EXPECT_NEAR(isa(1000.0).density, 1.1116, 5e-5);  // §3 (MT); computed 1.111643
    EXPECT_NEAR(isa(3000.0).density, 0.9091, 5e-5);  // §3 (MT); computed 0.909122
    EXPECT_NEAR(isa(1000.0).temperature, 281.65, 1e-12);
}

TEST(Atmosphere, isa_5000m_geopotential_matches_standard_table) {
    // ISO 2533 / USSA 1976 geopotential 5000 m: T 255.65 K, p 54020 Pa, rho 0.73612 kg/m^3.
    const auto a = isa(5000.0);
    EXPECT_NEAR(a.temperature, 255.65, 1e-12);
    EXPECT_NEAR(a.pressure, 54020.0, 0.5);
    EXPECT_NEAR(a.density, 0.73612, 5e-6);
    EXPECT_NEAR(a.speed_of_sound, 320.529, 5e-4);
}

TEST(Atmosphere, isa_density_0p7364_is_the_geometric_5000m_value) {
    // The frequently quoted 0.7364 kg/m^3 "at 5000 m" belongs to 5000 m *geometric* altitude
    // (geopotential H = r0 z/(r0 + z), r0 = 6356766 m, H = 4996.07 m). This model takes geopotential
    // altitude (CHOICE 2), so the caller converts if it has geometric altitude.
    const double r0 = 6356766.0, z = 5000.0;
    EXPECT_NEAR(isa(r0 * z / (r0 + z)).density, 0.7364, 5e-5);
    EXPECT_GT(std::abs(isa(5000.0).density - 0.7364), 2e-4);  // and not the geopotential value
}

TEST(Atmosphere, isa_tropopause_matches_spec_oracles_and_is_continuous) {
    const auto a = isa(11000.0);
    EXPECT_NEAR(a.temperature, 216.65, 1e-9);  // §3 (MT)
    EXPECT_NEAR(a.density, 0.36392, 5e-6);     // §3 (MT)
    EXPECT_NEAR(a.pressure, 22632.0, 0.5);     // ICAO: 22632 Pa
    const auto b = isa(11000.0 + 1e-6);        // stratosphere branch just above
    EXPECT_NEAR(b.pressure, a.pressure, 1e-4);  // dp/dh = -rho g ~ 3.6 Pa/m -> 3.6e-6 Pa
    EXPECT_NEAR(b.density, a.density, 1e-9);
}

TEST(Atmosphere, isa_lower_stratosphere_is_isothermal_with_exponential_pressure) {
    const auto a = isa(20000.0);
    EXPECT_NEAR(a.temperature, 216.65, 1e-12);
    EXPECT_NEAR(a.pressure, 5474.9, 0.05);   // ICAO / USSA76: 5474.9 Pa
    EXPECT_NEAR(a.density, 0.088035, 5e-7);  // USSA76: 8.8035e-2 kg/m^3
    EXPECT_NEAR(a.speed_of_sound, 295.069, 5e-4);
}

TEST(Atmosphere, isa_hydrostatic_balance_dp_dh_equals_minus_rho_g) {
    // Independent check of the pressure law: dp/dh = -rho g0 in both layers (central difference,
    // step 1 m: truncation ~ p''' h^2/6 ~ 1e-6 Pa/m, far below the 1e-4 relative tolerance).
    for (double h : {-1000.0, 0.0, 2500.0, 8000.0, 12000.0, 19000.0}) {
        const double dpdh = (isa(h + 1.0).pressure - isa(h - 1.0).pressure) / 2.0;
        EXPECT_NEAR(dpdh / (-isa(h).density * rotorsim::math::g0), 1.0, 1e-4) << h;
    }
}

TEST(Atmosphere, isa_refuses_altitudes_outside_its_range) {
    EXPECT_THROW(isa(20000.1), std::out_of_range);
    EXPECT_THROW(isa(-5000.1), std::out_of_range);
    EXPECT_THROW(isa(std::nan("")), std::out_of_range);
    EXPECT_NO_THROW(isa(-5000.0));
    EXPECT_NO_THROW(isa(20000.0));
}
