// libFuzzer target: the scenario events file (master/events_file.hpp parse_events, what
// `run --events FILE` reads) and the signals it yields, sampled around each event: a parsed
// event must have a finite time and give a finite value at every time (the parser refuses what
// would not).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "master/events_file.hpp"
#include "master/model_description.hpp"

using namespace rotorsim::master;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        for (const EventSpec& e : parse_events(text, "fuzz.events")) {
            if (!std::isfinite(e.time) || e.line < 1 || e.target.empty()) std::abort();
            if (e.verb == "set") continue;
            const TestSignal& s = e.signal;
            for (double dt : {-1.0, 0.0, 1e-3, 0.5, 1.0, 3.0, 10.0, 100.0}) {
                double v = s.value(e.time + dt, 1e-9);
                if (!std::isfinite(v)) std::abort();
            }
            for (double j : s.jumps())
                if (!std::isfinite(j)) std::abort();
        }
    } catch (const InputError&) {
    }
    return 0;
}
