#pragma once
// One FMU instance: the FMI 2.0 co-simulation state machine over a model. Every fmi2* entry point
// (fmi2_functions.cpp) forwards here; this class returns fmi2Status and logs the reason for every
// non-OK status. It may throw; the entry points turn exceptions into fmi2Error/fmi2Fatal.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "export/fmu_definition.hpp"
#include "export/variable_table.hpp"
#include "fmi2/fmi2Functions.h"
#include "ode/cvode_integrator.hpp"
#include "ode/rk4.hpp"

namespace rotorsim::fmu {

// The states of the FMI 2.0 CS state machine (facts note section 5).
enum class MachineState : int {
    instantiated, initializationMode, stepComplete, stepInProgress, stepFailed, stepCanceled,
    terminated, error, fatal
};
const char* to_string(MachineState);

class Slave {
public:
    Slave(std::string instance_name, const fmi2CallbackFunctions& callbacks, bool logging_on,
          std::string resource_dir);

    // Calls that the entry points forward. `function` names the fmi2 function for messages.
    bool allowed(const char* function, unsigned state_mask);
    fmi2Status set_debug_logging(bool on, size_t n, const fmi2String categories[]);
    fmi2Status setup_experiment(bool tolerance_defined, double tolerance, double start_time,
                                bool stop_defined, double stop_time);
    fmi2Status enter_initialization_mode();
    fmi2Status exit_initialization_mode();
    fmi2Status terminate();
    fmi2Status reset();
    fmi2Status get_real(const fmi2ValueReference vr[], size_t n, fmi2Real value[]);
    fmi2Status get_integer(const fmi2ValueReference vr[], size_t n, fmi2Integer value[]);
    fmi2Status get_boolean(const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]);
    fmi2Status get_string(const fmi2ValueReference vr[], size_t n, fmi2String value[]);
    fmi2Status set_real(const fmi2ValueReference vr[], size_t n, const fmi2Real value[]);
    fmi2Status set_integer(const fmi2ValueReference vr[], size_t n, const fmi2Integer value[]);
    fmi2Status set_boolean(const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]);
    fmi2Status set_string(const fmi2ValueReference vr[], size_t n, const fmi2String value[]);
    fmi2Status do_step(double current_time, double step_size);
    fmi2Status get_fmu_state(fmi2FMUstate* state);
    fmi2Status set_fmu_state(fmi2FMUstate state);
    fmi2Status free_fmu_state(fmi2FMUstate* state);
    fmi2Status serialized_size(fmi2FMUstate state, size_t* size);
    fmi2Status serialize(fmi2FMUstate state, fmi2Byte buffer[], size_t size);
    fmi2Status deserialize(const fmi2Byte buffer[], size_t size, fmi2FMUstate* state);
    fmi2Status get_real_status(fmi2StatusKind kind, fmi2Real* value);
    fmi2Status get_boolean_status(fmi2StatusKind kind, fmi2Boolean* value);

    // Log through the importer's callback if the category is enabled; returns `status`.
    fmi2Status log(fmi2Status status, const std::string& message);
    fmi2Status fail(fmi2Status status, const std::string& message);  // log, and enter error/fatal
    MachineState state() const { return state_; }
    const std::string& instance_name() const { return instance_name_; }

private:
    void create_model();
    void prepare_if_needed();  // (re)initialize the model after parameter changes
    void check_finite_inputs() const;
    void update_outputs();
    std::vector<char> save() ;
    void restore(const char* data, std::size_t size);
    void archive_slave(model::StateArchive& ar);
    const Variable* lookup(VarType type, fmi2ValueReference vr, const char* function);
    fmi2Status check_settable(const Variable& v);
    template <class Value, class Load>
    fmi2Status get_typed(VarType type, const char* function, const fmi2ValueReference vr[], size_t n, Value value[],
                         Load load);
    template <class Value, class Store>
    fmi2Status set_typed(VarType type, const char* function, const fmi2ValueReference vr[], size_t n,
                         const Value value[], Store store);
    void integrate(double t0, double t1, std::vector<double>& x);

    const FmuDefinition& definition_;
    std::string instance_name_;
    fmi2CallbackFunctions callbacks_;  // copied: the importer's struct is valid only during Instantiate
    std::string resource_dir_;
    std::set<std::string> enabled_categories_;

    std::unique_ptr<model::Model> model_;
    VariableTable table_;
    MachineState state_ = MachineState::instantiated;
    bool needs_prepare_ = true;
    bool tolerance_defined_ = false;
    double tolerance_ = 0.0;
    double start_time_ = 0.0;
    bool stop_time_defined_ = false;
    double stop_time_ = 0.0;
    double time_ = 0.0;
    std::vector<double> x_;
    std::vector<double> x_step_;                // the state a step integrates (scratch, no allocation per step)
    std::vector<const Variable*> real_inputs_;  // checked for finiteness before every step
    // The variables by type and value reference (nullptr: none): fmi2Get/Set look each one up
    // every communication step, and a map lookup per variable cost ~1 % of a Puma step.
    // Only references below 65536 (kDenseReferences); the rest through table_.find().
    std::vector<const Variable*> by_reference_[4];
    std::unique_ptr<ode::CvodeIntegrator> cvode_;
    std::unique_ptr<ode::Rk4Integrator> rk4_;
    std::vector<std::string> string_results_;  // keeps fmi2GetString results alive until the next call
};

// Bits for Slave::allowed(): which machine states a function may be called in.
constexpr unsigned bit(MachineState s) { return 1u << static_cast<int>(s); }

}  // namespace rotorsim::fmu
