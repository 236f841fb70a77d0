#pragma once
// Published trim data used by the validation tests and overlaid on the CLI's plots. Every table
// carries its source; speeds in kt and angles in degrees as published.
#include <array>
#include <span>
#include <utility>

namespace rotorsim::analysis::published {

using Point = std::pair<double, double>;  // (V [kt], value)

// Bo105 flight test, digitised by the HEROES toolbox (GitHub Musero45/TFG, commit 10dddfea,
// validationData/Bo105/*FlightTest.m) from Padfield, Helicopter Flight Dynamics (1996) Figs 4.10 and
// 4.6; quoted in shared/notes/puma-bo105-config.md §3; digitising precision about +-0.1-0.2 deg.
// Cyclics in Padfield's CCW convention, identical to the model's R frame for the Bo105 (s = +1).
inline constexpr std::array<Point, 11> bo105_collective{{{0.1, 14.26}, {7.8, 13.83}, {12.6, 13.49}, {19.9, 13.06},
    {25.8, 12.60}, {34.0, 12.29}, {50.1, 12.09}, {60.3, 12.14}, {70.5, 12.57}, {80.7, 13.06}, {100.2, 14.51}}};
inline constexpr std::array<Point, 12> bo105_longitudinal_cyclic{{{1.4, 2.00}, {8.6, 1.57}, {14.4, 1.16}, {16.9, 0.02},
    {24.2, -0.07}, {35.8, -0.50}, {45.0, -0.82}, {55.6, -1.20}, {64.9, -1.32}, {77.5, -1.70}, {84.7, -2.13},
    {104.9, -3.17}}};
inline constexpr std::array<Point, 13> bo105_lateral_cyclic{{{2.7, 1.10}, {4.1, 1.31}, {11.4, 1.54}, {14.0, 2.34},
    {20.8, 2.68}, {25.2, 2.85}, {31.9, 2.74}, {40.5, 2.35}, {51.1, 2.07}, {60.6, 1.71}, {70.7, 1.49}, {79.3, 1.29},
    {99.5, 1.15}}};
inline constexpr std::array<Point, 10> bo105_tail_collective{{{2.4, 10.57}, {3.8, 10.00}, {12.4, 9.17}, {15.2, 8.88},
    {22.5, 5.21}, {31.0, 3.54}, {39.6, 2.60}, {70.5, 3.42}, {82.6, 3.91}, {101.0, 4.59}}};
inline constexpr std::array<Point, 12> bo105_pitch{{{0.1, 2.71}, {4.9, 2.86}, {8.0, 2.43}, {15.7, 2.58}, {17.1, 3.15},
    {26.6, 3.23}, {38.6, -0.21}, {48.1, 0.12}, {59.4, -0.66}, {67.1, -1.88}, {77.9, -2.27}, {95.8, -4.34}}};
inline constexpr std::array<Point, 13> bo105_power_kw{{{4.0, 393}, {6.3, 380}, {8.2, 345}, {11.7, 333}, {20.4, 308},
    {21.7, 283}, {26.5, 271}, {33.0, 247}, {45.9, 217}, {58.9, 230}, {68.7, 236}, {77.9, 265}, {99.2, 352}}};

// Bo105 hover trim, NASA CR-3144 (Heffley et al. 1979) Table III-3, CASE 29: 0 kt, sea level,
// 2096 kg, mid cg, Ixx 1803, Iyy 4892, Izz 4428, Ixz 0 kg m^2 (Fig. III-3b); via
// shared/notes/validation-data.md §1b. NASA convention theta = theta0 - A1s cos psi - B1s sin psi:
// theta1s = -B1s, theta1c = -A1s (spec §1.7).
struct Cr3144Hover {
    double mass = 2096, ixx = 1803, iyy = 4892, izz = 4428, ixz = 0;
    double collective = 14.32, tail_collective = 10.17, b1s = -0.42, a1s = -0.33, pitch = 2.64, roll = -2.97;
};
inline constexpr Cr3144Hover bo105_cr3144_hover{};

}  // namespace rotorsim::analysis::published
