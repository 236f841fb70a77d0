// Gps.fmu: GpsModel (HIL paper GPS). NED axis suffixes _n, _e, _d.
#include <string>

#include "export/fmu_definition.hpp"
#include "sensors/gps_model.hpp"

namespace rotorsim::fmu {

const FmuDefinition& fmu_definition() {
    static const FmuDefinition definition{
        "Gps",
        "{9e4f2a61-0d7c-4b38-a5e1-27c6f80b3d95}",
        [](const std::string&) { return std::make_unique<sensors::GpsModel>(); },
        [](model::Model& base, VariableTable& t) {
            auto& m = static_cast<sensors::GpsModel&>(base);
            using C = Causality;
            using V = Variability;
            t.real(1, "sample_period", m.sample_period, C::parameter, V::fixed);
            t.real(2, "latency", m.latency, C::parameter, V::fixed);
            t.real(3, "position_cep50", m.position_cep50, C::parameter, V::fixed);
            t.real(4, "velocity_cep50", m.velocity_cep50, C::parameter, V::fixed);
            t.real(5, "position_correlation_time", m.position_correlation_time, C::parameter, V::fixed);
            t.real(6, "velocity_correlation_time", m.velocity_correlation_time, C::parameter, V::fixed);
            t.boolean(7, "errors_on", m.errors_on, C::parameter, V::fixed);
            t.integer(8, "seed", m.seed, C::parameter, V::fixed);
            t.boolean(9, "require_aligned_steps", m.require_aligned_steps, C::parameter, V::fixed);
            t.real(10, "reference_latitude", m.reference_latitude, C::parameter, V::fixed);
            t.real(11, "reference_longitude", m.reference_longitude, C::parameter, V::fixed);
            t.real(12, "reference_altitude", m.reference_altitude, C::parameter, V::fixed);
            t.real(20, "position_sigma", m.position_sigma, C::calculatedParameter, V::fixed);
            t.real(21, "velocity_sigma", m.velocity_sigma, C::calculatedParameter, V::fixed);
            const char* axis[3] = {"_n", "_e", "_d"};
            for (unsigned i = 0; i < 3; ++i) {
                t.real(30 + i, std::string("true_position") + axis[i], m.true_position[i], C::input);
                t.real(33 + i, std::string("true_velocity") + axis[i], m.true_velocity[i], C::input);
            }
            for (unsigned i = 0; i < 3; ++i) {
                t.real(40 + i, std::string("position") + axis[i], m.position[i], C::output, V::discrete);
                t.real(43 + i, std::string("velocity") + axis[i], m.velocity[i], C::output, V::discrete);
            }
            t.real(46, "latitude", m.latitude, C::output, V::discrete);
            t.real(47, "longitude", m.longitude, C::output, V::discrete);
            t.real(48, "altitude", m.altitude, C::output, V::discrete);
            t.real(49, "fix_time", m.fix_time, C::output, V::discrete);
            t.integer(50, "fix_count", m.fix_count, C::output);
            t.boolean(51, "new_fix", m.new_fix, C::output);
            t.boolean(52, "fix_valid", m.fix_valid, C::output);
        }};
    return definition;
}

}  // namespace rotorsim::fmu
