#pragma once
// Test model with continuous states and an analytic solution: a mass-spring-damper
//   m x'' + c x' + k x = F(t),  F an input held over each communication step.
// It exercises the export layer end to end (CVODE or RK4 inside a step, outputs, discrete
// end-of-step updates, all four variable types, parameter checks, FMU state).
#include <cmath>
#include <string>

#include "model/model.hpp"

namespace rotorsim::test {

class OscillatorModel : public model::Model {
public:
    // parameters
    double mass = 2.0;          // kg
    double stiffness = 50.0;    // N/m
    double damping = 0.8;       // N s/m
    double x0 = 0.1;            // m
    double v0 = 0.0;            // m/s
    bool use_rk4 = false;
    double rk4_step = 1e-3;     // s
    std::string label = "oscillator";
    // input
    double force = 0.0;         // N
    // outputs
    double position = 0.0, velocity = 0.0, acceleration = 0.0, energy = 0.0;
    int steps_taken = 0;
    bool moving_up = false;

    void initialize(double) override {
        if (!(mass > 0)) throw model::ModelError("parameter mass = " + std::to_string(mass) + " must be > 0");
        if (!(stiffness >= 0)) throw model::ModelError("parameter stiffness must be >= 0");
        if (!(damping >= 0)) throw model::ModelError("parameter damping must be >= 0");
        if (use_rk4 && !(rk4_step > 0)) throw model::ModelError("parameter rk4_step must be > 0");
        steps_taken = 0;
    }
    std::size_t state_size() const override { return 2; }
    void initial_state(std::span<double> x) const override {
        x[0] = x0;
        x[1] = v0;
    }
    void derivatives(double, std::span<const double> x, std::span<double> xdot) const override {
        xdot[0] = x[1];
        xdot[1] = (force - damping * x[1] - stiffness * x[0]) / mass;
    }
    void update_outputs(double, std::span<const double> x) override {
        position = x[0];
        velocity = x[1];
        acceleration = (force - damping * x[1] - stiffness * x[0]) / mass;
        energy = 0.5 * mass * x[1] * x[1] + 0.5 * stiffness * x[0] * x[0];
        moving_up = x[1] > 0;
    }
    void end_of_step(double, double, std::span<double>) override { ++steps_taken; }
    double fixed_step() const override { return use_rk4 ? rk4_step : 0.0; }
};

}  // namespace rotorsim::test
