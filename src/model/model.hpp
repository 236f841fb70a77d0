#pragma once
// The one interface every dynamic model implements (DESIGN.md, "The model interface"):
//   x' = f(t, x, u; p),   y = g(t, x, u; p).
// Inputs u, parameters p and outputs y are plain data members of the concrete model, addressed by
// whoever drives it (the FMU binding, trim, tests). A model never integrates itself: the driver owns
// the state vector and the integrator, so trim, linearisation and FMU export share one model.
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

#include "model/state_archive.hpp"

namespace rotorsim::model {

// Thrown for a non-physical parameter or an impossible request; `what()` names the culprit.
class ModelError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Model {
public:
    virtual ~Model() = default;

    // Validate parameters (throw ModelError naming the parameter) and build everything derived
    // from them. Called again whenever parameters may have changed before the run starts.
    virtual void initialize(double start_time) = 0;

    // Number of continuous states (may depend on parameters; valid after initialize()).
    virtual std::size_t state_size() const { return 0; }
    virtual void initial_state(std::span<double> x) const { (void)x; }
    // State derivatives with inputs held at their current member values.
    virtual void derivatives(double t, std::span<const double> x, std::span<double> xdot) const {
        (void)t; (void)x; (void)xdot;
    }
    // Outputs y = g(t, x, u; p) into the output members.
    virtual void update_outputs(double t, std::span<const double> x) = 0;

    // Discrete updates at the end of a communication step [t_start, t_end] (sampling, noise,
    // delay lines). May change x (a reset of a state). Default: none.
    virtual void end_of_step(double t_start, double t_end, std::span<double> x) {
        (void)t_start; (void)t_end; (void)x;
    }

    // Whether a fixed-step integrator is wanted (real-time use, or periodic models where fixed
    // azimuth steps matter); 0 means "use the variable-step CVODE integrator".
    virtual double fixed_step() const { return 0.0; }

    // A report of what initialize() found (e.g. eigenvalues, a trim), for the driver to log;
    // empty when there is nothing to say. The FMU logs it under logEvents after initialization.
    virtual std::string initialization_report() const { return {}; }

    // Save or restore everything beyond x, inputs, parameters and time that the model needs to
    // continue exactly (random-generator state, delay buffers, derived data). One function serves
    // both directions; see StateArchive.
    virtual void archive(StateArchive& ar) { (void)ar; }
};

}  // namespace rotorsim::model
