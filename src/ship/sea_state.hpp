#pragma once
// WMO sea-state code -> significant wave height Hs and spectral peak (modal) period Tp.
// The code itself is defined on Hs ranges (WMO; note section 1.1). Within a code, Hs and Tp are the
// Bales (1983) North Atlantic annual mean Hs and most probable modal period (T: a textbook table
// reposted at club.imarine.cn; note sections 1.2 and 1.4):
//   SS2 (0.3 m, 7.5 s), SS3 (0.88, 7.5), SS4 (1.88, 8.8), SS5 (3.25, 9.7), SS6 (5.0, 12.4),
//   SS7 (7.5, 15.0), SS8 (11.5, 16.4), SS9 (14, 20.0).
//   SS0 -> Hs = 0 exactly (flat sea); Tp is then meaningless and set to 0.
//   SS1 -> Hs = 0.05 m (Bales "0-1" mean), Tp = 5 sqrt(Hs) (D: fully developed PM sea, note 1.3).
namespace rotorsim::ship {

struct SeaStateCondition {
    double significant_wave_height;  // m, Hs = 4 sqrt(m0)
    double peak_period;              // s, Tp = 2 pi / omega_p
};

constexpr int min_sea_state_code = 0;
constexpr int max_sea_state_code = 9;

// Throws std::out_of_range for a code outside 0..9.
SeaStateCondition bales_north_atlantic_sea_state(int code);

}  // namespace rotorsim::ship
