#pragma once
// The values the master moves between components: per component, the variables it reads (link
// sources, recorded columns) and the inputs it writes, grouped by base type so each exchange is
// at most four fmi2Get/fmi2Set calls per component. Shared by the stepping algorithms
// (cosim.cpp, loop_solver, multirate, variable_step); they differ only in when they call these.
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "master/fmu_instance.hpp"
#include "master/run_guard.hpp"
#include "master/scenario.hpp"

namespace rotorsim::master::stepping {

enum Kind { kReal = 0, kInt = 1, kBool = 2, kStr = 3 };

inline Kind kind_of(const std::string& type) {
    if (type == "Real") return kReal;
    if (type == "Boolean") return kBool;
    if (type == "String") return kStr;
    return kInt;  // Integer and Enumeration travel as fmi2Integer
}

struct Slot {
    Kind kind = kReal;
    std::size_t pos = 0;
};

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

// One value of any type set on one variable (start values, --set, test inputs).
inline void set_value(Instance& inst, const ScalarVariable& v, const Value& val) {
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

inline void get_all(Comp& c, bool init_mode) {
    auto& rd = c.reads;
    auto n = [&](Kind k) { return init_mode ? c.n_link_reads[k] : rd.vr[k].size(); };
    c.inst->get_real(rd.vr[kReal].data(), n(kReal), rd.r.data());
    c.inst->get_integer(rd.vr[kInt].data(), n(kInt), rd.i.data());
    c.inst->get_boolean(rd.vr[kBool].data(), n(kBool), rd.b.data());
    c.inst->get_string(rd.vr[kStr].data(), n(kStr), rd.s.data());
}

// The value transfer `t` delivers from the source's current reads (Real: factor*y + offset).
inline double transferred_real(const std::vector<Comp>& comps, const Transfer& t) {
    return t.factor * comps[t.src_comp].reads.r[t.src.pos] + t.offset;
}

// Copies source values into `buf` (returns whether anything changed), without setting them.
inline bool transfer(const std::vector<Comp>& comps, Buffer& buf, const std::vector<Transfer>& in) {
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
    return changed;
}

// Sets every value of `buf` (one fmi2Set call per base type).
inline void set_all(Instance& inst, const Buffer& buf) {
    inst.set_real(buf.vr[kReal].data(), buf.vr[kReal].size(), buf.r.data());
    inst.set_integer(buf.vr[kInt].data(), buf.vr[kInt].size(), buf.i.data());
    inst.set_boolean(buf.vr[kBool].data(), buf.vr[kBool].size(), buf.b.data());
    inst.set_string(buf.vr[kStr].data(), buf.vr[kStr].size(), buf.s.data());
}

// transfer() then set_all(): the exchange of one component.
inline bool transfer_and_set(std::vector<Comp>& comps, Comp& c, Buffer& buf, const std::vector<Transfer>& in) {
    bool changed = transfer(comps, buf, in);
    set_all(*c.inst, buf);
    return changed;
}

// Makes the WatchedCall that announces a call into component `comp` to the run's watch (see
// run_guard.hpp), so that a call that never returns can be named.
struct Watcher {
    CallWatch* watch = nullptr;
    const Scenario* s = nullptr;
    WatchedCall operator()(std::size_t comp, const char* call, double t = 0, double h = 0) const {
        return WatchedCall(watch, s->fmus[comp].get(), &s->names[comp], call, t, h);
    }
};

}  // namespace rotorsim::master::stepping
