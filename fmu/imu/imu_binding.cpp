// Imu.fmu: ImuModel (gyros, accelerometers, AHRS). Body-axis suffixes _x, _y, _z (FRD).
#include <string>

#include "export/fmu_definition.hpp"
#include "sensors/imu_model.hpp"

namespace rotorsim::fmu {

const FmuDefinition& fmu_definition() {
    static const FmuDefinition definition{
        "Imu",
        "{c71e4b93-6f2a-4d15-8e0b-3a9d52f6c8e1}",
        [](const std::string&) { return std::make_unique<sensors::ImuModel>(); },
        [](model::Model& base, VariableTable& t) {
            auto& m = static_cast<sensors::ImuModel&>(base);
            using C = Causality;
            using V = Variability;
            t.real(1, "sample_period", m.sample_period, C::parameter, V::fixed);
            t.real(2, "latency", m.latency, C::parameter, V::fixed);
            t.real(3, "gyro_bias_sigma", m.gyro_bias_sigma, C::parameter, V::fixed);
            t.real(4, "gyro_bias_random_walk", m.gyro_bias_random_walk, C::parameter, V::fixed);
            t.real(5, "gyro_noise_density", m.gyro_noise_density, C::parameter, V::fixed);
            t.real(6, "gyro_scale_factor_sigma", m.gyro_scale_factor_sigma, C::parameter, V::fixed);
            t.real(7, "accel_bias_sigma", m.accel_bias_sigma, C::parameter, V::fixed);
            t.real(8, "accel_bias_random_walk", m.accel_bias_random_walk, C::parameter, V::fixed);
            t.real(9, "accel_noise_density", m.accel_noise_density, C::parameter, V::fixed);
            t.real(10, "accel_scale_factor_sigma", m.accel_scale_factor_sigma, C::parameter, V::fixed);
            t.real(11, "levelling_time_constant", m.levelling_time_constant, C::parameter, V::fixed);
            t.real(12, "initial_heading", m.initial_heading, C::parameter, V::fixed);
            t.boolean(13, "errors_on", m.errors_on, C::parameter, V::fixed);
            t.integer(14, "seed", m.seed, C::parameter, V::fixed);
            t.boolean(15, "require_aligned_steps", m.require_aligned_steps, C::parameter, V::fixed);
            const char* axis[3] = {"_x", "_y", "_z"};
            const char* rate[3] = {"body_rate_p", "body_rate_q", "body_rate_r"};
            for (unsigned i = 0; i < 3; ++i) t.real(20 + i, rate[i], m.body_rate[i], C::input);
            for (unsigned i = 0; i < 3; ++i)
                t.real(23 + i, std::string("specific_force") + axis[i], m.specific_force[i], C::input);
            for (unsigned i = 0; i < 3; ++i)
                t.real(30 + i, std::string("gyro") + axis[i], m.gyro[i], C::output, V::discrete);
            for (unsigned i = 0; i < 3; ++i)
                t.real(33 + i, std::string("accel") + axis[i], m.accel[i], C::output, V::discrete);
            t.real(36, "roll", m.roll, C::output, V::discrete);
            t.real(37, "pitch", m.pitch, C::output, V::discrete);
            t.real(38, "yaw", m.yaw, C::output, V::discrete);
            t.real(39, "sample_time", m.sample_time, C::output, V::discrete);
            t.integer(40, "sample_count", m.sample_count, C::output);
        }};
    return definition;
}

}  // namespace rotorsim::fmu
