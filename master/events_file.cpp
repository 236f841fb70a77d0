#include "master/events_file.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <exception>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "master/lexical.hpp"
#include "master/model_description.hpp"

namespace rotorsim::master {
namespace {

std::vector<std::string> split_blanks(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string tok; in >> tok;) out.push_back(tok);
    return out;
}

// One line's fields, with the errors that name the file and the line.
class LineReader {
public:
    LineReader(std::vector<std::string> fields, std::string where) : f_(std::move(fields)), where_(std::move(where)) {}

    [[noreturn]] void fail(const std::string& what) const { throw InputError(where_ + ": " + what); }

    std::size_t size() const { return f_.size(); }
    const std::string& at(std::size_t i) const { return f_[i]; }

    double number(std::size_t i, const std::string& what) const {
        if (i >= f_.size()) fail("missing " + what);
        auto v = parse_xs_double(f_[i]);
        if (!v) fail(fmt::format("{}: \"{}\" is not a number", what, f_[i]));
        if (!std::isfinite(*v)) fail(fmt::format("{}: \"{}\" is not a finite number", what, f_[i]));
        return *v;
    }
    double positive(std::size_t i, const std::string& what) const {
        double v = number(i, what);
        if (!(v > 0)) fail(fmt::format("{}: {} is not positive", what, f_[i]));
        return v;
    }

    // "key value" pairs from field `from` on; each key once, only the allowed ones; a unit "Hz"
    // may follow the value of a key listed in `hz`. Returns key -> field index of its value.
    std::map<std::string, std::size_t> keywords(std::size_t from, const std::string& verb,
                                                const std::vector<std::string>& allowed,
                                                const std::vector<std::string>& hz = {}) const {
        std::map<std::string, std::size_t> out;
        for (std::size_t i = from; i < f_.size();) {
            const std::string& key = f_[i];
            bool known = false;
            for (const auto& a : allowed) known |= a == key;
            if (!known) {
                std::string list;
                for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
                fail(fmt::format("unexpected \"{}\" ({} takes {})", key, verb, list));
            }
            if (out.count(key)) fail(fmt::format("\"{}\" given twice", key));
            if (i + 1 >= f_.size()) fail(fmt::format("missing the value after \"{}\"", key));
            out[key] = i + 1;
            i += 2;
            for (const auto& h : hz)
                if (h == key && i < f_.size() && f_[i] == "Hz") ++i;
        }
        return out;
    }
    std::size_t require(const std::map<std::string, std::size_t>& kw, const std::string& key, const std::string& verb) const {
        auto it = kw.find(key);
        if (it == kw.end()) fail(fmt::format("{} needs \"{}\"", verb, key));
        return it->second;
    }
    void no_more_than(std::size_t n, const std::string& after) const {
        if (f_.size() > n) fail(fmt::format("unexpected \"{}\" after {}", f_[n], after));
    }

private:
    std::vector<std::string> f_;
    std::string where_;
};

EventSpec parse_line(const LineReader& r, int line) {
    EventSpec e;
    e.line = line;
    if (r.at(0) != "at") r.fail(fmt::format("unknown keyword \"{}\" (a line reads \"at TIME VERB VARIABLE ...\")", r.at(0)));
    e.time = r.number(1, "the time after \"at\"");
    if (r.size() < 3) r.fail("missing the verb (set, step, ramp, doublet, 3211 or sweep) after the time");
    e.verb = r.at(2);
    if (r.size() < 4) r.fail(fmt::format("missing the variable after \"{}\"", e.verb));
    e.target = r.at(3);
    TestSignal& s = e.signal;
    s.start = e.time;
    if (e.verb == "set") {
        if (r.size() < 5) r.fail("missing the value after the variable");
        e.value_text = r.at(4);
        r.no_more_than(5, "the value");
    } else if (e.verb == "step") {
        s.shape = SignalShape::Step;
        s.amplitude = r.number(4, "the step's change");
        r.no_more_than(5, "the step's change");
    } else if (e.verb == "ramp") {
        s.shape = SignalShape::Ramp;
        s.amplitude = r.number(4, "the ramp's change");
        auto kw = r.keywords(5, "ramp", {"rate", "duration", "until"});
        if (kw.size() != 1) r.fail("ramp needs exactly one of \"rate R\", \"duration D\" or \"until T\"");
        if (kw.count("rate")) {
            double rate = r.positive(kw["rate"], "rate");
            if (s.amplitude == 0) r.fail("a ramp of change 0 has no duration at any rate");
            s.duration = std::abs(s.amplitude) / rate;
        } else if (kw.count("duration")) {
            s.duration = r.positive(kw["duration"], "duration");
        } else {
            double until = r.number(kw["until"], "until");
            if (!(until > e.time)) r.fail(fmt::format("until {} is not after the event time {}", until, e.time));
            s.duration = until - e.time;
        }
    } else if (e.verb == "doublet" || e.verb == "3211") {
        s.shape = e.verb == "doublet" ? SignalShape::Doublet : SignalShape::M3211;
        auto kw = r.keywords(4, e.verb, {"amplitude", "width"});
        s.amplitude = r.number(r.require(kw, "amplitude", e.verb), "amplitude");
        s.duration = r.positive(r.require(kw, "width", e.verb), "width");
    } else if (e.verb == "sweep") {
        s.shape = SignalShape::Sweep;
        auto kw = r.keywords(4, "sweep", {"amplitude", "from", "to", "duration", "law"}, {"from", "to"});
        s.amplitude = r.number(r.require(kw, "amplitude", "sweep"), "amplitude");
        s.f0 = r.positive(r.require(kw, "from", "sweep"), "from (Hz)");
        s.f1 = r.positive(r.require(kw, "to", "sweep"), "to (Hz)");
        s.duration = r.positive(r.require(kw, "duration", "sweep"), "duration");
        s.law = SweepLaw::Exponential;
        if (kw.count("law")) {
            const std::string& law = r.at(kw["law"]);
            if (law == "linear") s.law = SweepLaw::Linear;
            else if (law != "exponential") r.fail(fmt::format("law \"{}\": expected linear or exponential", law));
        }
        // The phase reaches at most 2 pi max(f0, f1) T. Beyond 1e15 rad a double no longer resolves
        // a tenth of a cycle (and far beyond, the phase overflows and the input becomes NaN): such
        // a sweep cannot be computed, whatever was meant (found by fuzz_events: duration 1e308).
        const double max_phase = 2 * std::numbers::pi * std::max(s.f0, s.f1) * s.duration;
        if (!(max_phase <= 1e15))
            r.fail(fmt::format("sweep of {:.3g} cycles: its phase cannot be computed (at most 1.6e14 cycles)",
                               max_phase / (2 * std::numbers::pi)));
    } else {
        r.fail(fmt::format("unknown verb \"{}\" (expected set, step, ramp, doublet, 3211 or sweep)", e.verb));
    }
    // Every edge of a pulse at a representable time (found by fuzz_events: a doublet 1.5e308 s
    // wide ended at t = inf).
    for (double j : s.jumps())
        if (!std::isfinite(j)) r.fail(fmt::format("width {}: the {} would end after the largest representable time",
                                                  s.duration, e.verb));
    return e;
}

}  // namespace

std::vector<EventSpec> parse_events(const std::string& text, const std::string& display) {
    std::vector<EventSpec> out;
    std::istringstream in(text);
    int line = 0;
    for (std::string s; std::getline(in, s);) {
        ++line;
        if (auto hash = s.find('#'); hash != std::string::npos) s.erase(hash);
        auto fields = split_blanks(s);
        if (fields.empty()) continue;
        out.push_back(parse_line(LineReader(std::move(fields), fmt::format("{}: line {}", display, line)), line));
    }
    return out;
}

std::vector<EventSpec> read_events_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string text;
    try {  // a folder opens, then fails on the first read (libstdc++ throws from underflow)
        if (in) text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::exception&) {
        in.setstate(std::ios::badbit);
    }
    if (!in || in.bad()) throw InputError(path + ": cannot read the events file");
    return parse_events(text, path);
}

}  // namespace rotorsim::master
