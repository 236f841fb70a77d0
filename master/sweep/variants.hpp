#pragma once
// The runs of a sweep: which parameter values run K gets. Three sources, combined as a product
// (table rows slowest, then each --vary axis in the order given, then the Monte Carlo samples
// fastest):
//   --vary NAME=a,b,c        a list of values (text, passed to --set as written)
//   --vary NAME=lo:hi        the integers lo..hi
//   --vary NAME=lo:step:hi   lo, lo+step, ... up to hi (lo + i*step, never accumulated)
//   --table FILE.csv         one run per row; each column a parameter, an empty cell leaves that
//                            parameter alone; columns "run", "status", "reason" and "pass" are
//                            ignored and "label" is carried into the summary, so a sweep's
//                            summary table can drive another sweep
//   --samples N --seed S --dist NAME=uniform(a,b)|normal(mean,sd)|list(v1,v2,...)
//   --seed-param NAME        an integer in [1, 2^31-1] per run (an FMU's random seed)
// Random values of run K depend only on S and K (a counter-based generator: SplitMix64 of S and
// K, then xoshiro256** in the parameters' order), never on which process ran it or on the other
// runs, so `--only K` repeats run K bit for bit. Indices are 0-based.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rotorsim::master::sweep {

struct Distribution {
    enum class Kind { Uniform, Normal, List } kind = Kind::Uniform;
    double a = 0, b = 0;             // uniform bounds / normal mean and standard deviation
    std::vector<std::string> items;  // list
};

struct SweepPlanSpec {
    std::vector<std::string> vary;            // --vary specs
    std::optional<std::string> table;         // --table path
    std::optional<std::size_t> samples;       // --samples
    std::uint64_t seed = 1;                   // --seed
    std::vector<std::string> dists;           // --dist specs
    std::vector<std::string> seed_params;     // --seed-param names
};

struct Run {
    std::size_t index = 0;
    std::string label;                // from the table's "label" column
    std::vector<std::string> values;  // aligned with SweepPlan::names(); "" = not set in this run
};

class SweepPlan {
public:
    // Throws InputError naming the option (and the table's file and line) on bad input.
    explicit SweepPlan(const SweepPlanSpec& spec);

    std::size_t size() const;
    const std::vector<std::string>& names() const { return names_; }
    bool has_labels() const { return has_labels_; }
    Run run(std::size_t index) const;  // 0 <= index < size()

private:
    struct Axis {
        std::size_t param;  // index into names_
        std::vector<std::string> values;
    };
    struct Random {
        std::size_t param;
        Distribution dist;
    };
    std::size_t add_name(const std::string& name, const std::string& where);

    std::vector<std::string> names_;
    std::vector<std::vector<std::string>> table_rows_;  // aligned with names_ (prefix)
    std::vector<std::string> table_labels_;
    std::vector<std::size_t> table_params_;  // table column -> names_ index
    bool has_labels_ = false;
    std::vector<Axis> axes_;
    std::size_t samples_ = 1;
    bool random_ = false;
    std::uint64_t seed_ = 1;
    std::vector<Random> randoms_;
    std::vector<std::size_t> seed_params_;
};

// The generator behind the Monte Carlo values (exposed for its tests).
class RunRandom {
public:
    RunRandom(std::uint64_t seed, std::uint64_t run_index);
    std::uint64_t next();
    double uniform01();        // [0, 1) with 53 random bits
    double standard_normal();  // Box-Muller (both halves: deterministic, no cached state across runs)

private:
    std::uint64_t s_[4];
    double spare_ = 0;
    bool has_spare_ = false;
};

}  // namespace rotorsim::master::sweep
