#include "master/sweep/variants.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "master/csv_compare.hpp"
#include "master/lexical.hpp"
#include "master/model_description.hpp"  // InputError

namespace rotorsim::master::sweep {

namespace {

std::string trim(const std::string& s) {
    auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        auto p = s.find(sep, start);
        out.push_back(trim(s.substr(start, p == std::string::npos ? std::string::npos : p - start)));
        if (p == std::string::npos) return out;
        start = p + 1;
    }
}

std::pair<std::string, std::string> name_and_value(const std::string& spec, const std::string& option) {
    auto eq = spec.find('=');
    if (eq == std::string::npos || trim(spec.substr(0, eq)).empty())
        throw InputError(fmt::format("{} {}: expected NAME=...", option, spec));
    return {trim(spec.substr(0, eq)), trim(spec.substr(eq + 1))};
}

double number(const std::string& text, const std::string& where) {
    auto v = parse_xs_double(text);
    if (!v || !std::isfinite(*v)) throw InputError(fmt::format("{}: \"{}\" is not a finite number", where, text));
    return *v;
}

std::string format_number(double v) { return fmt::format("{}", v); }

// "lo:hi" integers, "lo:step:hi" reals, or a comma-separated list.
std::vector<std::string> axis_values(const std::string& text, const std::string& where) {
    if (text.empty()) throw InputError(where + ": no values");
    if (text.find(':') != std::string::npos && text.find(',') == std::string::npos) {
        auto parts = split(text, ':');
        if (parts.size() == 2) {
            auto lo = parse_xs_int(parts[0]), hi = parse_xs_int(parts[1]);
            if (!lo || !hi) throw InputError(where + ": lo:hi takes integers (lo:step:hi for reals)");
            if (*hi < *lo) throw InputError(where + ": hi is below lo");
            if (static_cast<long>(*hi) - *lo >= 10000000) throw InputError(where + ": more than 10^7 values");
            std::vector<std::string> v;
            for (long i = *lo; i <= *hi; ++i) v.push_back(std::to_string(i));
            return v;
        }
        if (parts.size() == 3) {
            double lo = number(parts[0], where), step = number(parts[1], where), hi = number(parts[2], where);
            if (!(step > 0)) throw InputError(where + ": the step must be positive");
            if (hi < lo) throw InputError(where + ": hi is below lo");
            double n = (hi - lo) / step;
            if (n >= 1e7) throw InputError(where + ": more than 10^7 values");
            // The end is included when it lies on the grid within rounding.
            auto count = static_cast<std::size_t>(std::floor(n + 1e-9 * std::max(1.0, n))) + 1;
            std::vector<std::string> v;
            for (std::size_t i = 0; i < count; ++i) v.push_back(format_number(lo + static_cast<double>(i) * step));
            return v;
        }
        throw InputError(where + ": expected lo:hi or lo:step:hi");
    }
    auto v = split(text, ',');
    for (const auto& x : v)
        if (x.empty()) throw InputError(where + ": an empty value in the list");
    return v;
}

Distribution parse_distribution(const std::string& text, const std::string& where) {
    auto open = text.find('(');
    if (open == std::string::npos || text.back() != ')')
        throw InputError(where + ": expected uniform(a,b), normal(mean,sd) or list(v1,v2,...)");
    std::string kind = trim(text.substr(0, open));
    auto args = split(text.substr(open + 1, text.size() - open - 2), ',');
    Distribution d;
    if (kind == "uniform" || kind == "normal") {
        if (args.size() != 2) throw InputError(where + ": " + kind + "() takes two numbers");
        d.kind = kind == "uniform" ? Distribution::Kind::Uniform : Distribution::Kind::Normal;
        d.a = number(args[0], where);
        d.b = number(args[1], where);
        if (d.kind == Distribution::Kind::Uniform && !(d.b > d.a)) throw InputError(where + ": uniform(a,b) needs a < b");
        if (d.kind == Distribution::Kind::Normal && !(d.b >= 0))
            throw InputError(where + ": normal(mean,sd) needs sd >= 0");
    } else if (kind == "list") {
        d.kind = Distribution::Kind::List;
        d.items = args;
        for (const auto& x : args)
            if (x.empty()) throw InputError(where + ": an empty value in the list");
    } else {
        throw InputError(where + ": unknown distribution \"" + kind + "\" (uniform, normal, list)");
    }
    return d;
}

std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

bool reserved_column(const std::string& c) { return c == "run" || c == "status" || c == "reason" || c == "pass"; }

}  // namespace

RunRandom::RunRandom(std::uint64_t seed, std::uint64_t run_index) {
    // Seed and index mixed through SplitMix64 (its outputs decorrelate neighbouring inputs), then
    // expanded into the xoshiro256** state as its authors recommend.
    std::uint64_t x = seed;
    std::uint64_t h = splitmix64(x);
    x = h ^ (run_index * 0xd1b54a32d192ed03ULL);
    for (auto& s : s_) s = splitmix64(x);
}

std::uint64_t RunRandom::next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}

double RunRandom::uniform01() { return static_cast<double>(next() >> 11) * 0x1p-53; }

double RunRandom::standard_normal() {
    if (has_spare_) {
        has_spare_ = false;
        return spare_;
    }
    double u1 = 0;
    while (u1 == 0) u1 = uniform01();  // log(0) excluded
    double u2 = uniform01();
    double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2 * M_PI * u2);
    has_spare_ = true;
    return r * std::cos(2 * M_PI * u2);
}

std::size_t SweepPlan::add_name(const std::string& name, const std::string& where) {
    for (const auto& n : names_)
        if (n == name) throw InputError(where + ": " + name + " is varied twice");
    names_.push_back(name);
    return names_.size() - 1;
}

SweepPlan::SweepPlan(const SweepPlanSpec& spec) {
    if (spec.table) {
        CsvTable t = read_csv(*spec.table);
        std::vector<int> label_col(1, -1);
        std::vector<std::pair<std::size_t, std::size_t>> cols;  // table column -> name index
        for (std::size_t c = 0; c < t.columns.size(); ++c) {
            const std::string& name = trim(t.columns[c]);
            if (name == "label") {
                label_col[0] = static_cast<int>(c);
                has_labels_ = true;
            } else if (!reserved_column(name)) {
                if (name.empty()) throw InputError(*spec.table + ": line 1: an empty column name");
                cols.push_back({c, add_name(name, *spec.table + ": line 1")});
            }
        }
        if (t.rows.empty()) throw InputError(*spec.table + ": no rows");
        for (const auto& row : t.rows) {
            std::vector<std::string> values(cols.size());
            for (std::size_t k = 0; k < cols.size(); ++k) values[k] = trim(row[cols[k].first]);
            table_rows_.push_back(std::move(values));
            table_labels_.push_back(label_col[0] >= 0 ? row[static_cast<std::size_t>(label_col[0])] : "");
        }
        for (const auto& c : cols) table_params_.push_back(c.second);
    }
    for (const auto& v : spec.vary) {
        auto [name, text] = name_and_value(v, "--vary");
        std::string where = "--vary " + v;
        Axis a{add_name(name, where), axis_values(text, where)};
        axes_.push_back(std::move(a));
    }
    if (spec.samples) {
        if (*spec.samples == 0) throw InputError("--samples: must be at least 1");
        samples_ = *spec.samples;
    }
    if ((!spec.dists.empty() || !spec.seed_params.empty()) && !spec.samples)
        throw InputError("--dist/--seed-param: give --samples N (the number of random runs per variant)");
    random_ = spec.samples.has_value();
    seed_ = spec.seed;
    for (const auto& d : spec.dists) {
        auto [name, text] = name_and_value(d, "--dist");
        std::string where = "--dist " + d;
        Random r{add_name(name, where), parse_distribution(text, where)};
        randoms_.push_back(std::move(r));
    }
    for (const auto& p : spec.seed_params) seed_params_.push_back(add_name(trim(p), "--seed-param " + p));
    if (table_rows_.empty() && axes_.empty() && !random_)
        throw InputError("sweep: nothing to vary (give --vary, --table or --samples)");
    // The product must fit an index (and be something a machine can run).
    long double total = static_cast<long double>(std::max<std::size_t>(1, table_rows_.size())) * samples_;
    for (const auto& a : axes_) total *= static_cast<long double>(a.values.size());
    if (total > 1e9L) throw InputError(fmt::format("sweep: {:.0Lf} runs is more than 10^9", total));
}

std::size_t SweepPlan::size() const {
    std::size_t n = std::max<std::size_t>(1, table_rows_.size()) * samples_;
    for (const auto& a : axes_) n *= a.values.size();
    return n;
}

Run SweepPlan::run(std::size_t index) const {
    Run r;
    r.index = index;
    r.values.assign(names_.size(), "");
    std::size_t rest = index;
    const std::size_t sample = rest % samples_;
    rest /= samples_;
    (void)sample;  // the sample number only matters through the run index below
    for (std::size_t k = axes_.size(); k-- > 0;) {
        const Axis& a = axes_[k];
        r.values[a.param] = a.values[rest % a.values.size()];
        rest /= a.values.size();
    }
    if (!table_rows_.empty()) {
        const auto& row = table_rows_[rest];
        for (std::size_t k = 0; k < row.size(); ++k) r.values[table_params_[k]] = row[k];
        r.label = table_labels_[rest];
    }
    if (random_) {
        RunRandom rng(seed_, index);
        for (const auto& x : randoms_) {
            switch (x.dist.kind) {
            case Distribution::Kind::Uniform:
                r.values[x.param] = format_number(x.dist.a + (x.dist.b - x.dist.a) * rng.uniform01());
                break;
            case Distribution::Kind::Normal:
                r.values[x.param] = format_number(x.dist.a + x.dist.b * rng.standard_normal());
                break;
            case Distribution::Kind::List:
                r.values[x.param] = x.dist.items[rng.next() % x.dist.items.size()];
                break;
            }
        }
        for (std::size_t p : seed_params_)
            r.values[p] = std::to_string(1 + rng.next() % (std::numeric_limits<std::int32_t>::max() - 1ULL));
    }
    return r;
}

}  // namespace rotorsim::master::sweep
