#pragma once
// Four servo actuator channels (HIL paper: main-rotor collective, longitudinal and lateral
// swash-plate cyclic, tail-rotor collective; any four commands will do). No continuous states:
// each channel is advanced at the end of every communication step by its exact solution for the
// held command (see ActuatorChannel), so the result does not depend on an integrator.
#include <array>

#include "model/model.hpp"
#include "sensors/actuator_channel.hpp"

namespace rotorsim::sensors {

class ActuatorsModel : public model::Model {
public:
    static constexpr int kChannels = 4;
    // parameters, per channel
    std::array<ActuatorParameters, kChannels> parameters{};
    // inputs: commanded positions
    std::array<double, kChannels> command{};
    // outputs: actual positions and rates
    std::array<double, kChannels> position{};
    std::array<double, kChannels> rate{};

    void initialize(double start_time) override;
    void update_outputs(double t, std::span<const double> x) override;
    void end_of_step(double t0, double t1, std::span<double> x) override;
    void archive(model::StateArchive& ar) override;

    const ActuatorChannel& channel(int i) const { return channels_[i]; }

private:
    std::array<ActuatorChannel, kChannels> channels_{};
};

}  // namespace rotorsim::sensors
