#include "ship/ship_motion_model.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>
#include <string>

#include "math/rotation.hpp"
#include "ship/sea_state.hpp"
#include "ship/ship_response.hpp"
#include "ship/wave_components.hpp"
#include "ship/wave_spectrum.hpp"

namespace rotorsim::ship {

namespace {

template <class T>
void require(bool ok, const char* name, T value, const char* rule) {
    if (ok) return;
    std::ostringstream os;
    os << "ShipMotion: parameter " << name << " = " << value << " must be " << rule;
    throw model::ModelError(os.str());
}

bool finite(double v) { return std::isfinite(v); }

// beta0 in (-pi, pi] from the direction the waves come from and the heading (see the header).
// Written so that negating (from - heading) negates the result exactly (mirror symmetry).
double relative_travel_direction(double from, double heading) {
    const double d = std::remainder(from - heading, 2.0 * std::numbers::pi);  // [-pi, pi]
    return d > 0.0 ? d - std::numbers::pi : d + std::numbers::pi;
}

}  // namespace

void ShipMotionModel::validate() const {
    require(finite(ship_speed) && ship_speed >= 0.0, "ship_speed", ship_speed, ">= 0");
    // Linear seakeeping with the Doppler-shifted phase: keep to ship speeds (Type 22: 30 kn max, T).
    require(ship_speed <= 20.0, "ship_speed", ship_speed, "<= 20 m/s");
    require(finite(ship_heading), "ship_heading", ship_heading, "finite");
    require(finite(initial_north), "initial_north", initial_north, "finite");
    require(finite(initial_east), "initial_east", initial_east, "finite");
    require(sea_state >= -1 && sea_state <= max_sea_state_code, "sea_state", sea_state,
            "-1 (use significant_wave_height and peak_period) or a WMO code 0..9");
    require(finite(significant_wave_height) && significant_wave_height >= 0.0, "significant_wave_height",
            significant_wave_height, ">= 0");
    require(significant_wave_height <= 30.0, "significant_wave_height", significant_wave_height,
            "<= 30 m (beyond any recorded sea)");
    require(finite(peak_period) && peak_period > 0.0, "peak_period", peak_period, "> 0");
    require(peak_period <= 40.0, "peak_period", peak_period, "<= 40 s");
    require(spectrum == 0 || spectrum == 1, "spectrum", spectrum, "0 (Pierson-Moskowitz) or 1 (JONSWAP)");
    require(finite(jonswap_gamma) && jonswap_gamma >= 1.0 && jonswap_gamma <= 10.0, "jonswap_gamma",
            jonswap_gamma, "in [1, 10]");
    require(finite(wave_direction_from), "wave_direction_from", wave_direction_from, "finite");
    require(frequency_count >= 1 && frequency_count <= 4096, "frequency_count", frequency_count, "in [1, 4096]");
    require(direction_count >= 1 && direction_count <= 360, "direction_count", direction_count, "in [1, 360]");
    require(finite(spot_x), "spot_x", spot_x, "finite");
    require(finite(spot_y), "spot_y", spot_y, "finite");
    require(finite(spot_height_above_waterline), "spot_height_above_waterline", spot_height_above_waterline, "finite");
    require(finite(hull_length) && hull_length > 0.0, "hull_length", hull_length, "> 0");
    require(finite(hull_beam) && hull_beam > 0.0, "hull_beam", hull_beam, "> 0");
    require(finite(hull_draught) && hull_draught > 0.0, "hull_draught", hull_draught, "> 0");
    require(finite(hull_block_coefficient) && hull_block_coefficient > 0.0 && hull_block_coefficient <= 1.0,
            "hull_block_coefficient", hull_block_coefficient, "in (0, 1]");
    require(finite(roll_period) && roll_period > 0.0, "roll_period", roll_period, "> 0");
    require(finite(roll_damping_ratio) && roll_damping_ratio > 0.0 && roll_damping_ratio <= 1.0,
            "roll_damping_ratio", roll_damping_ratio, "in (0, 1]");
    require(finite(roll_effective_slope) && roll_effective_slope >= 0.0 && roll_effective_slope <= 1.0,
            "roll_effective_slope", roll_effective_slope, "in [0, 1]");
    require(finite(yaw_factor) && yaw_factor >= 0.0 && yaw_factor <= 1.0, "yaw_factor", yaw_factor, "in [0, 1]");
    require(finite(cg_height_above_waterline), "cg_height_above_waterline", cg_height_above_waterline, "finite");
}

void ShipMotionModel::initialize(double /*start_time*/) {
    initialized_ = false;
    validate();

    if (sea_state >= 0) {
        const SeaStateCondition c = bales_north_atlantic_sea_state(sea_state);
        used_significant_wave_height = c.significant_wave_height;
        used_peak_period = c.peak_period;
    } else {
        used_significant_wave_height = significant_wave_height;
        used_peak_period = significant_wave_height > 0.0 ? peak_period : 0.0;
    }
    relative_wave_direction = relative_travel_direction(wave_direction_from, ship_heading);
    spot_z = -(spot_height_above_waterline - cg_height_above_waterline);
    frozen_ = {ship_speed, ship_heading, initial_north, initial_east, cg_height_above_waterline,
               spot_x, spot_y, spot_z};

    terms_.clear();
    if (used_significant_wave_height > 0.0) {
        const WaveSpectrum spec(spectrum == 1 ? SpectrumShape::jonswap : SpectrumShape::pierson_moskowitz,
                                used_significant_wave_height, used_peak_period, jonswap_gamma);
        const WaveDiscretisation disc{frequency_count, direction_count, long_crested};
        // The seed is an FMI Integer (32 bit); its bit pattern seeds the generator.
        const auto waves = generate_wave_components(spec, disc, static_cast<std::uint32_t>(seed));
        const ShipHullData hull{hull_length, hull_beam, hull_draught, hull_block_coefficient,
                                roll_period, roll_damping_ratio, roll_effective_slope, yaw_factor,
                                cg_height_above_waterline, spot_height_above_waterline, spot_x, spot_y};
        const ShipResponse response(hull, ship_speed);
        const double side = std::sin(relative_wave_direction) < 0.0 ? -1.0 : 1.0;
        terms_.reserve(waves.size());
        for (const auto& w : waves) {
            const double beta = relative_wave_direction + side * w.direction;
            const ResponseAmplitudeOperators r = response.at(w.frequency, beta);
            ComponentTerm t{};
            t.encounter_frequency = r.encounter_frequency;
            t.phase = w.phase;
            t.wave_amplitude = w.amplitude;
            t.direction = beta;
            t.frequency = w.frequency;
            for (int n = 0; n < 6; ++n) {
                const std::complex<double> c = w.amplitude * r.h[static_cast<std::size_t>(n)];
                t.re[n] = c.real();
                t.im[n] = c.imag();
            }
            terms_.push_back(t);
        }
    }
    component_count = static_cast<int>(terms_.size());

    // Expected statistics of the discrete sum (exact long-time variances: sum 1/2 |A H|^2).
    double v_wave = 0.0, v_heave = 0.0, v_roll = 0.0, v_pitch = 0.0, v_dz = 0.0, v_dvz = 0.0;
    for (const auto& t : terms_) {
        auto sq = [](double re, double im) { return re * re + im * im; };
        v_wave += 0.5 * t.wave_amplitude * t.wave_amplitude;
        v_heave += 0.5 * sq(t.re[heave], t.im[heave]);
        v_roll += 0.5 * sq(t.re[roll], t.im[roll]);
        v_pitch += 0.5 * sq(t.re[pitch], t.im[pitch]);
        // Deck vertical (up), linearised: heave + x_d pitch - y_d roll (note 6.5).
        const double re = t.re[heave] + spot_x * t.re[pitch] - spot_y * t.re[roll];
        const double im = t.im[heave] + spot_x * t.im[pitch] - spot_y * t.im[roll];
        v_dz += 0.5 * sq(re, im);
        v_dvz += 0.5 * t.encounter_frequency * t.encounter_frequency * sq(re, im);
    }
    component_significant_wave_height = 4.0 * std::sqrt(v_wave);
    expected_heave_rms = std::sqrt(v_heave);
    expected_roll_rms = std::sqrt(v_roll);
    expected_pitch_rms = std::sqrt(v_pitch);
    expected_deck_vertical_displacement_rms = std::sqrt(v_dz);
    expected_deck_vertical_velocity_rms = std::sqrt(v_dvz);
    initialized_ = true;
}

void ShipMotionModel::update_outputs(double t, std::span<const double> /*x*/) {
    if (!initialized_) throw model::ModelError("ShipMotion: update_outputs called before initialize");
    double eta[6] = {}, rate[6] = {}, acc[6] = {};
    double zeta = 0.0;
    for (const auto& c : terms_) {
        const double phi = c.encounter_frequency * t + c.phase;
        const double cs = std::cos(phi), sn = std::sin(phi);
        const double we = c.encounter_frequency;
        zeta += c.wave_amplitude * cs;
        for (int n = 0; n < 6; ++n) {
            const double re_part = c.re[n] * cs - c.im[n] * sn;  // Re{a H e^{i phi}}
            const double im_part = c.re[n] * sn + c.im[n] * cs;  // Im{a H e^{i phi}}
            eta[n] += re_part;
            rate[n] -= we * im_part;            // Re{i we a H e^{i phi}}
            acc[n] -= we * we * re_part;        // Re{-we^2 a H e^{i phi}}
        }
    }
    const Frozen& f = frozen_;
    const double ch = std::cos(f.heading), sh = std::sin(f.heading);

    // CG in earth axes: mean path plus surge/sway rotated by the mean heading, heave up.
    const Eigen::Vector3d p_cg(f.north0 + f.speed * t * ch + (eta[surge] * ch - eta[sway] * sh),
                               f.east0 + f.speed * t * sh + (eta[surge] * sh + eta[sway] * ch),
                               -f.cg_height - eta[heave]);
    const Eigen::Vector3d v_cg(f.speed * ch + (rate[surge] * ch - rate[sway] * sh),
                               f.speed * sh + (rate[surge] * sh + rate[sway] * ch), -rate[heave]);
    const Eigen::Vector3d a_cg(acc[surge] * ch - acc[sway] * sh, acc[surge] * sh + acc[sway] * ch, -acc[heave]);

    const math::EulerAngles e{eta[roll], eta[pitch], f.heading + eta[yaw]};
    const Eigen::Vector3d euler_rate(rate[roll], rate[pitch], rate[yaw]);
    const Eigen::Vector3d euler_acc(acc[roll], acc[pitch], acc[yaw]);
    const Eigen::Vector3d w = math::body_rates_from_euler_rates(e, euler_rate);
    const Eigen::Vector3d wdot = math::body_angular_acceleration(e, euler_rate, euler_acc);
    const Eigen::Matrix3d r = math::dcm_body_to_earth(e);
    const Eigen::Vector3d rb(f.spot_x, f.spot_y, f.spot_z);

    const Eigen::Vector3d p = p_cg + r * rb;
    const Eigen::Vector3d v = v_cg + r * w.cross(rb);
    const Eigen::Vector3d a = a_cg + r * (wdot.cross(rb) + w.cross(w.cross(rb)));

    spot_position_north = p.x(); spot_position_east = p.y(); spot_position_down = p.z();
    spot_velocity_north = v.x(); spot_velocity_east = v.y(); spot_velocity_down = v.z();
    spot_acceleration_north = a.x(); spot_acceleration_east = a.y(); spot_acceleration_down = a.z();
    deck_roll = e.phi; deck_pitch = e.theta; deck_heading = e.psi;
    deck_roll_rate = euler_rate.x(); deck_pitch_rate = euler_rate.y(); deck_heading_rate = euler_rate.z();
    deck_body_rate_p = w.x(); deck_body_rate_q = w.y(); deck_body_rate_r = w.z();
    deck_body_acceleration_p = wdot.x(); deck_body_acceleration_q = wdot.y(); deck_body_acceleration_r = wdot.z();
    cg_position_north = p_cg.x(); cg_position_east = p_cg.y(); cg_position_down = p_cg.z();
    ship_heave = eta[heave];
    wave_elevation_at_cg = zeta;
}

void ShipMotionModel::archive(model::StateArchive& ar) {
    ar.io(initialized_);
    ar.io(frozen_);
    ar.io(terms_);
    ar.io(used_significant_wave_height);
    ar.io(used_peak_period);
    ar.io(relative_wave_direction);
    ar.io(spot_z);
    ar.io(component_count);
    ar.io(component_significant_wave_height);
    ar.io(expected_heave_rms);
    ar.io(expected_roll_rms);
    ar.io(expected_pitch_rms);
    ar.io(expected_deck_vertical_displacement_rms);
    ar.io(expected_deck_vertical_velocity_rms);
}

}  // namespace rotorsim::ship
