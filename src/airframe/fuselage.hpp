#pragma once
// Fuselage aerodynamics (helicopter-model-spec.md §8): Padfield's small-angle fits scaled by
// dynamic pressure (§8.1), Padfield's large-angle Table 4B.4 as in Helisim (§8.2), a linear blend
// between them from 20 deg to 30 deg per channel (CHOICE 24), the per-channel dynamic pressure of
// CHOICE 26 (X, Z, M with 1/2 rho (u_f^2 + w_f^2); Y, N with 1/2 rho V_f^2), no rolling moment, and
// zero loads below min_speed (§8.3). Option: the thesis's (Helix) equivalent-plate drag with the
// Munk pitching moment (§8.2 "Helix alternative").
// No states. Usage, per derivative evaluation (spec §2.2 step 4):
//   Fuselage fus(params);                      // filled by the vehicle data loader
//   loads += fus.evaluate(airframe_state).loads;
// Angles: alpha_f = atan2(w_f, u_f), beta_f = atan2(v_f, sqrt(u_f^2 + w_f^2)) at the fuselage
// reference point. No allocation: tables are static constexpr data.
#include <array>
#include <optional>
#include <span>

#include "vehicle/airframe_loads.hpp"

namespace rotorsim::airframe {

using vehicle::AirframeState;
using vehicle::Loads;
using vehicle::Vec3;

// c0 + c1 a + c2 a^2 + c3 a^3, a in rad; N or N m at the reference dynamic pressure.
using Cubic = std::array<double, 4>;

struct FuselageFits {
    Cubic x, z, m;  // functions of alpha_f
    Cubic y, n;     // functions of beta_f
};

// A piecewise-linear table in degrees, interpolated periodically (angle wrapped to (-180, 180],
// then shifted by 360 deg into [first, last] if the breakpoints extend past +-180, as C_mf's do).
struct AngleTable {
    std::span<const double> degrees;
    std::span<const double> values;
    double operator()(double angle_rad) const;
};

// Padfield Table 4B.4 generalised coefficients (Helisim), as read in validation-data.md §5 and
// the config notes (source H: HEROES PadBo105Fus.m / PadPumaFus.m). C_yf and C_nf have no stated
// Padfield origin; C_nf is "Cnfa" extended with zeros at +-180 deg (§8.2).
struct FuselageTables {
    AngleTable cx, cz, cm;  // of alpha_f, scaled by S_p (and l_f for cm)
    AngleTable cy, cn;      // of beta_f, scaled by S_s (and l_f for cn)
};
const FuselageTables& padfield_table_4b4();

enum class FuselageModel {
    padfield,          // default: fits + Table 4B.4
    equivalent_plate,  // Helix: F_i = -1/2 rho A_i V_f V_f,i, M = 1/2 rho V^2 K Vol sin 2 alpha_f
};

struct FuselageParameters {
    FuselageModel model = FuselageModel::padfield;
    // Reference point of the fits' moments, from O, body axes. Empty = at the cg, wherever the cg
    // is (spec default d_f = 0, CHOICE 22).
    std::optional<Vec3> reference_point;
    // padfield:
    FuselageFits fits{};
    FuselageTables tables = padfield_table_4b4();
    double plan_area = 0.0;   // S_p [m^2] (CHOICE 23)
    double side_area = 0.0;   // S_s [m^2]
    double length = 0.0;      // l_f [m]
    double reference_dynamic_pressure = 0.5 * 1.225 * 30.48 * 30.48;  // 569.03 Pa (CHOICE 22)
    double fit_limit = 0.3490658503988659;    // |angle| <= 20 deg: fits only [rad]
    double table_start = 0.5235987755982988;  // |angle| >= 30 deg: table only [rad]
    // equivalent_plate:
    Vec3 plate_areas = Vec3::Zero();  // A_x, A_y, A_z [m^2]; all equal = Helix drag model 1
    double munk_volume_coefficient = 0.0;  // K Vol [m^3] (corrections C2; Helix values lost)
    // both:
    double min_speed = 1.0;  // below this |V_f| [m/s] the loads are zero (§8.3)
};

// The aircraft values (Padfield fits, S_p, S_s, l_f) are in the vehicle data files
// (src/vehicle/data/*.toml), the one place they live with their sources.

struct FuselageOutput {
    Loads loads;                   // at the cg, body axes
    double alpha = 0.0;            // alpha_f [rad]
    double beta = 0.0;             // beta_f [rad]
    double dynamic_pressure = 0.0; // 1/2 rho V_f^2 [Pa]
};

class Fuselage {
public:
    explicit Fuselage(const FuselageParameters& p);  // throws model::ModelError
    const FuselageParameters& parameters() const { return p_; }
    FuselageOutput evaluate(const AirframeState& s) const;

private:
    FuselageParameters p_;
};

}  // namespace rotorsim::airframe
