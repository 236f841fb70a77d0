#pragma once
// The scenario events file (run --events FILE): one test input per line,
//   at TIME set VAR VALUE
//   at TIME step VAR DELTA
//   at TIME ramp VAR DELTA (rate R | duration D | until T)
//   at TIME doublet VAR amplitude A width W
//   at TIME 3211 VAR amplitude A width W
//   at TIME sweep VAR amplitude A from F0 [Hz] to F1 [Hz] duration D [law linear|exponential]
// with '#' starting a comment, blank lines ignored, fields separated by blanks, keyword fields in
// any order. This reads the text only; the names are resolved against the run by test_inputs.hpp.
#include <string>
#include <vector>

#include "master/test_signal.hpp"

namespace rotorsim::master {

struct EventSpec {
    int line = 0;
    double time = 0;
    std::string verb;        // set, step, ramp, doublet, 3211, sweep
    std::string target;      // the variable's name as for --set
    std::string value_text;  // set: the value as written (parsed by the variable's type later)
    TestSignal signal;       // the other verbs; signal.start == time
};

// Throws InputError "<display>: line N: <what>".
std::vector<EventSpec> parse_events(const std::string& text, const std::string& display);
std::vector<EventSpec> read_events_file(const std::string& path);

}  // namespace rotorsim::master
