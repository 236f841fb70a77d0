#pragma once
// Test inputs of a run: the --events files (events_file.hpp) and the --input table
// (input_table.hpp), resolved against the scenario and applied by the stepping loop.
//
// At each communication point t_i, after the connection values are transferred and before
// fmi2DoStep (at t0: in initialization mode, in each pass of the initialization exchange), every
// scheduled variable is set to
//     base(t_i) + the sum of its signals (step, ramp, doublet, 3211, sweep) at t_i
// where base is the --input column's value at t_i, else the last `set` at or before t_i, else
// the value its connection delivers at that step (a test input superimposed on the loop), else
// its value from start/.ssv/--set. The value is held over the step [t_i, t_i+1).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "master/fmu_instance.hpp"
#include "master/scenario.hpp"
#include "master/test_signal.hpp"

namespace rotorsim::master {

struct TestInputFiles {
    std::vector<std::string> events;  // --events, in order (a later `set` wins at equal times)
    std::string input;                // --input ("" = none)
    bool linear = true;               // --input-interpolation linear (Real columns; others hold)
};

// Why `v` may not be changed between communication steps ("" = it may): FMI 2.0 allows inputs
// and tunable parameters in step mode.
std::string why_not_settable_while_stepping(const ScalarVariable& v);

class TestInputs {
public:
    // Reads the files and resolves their names as --set does (including "<system>.<connector>").
    // Adds the files to s.input_files (so --output cannot overwrite them). Throws InputError
    // "<file>: line N[, column C]: <what>".
    static TestInputs read(Scenario& s, const TestInputFiles& files);

    // Checks every event time against [start, stop) and warns of jumps between communication
    // points; fixes the time tolerance (1e-9 h). Call before run_scenario. Throws InputError.
    void prepare(double start, double stop, double step);

    bool empty() const { return targets_.empty(); }
    // The variables given values, for warn_unconnected_inputs.
    std::vector<VarId> variables() const;

    // Sets every scheduled variable of component `comp` to its value at t. `delivered(var)` is
    // the Real value the connections deliver to that variable now (asked only of connected ones).
    void apply(std::size_t comp, double t, Instance& inst, const std::function<double(std::size_t)>& delivered) const;

private:
    struct Set {
        double time;
        Value value;
    };
    struct Target {
        VarId var;
        std::string name;  // qualified, for messages
        const ScalarVariable* sv = nullptr;
        bool connected = false;
        Value fixed_base;                  // from start/.ssv/--set (unconnected variables)
        std::vector<Set> sets;             // in time order; at equal times the later one wins
        std::vector<TestSignal> signals;   // Real variables only
        std::vector<Value> table;          // the --input column, per row (empty: none)
        std::vector<double> table_real;    // the same for a Real column
    };
    struct TimedEvent {
        std::string where;  // "<file>: line N"
        std::string verb;
        double time;
        std::vector<double> jumps;
    };
    Target& target(const Scenario& s, VarId v);
    Value value_at(const Target& x, double t, const std::function<double(std::size_t)>& delivered) const;

    std::vector<Target> targets_;
    std::vector<std::vector<std::size_t>> by_comp_;  // component -> indices into targets_
    std::vector<TimedEvent> events_;
    std::vector<double> table_times_;
    bool linear_ = true;
    double tol_ = 0;
};

}  // namespace rotorsim::master
