#include "sensors/actuators_model.hpp"

#include <string>

namespace rotorsim::sensors {

void ActuatorsModel::initialize(double) {
    for (int i = 0; i < kChannels; ++i) {
        const std::string prefix = "ch" + std::to_string(i + 1) + "_";
        channels_[i].initialize(parameters[i], prefix.c_str());
    }
}

void ActuatorsModel::update_outputs(double, std::span<const double>) {
    for (int i = 0; i < kChannels; ++i) {
        position[i] = channels_[i].position();
        rate[i] = channels_[i].rate();
    }
}

void ActuatorsModel::end_of_step(double t0, double t1, std::span<double>) {
    for (int i = 0; i < kChannels; ++i) channels_[i].step(t0, t1, command[i]);
}

void ActuatorsModel::archive(model::StateArchive& ar) {
    for (auto& c : channels_) c.archive(ar);
}

}  // namespace rotorsim::sensors
