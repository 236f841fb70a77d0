#include "master/cosim.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include <fmt/format.h>

#include "master/fmu_instance.hpp"
#include "master/system_graph.hpp"
#include "master/test_inputs.hpp"

namespace rotorsim::master {
namespace {

enum Kind { kReal = 0, kInt = 1, kBool = 2, kStr = 3 };

Kind kind_of(const std::string& type) {
    if (type == "Real") return kReal;
    if (type == "Boolean") return kBool;
    if (type == "String") return kStr;
    return kInt;  // Integer and Enumeration travel as fmi2Integer
}

struct Slot {
    Kind kind = kReal;
    std::size_t pos = 0;
};

// Values of one component exchanged in one direction, grouped by base type so each exchange is
// at most four fmi2Get/fmi2Set calls per component, whatever the number of connections.
struct Buffer {
    std::vector<fmi2ValueReference> vr[4];
    std::vector<double> r;
    std::vector<int> i, b;
    std::vector<std::string> s;

    Slot add(Kind k, fmi2ValueReference ref) {
        vr[k].push_back(ref);
        switch (k) {
        case kReal: r.push_back(0); break;
        case kInt: i.push_back(0); break;
        case kBool: b.push_back(0); break;
        case kStr: s.emplace_back(); break;
        }
        return {k, vr[k].size() - 1};
    }
};

struct Transfer {
    std::size_t src_comp;
    Slot src, dst;
    double factor, offset;
};

struct Comp {
    std::unique_ptr<Instance> inst;
    Buffer reads;                    // link sources first, then recorded-only variables
    std::size_t n_link_reads[4]{};   // prefix of reads that may be read in initialization mode
    std::map<std::size_t, Slot> read_slot;  // var index -> slot in reads
    Buffer writes;                   // inputs fed by step links
    std::vector<Transfer> step_in;
    Buffer init_writes;              // step links and parameter links, for initialization mode
    std::vector<Transfer> init_in;
    // Real destination var index -> its position in writes.r / init_writes.r: the value a
    // connection delivers, to which a test input (--events) is added.
    std::map<std::size_t, std::size_t> step_real_pos, init_real_pos;
};

void get_all(Comp& c, bool init_mode) {
    auto& rd = c.reads;
    auto n = [&](Kind k) { return init_mode ? c.n_link_reads[k] : rd.vr[k].size(); };
    c.inst->get_real(rd.vr[kReal].data(), n(kReal), rd.r.data());
    c.inst->get_integer(rd.vr[kInt].data(), n(kInt), rd.i.data());
    c.inst->get_boolean(rd.vr[kBool].data(), n(kBool), rd.b.data());
    c.inst->get_string(rd.vr[kStr].data(), n(kStr), rd.s.data());
}

// Copies source values into `buf` (returns whether anything changed) and sets them.
bool transfer_and_set(std::vector<Comp>& comps, Comp& c, Buffer& buf, const std::vector<Transfer>& in) {
    bool changed = false;
    for (const auto& t : in) {
        const Buffer& src = comps[t.src_comp].reads;
        switch (t.dst.kind) {
        case kReal: {
            double v = t.factor * src.r[t.src.pos] + t.offset;
            // NaN == NaN here: a NaN that stays NaN has settled (it is reported elsewhere).
            changed |= buf.r[t.dst.pos] != v && !(std::isnan(v) && std::isnan(buf.r[t.dst.pos]));
            buf.r[t.dst.pos] = v;
            break;
        }
        case kInt:
            changed |= buf.i[t.dst.pos] != src.i[t.src.pos];
            buf.i[t.dst.pos] = src.i[t.src.pos];
            break;
        case kBool:
            changed |= buf.b[t.dst.pos] != src.b[t.src.pos];
            buf.b[t.dst.pos] = src.b[t.src.pos];
            break;
        case kStr:
            changed |= buf.s[t.dst.pos] != src.s[t.src.pos];
            buf.s[t.dst.pos] = src.s[t.src.pos];
            break;
        }
    }
    c.inst->set_real(buf.vr[kReal].data(), buf.vr[kReal].size(), buf.r.data());
    c.inst->set_integer(buf.vr[kInt].data(), buf.vr[kInt].size(), buf.i.data());
    c.inst->set_boolean(buf.vr[kBool].data(), buf.vr[kBool].size(), buf.b.data());
    c.inst->set_string(buf.vr[kStr].data(), buf.vr[kStr].size(), buf.s.data());
    return changed;
}

void set_value(Instance& inst, const ScalarVariable& v, const Value& val) {
    fmi2ValueReference vr = v.value_reference;
    if (auto* d = std::get_if<double>(&val)) inst.set_real(&vr, 1, d);
    else if (auto* i = std::get_if<int>(&val)) inst.set_integer(&vr, 1, i);
    else if (auto* b = std::get_if<bool>(&val)) {
        int x = *b ? fmi2True : fmi2False;
        inst.set_boolean(&vr, 1, &x);
    } else {
        inst.set_string(&vr, 1, &std::get<std::string>(val));
    }
}

std::string join(const std::vector<std::string>& v, const char* sep) {
    std::string out;
    for (const auto& x : v) out += (out.empty() ? "" : sep) + x;
    return out;
}

}  // namespace

std::size_t step_count(double start, double stop, double h, const std::string& file) {
    if (!(h > 0) || !std::isfinite(h)) throw InputError(fmt::format("{}: --step: {} is not a positive step size", file, h));
    if (!(stop > start)) throw InputError(fmt::format("{}: --stop: stop time {} is not after start time {}", file, stop, start));
    double n = (stop - start) / h;
    double rounded = std::round(n);
    // A shorter last step would need canHandleVariableCommunicationStepSize; a whole number of
    // steps keeps every communication point on the t0 + i*h grid.
    if (std::abs(n - rounded) > 1e-9 * std::max(1.0, n))
        throw InputError(fmt::format("{}: --step: (stop - start) = {} is not a whole number of steps of {}", file,
                                     stop - start, h));
    if (rounded > 1e12) throw InputError(fmt::format("{}: --step: {} steps is too many", file, rounded));
    return static_cast<std::size_t>(rounded);
}

RunResult run_scenario(Scenario& s, const RunOptions& opt, ResultWriter* out) {
    // Every call into an FMU is announced to the watch (if any), so that a call that never
    // returns can be named: which FMU, which instance, which call, at what time.
    auto watched = [&](std::size_t ci, const char* call, double t = 0, double h = 0) {
        return WatchedCall(opt.call_watch, s.fmus[ci].get(), &s.names[ci], call, t, h);
    };
    const std::size_t nsteps = step_count(opt.start, opt.stop, opt.step, s.file);
    const std::size_t nc = s.fmus.size();

    std::vector<const ModelDescription*> mds;
    for (const auto& f : s.fmus) mds.push_back(&f->md());
    SystemGraph graph = analyse_system(mds, s.names, s.links);
    for (const auto& loop : graph.loops) {
        std::string msg = fmt::format("{}: algebraic loop (direct feedthrough in a cycle): {} -> {}", s.file,
                                      join(loop, " -> "), loop.front());
        if (opt.refuse_loops) throw InputError(msg + " (refused by --refuse-loops)");
        std::fprintf(stderr,
                     "rotorsim-master: warning: %s; it is run without iteration, so the loop carries a one-step "
                     "delay\n",
                     msg.c_str());
    }

    std::vector<Comp> comps(nc);
    // Reads: link sources first (readable in initialization mode), then recorded columns.
    for (const auto& l : s.links) {
        Comp& c = comps[l.src.comp];
        if (c.read_slot.count(l.src.var)) continue;
        const ScalarVariable& v = s.var(l.src);
        c.read_slot[l.src.var] = c.reads.add(kind_of(v.type), v.value_reference);
    }
    for (auto& c : comps)
        for (int k = 0; k < 4; ++k) c.n_link_reads[k] = c.reads.vr[k].size();
    for (const auto& col : s.columns) {
        Comp& c = comps[col.var.comp];
        if (c.read_slot.count(col.var.var)) continue;
        const ScalarVariable& v = s.var(col.var);
        c.read_slot[col.var.var] = c.reads.add(kind_of(v.type), v.value_reference);
    }
    for (const auto& l : s.links) {
        Comp& c = comps[l.dst.comp];
        const ScalarVariable& v = s.var(l.dst);
        Kind k = kind_of(v.type);
        Slot src = comps[l.src.comp].read_slot.at(l.src.var);
        c.init_in.push_back({l.src.comp, src, c.init_writes.add(k, v.value_reference), l.factor, l.offset});
        if (!l.init_only) c.step_in.push_back({l.src.comp, src, c.writes.add(k, v.value_reference), l.factor, l.offset});
        if (k == kReal) {
            c.init_real_pos[l.dst.var] = c.init_in.back().dst.pos;
            if (!l.init_only) c.step_real_pos[l.dst.var] = c.step_in.back().dst.pos;
        }
    }
    std::vector<std::pair<std::size_t, Slot>> column_slots;
    for (const auto& col : s.columns) column_slots.push_back({col.var.comp, comps[col.var.comp].read_slot.at(col.var.var)});

    auto write_row = [&](double t) {
        if (!out) return;
        out->begin_row(t);
        for (const auto& [ci, slot] : column_slots) {
            const Buffer& b = comps[ci].reads;
            switch (slot.kind) {
            case kReal: out->real(b.r[slot.pos]); break;
            case kInt: out->integer(b.i[slot.pos]); break;
            case kBool: out->integer(b.b[slot.pos]); break;
            case kStr: out->text(b.s[slot.pos]); break;
            }
        }
        out->end_row();
    };
    // Test inputs (--events, --input; test_inputs.hpp): set on component ci after its connection
    // values and before it steps (at t0: in each initialization pass), so that they override or add
    // to what the connections delivered. Whatever iterates the transfers must call it after each.
    auto apply_test_inputs = [&](std::size_t ci, double t, bool init) {
        if (!opt.test_inputs) return;
        Comp& c = comps[ci];
        auto w = watched(ci, "fmi2Set* (test inputs)", t);
        opt.test_inputs->apply(ci, t, *c.inst, [&](std::size_t var) {
            if (!init)
                if (auto it = c.step_real_pos.find(var); it != c.step_real_pos.end()) return c.writes.r[it->second];
            return c.init_writes.r[c.init_real_pos.at(var)];  // also a parameter fed at initialization only
        });
    };
    auto check_interrupt = [&] {
        if (opt.interrupted && opt.interrupted->load()) throw SimulationError(s.file + ": interrupted");
    };

    // Instantiate -> start values -> SetupExperiment -> EnterInitializationMode -> inputs and
    // exchange -> ExitInitializationMode (fmi2-cs-facts.md section 12).
    for (std::size_t c = 0; c < nc; ++c) {
        auto w = watched(c, "fmi2Instantiate", opt.start);
        comps[c].inst =
            make_instance(*s.fmus[c], s.names[c], {opt.log_debug, opt.isolate, opt.step_timeout, opt.interrupted});
    }
    for (const auto& a : s.assignments)
        if (s.var(a.target).causality != "input") {
            auto w = watched(a.target.comp, "fmi2Set* (start values)", opt.start);
            set_value(*comps[a.target.comp].inst, s.var(a.target), a.value);
        }
    for (std::size_t c = 0; c < nc; ++c) {
        std::optional<double> tol = s.tolerance;
        if (!tol) tol = s.fmus[c]->md().default_experiment.tolerance;
        auto w = watched(c, "fmi2SetupExperiment", opt.start);
        comps[c].inst->setup_experiment(opt.start, opt.stop, tol);
    }
    for (std::size_t c = 0; c < nc; ++c) {
        auto w = watched(c, "fmi2EnterInitializationMode", opt.start);
        comps[c].inst->enter_initialization();
    }
    for (const auto& a : s.assignments)
        if (s.var(a.target).causality == "input") {
            auto w = watched(a.target.comp, "fmi2Set* (inputs)", opt.start);
            set_value(*comps[a.target.comp].inst, s.var(a.target), a.value);
        }
    // The exchange is iterated to a fixed point (set and get may interleave in initialization
    // mode). Without a cycle one pass in data-flow order settles every value and a second one
    // confirms it; a cycle of components (A feeds B, B feeds A) needs more, even without an
    // algebraic loop: one pass in declaration order would hand an input fed by a later component
    // the 0 of an empty buffer instead of that component's initial output.
    const int max_passes = 50;
    bool settled = false;
    std::vector<std::string> unsettled;
    for (int pass = 0; pass < max_passes && !settled; ++pass) {
        settled = pass > 0;
        unsettled.clear();
        for (std::size_t ci : graph.order) {
            Comp& c = comps[ci];
            auto w = watched(ci, "initialization exchange (fmi2Set*/fmi2Get*)", opt.start);
            if (!c.init_in.empty() && transfer_and_set(comps, c, c.init_writes, c.init_in)) {
                settled = false;
                unsettled.push_back(s.names[ci]);
            }
            apply_test_inputs(ci, opt.start, true);
            get_all(c, true);
        }
    }
    if (!settled)
        std::fprintf(stderr, "rotorsim-master: warning: %s: initial values did not settle in %d passes of the "
                             "initialization exchange (inputs of %s still changing); the run starts from the last "
                             "pass\n",
                     s.file.c_str(), max_passes, join(unsettled, ", ").c_str());
    for (std::size_t c = 0; c < nc; ++c) {
        auto w = watched(c, "fmi2ExitInitializationMode", opt.start);
        comps[c].inst->exit_initialization();
    }
    for (std::size_t c = 0; c < nc; ++c) {
        auto w = watched(c, "fmi2Get* (initial outputs)", opt.start);
        get_all(comps[c], false);
    }

    RunResult result;
    write_row(opt.start);
    result.end_time = opt.start;

    const bool tty_progress = opt.progress;
    auto last_progress = std::chrono::steady_clock::now();
    bool progress_shown = false;
    for (std::size_t i = 0; i < nsteps; ++i) {
        check_interrupt();
        // Both ends from the grid: h_i = t_{i+1} - t_i keeps every point exactly t0 + i*h.
        const double t = opt.start + static_cast<double>(i) * opt.step;
        const double t_next = (i + 1 == nsteps) ? opt.stop : opt.start + static_cast<double>(i + 1) * opt.step;
        const double h = t_next - t;
        // An FMU may end the simulation in this step (fmi2Discard + fmi2Terminated). If it got to
        // the end of the step (fmi2LastSuccessfulTime = t + h, as the Reference FMU Stair does at
        // t = 9), the step is complete: the others finish it too and its row is written, as
        // fmusim and FMPy do. If it stopped inside the step, the last complete row stays the last.
        const Instance* ended = nullptr;
        bool ended_inside_step = false;
        auto step = [&](std::size_t ci) {
            Comp& c = comps[ci];
            auto w = watched(ci, "fmi2DoStep", t, h);
            if (c.inst->do_step(t, h) == StepOutcome::Ok) return true;
            if (!ended) ended = c.inst.get();
            const double lst = c.inst->last_successful_time();
            if (lst < t_next - 1e-9 * std::max(std::abs(t_next), h)) ended_inside_step = true;
            return !ended_inside_step;
        };
        if (opt.algorithm == Algorithm::GaussSeidel) {
            for (std::size_t ci : graph.order) {
                Comp& c = comps[ci];
                if (!c.step_in.empty()) {
                    auto w = watched(ci, "fmi2Set* (inputs)", t);
                    transfer_and_set(comps, c, c.writes, c.step_in);
                }
                apply_test_inputs(ci, t, false);
                if (!step(ci)) break;
                auto w = watched(ci, "fmi2Get* (outputs)", t_next);
                get_all(c, false);  // after fmi2Terminated the values are meaningful (FMI 2.0 4.2.4)
            }
        } else {
            // Every component sees the others' outputs at t: all sets before any step.
            for (std::size_t ci = 0; ci < nc; ++ci)
                if (!comps[ci].step_in.empty()) {
                    auto w = watched(ci, "fmi2Set* (inputs)", t);
                    transfer_and_set(comps, comps[ci], comps[ci].writes, comps[ci].step_in);
                }
            for (std::size_t ci = 0; ci < nc; ++ci) apply_test_inputs(ci, t, false);
            for (std::size_t ci = 0; ci < nc; ++ci)
                if (!step(ci)) break;
            if (!ended_inside_step)
                for (std::size_t ci = 0; ci < nc; ++ci) {
                    auto w = watched(ci, "fmi2Get* (outputs)", t_next);
                    get_all(comps[ci], false);
                }
        }
        if (ended && !ended_inside_step) {
            write_row(t_next);
            result.end_time = t_next;
            result.steps = i + 1;
        }
        if (ended) {
            result.ended_by_fmu = true;
            result.note = fmt::format("{}: instance \"{}\" ended the simulation at t={} (fmi2Discard with "
                                      "fmi2Terminated); last row at t={}",
                                      ended->fmu().display(), ended->name(), ended->last_successful_time(),
                                      result.end_time);
            break;
        }
        write_row(t_next);
        result.end_time = t_next;
        result.steps = i + 1;
        if (tty_progress) {
            auto now = std::chrono::steady_clock::now();
            if (now - last_progress > std::chrono::milliseconds(250)) {
                std::fprintf(stderr, "\r  t = %.6g / %.6g  (%3.0f%%)", t_next, opt.stop,
                             100.0 * static_cast<double>(i + 1) / static_cast<double>(nsteps));
                std::fflush(stderr);
                last_progress = now;
                progress_shown = true;
            }
        }
    }
    if (progress_shown) std::fprintf(stderr, "\r\033[K");
    // Terminate explicitly (not in the destructors) so a failing fmi2Terminate is reported.
    for (std::size_t ci = 0; ci < nc; ++ci) {
        InstanceState st = comps[ci].inst->state();
        auto w = watched(ci, "fmi2Terminate", result.end_time);
        if (st == InstanceState::StepComplete || st == InstanceState::StepFailed) comps[ci].inst->terminate();
    }
    for (std::size_t ci = 0; ci < nc; ++ci) {  // FreeInstance, while the libraries are still loaded
        auto w = watched(ci, "fmi2FreeInstance", result.end_time);
        comps[ci].inst.reset();
    }
    comps.clear();
    return result;
}

}  // namespace rotorsim::master
