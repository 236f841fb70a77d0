#pragma once
// `rotorsim-master sweep`: one scenario run many times with different parameter values (a grid,
// a table, Monte Carlo samples; variants.hpp), each run a `rotorsim-master run` child process
// (run_process.hpp), summarised in one table: a row per run with its parameters, its status
// (ok / failed / crashed / timeout / interrupted) and why, and the declared metrics (metrics.hpp).
// Runs go to --jobs local processes, or, started under mpirun, to every MPI rank (mpi_sweep.hpp).
// Rows are in run order whatever ran them, so the table does not depend on --jobs or the ranks.
#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "master/sweep/metrics.hpp"
#include "master/sweep/run_process.hpp"
#include "master/sweep/variants.hpp"

namespace rotorsim::master::sweep {

struct SweepOptions {
    std::string scenario;                   // .fmu, .ssd or .ssp
    SweepPlanSpec plan;
    std::vector<std::string> metrics;       // --metric specs
    std::optional<std::string> pass;        // --pass expression over metric (and parameter) names
    std::vector<std::string> run_args;      // given to every run (after "--")
    std::string output = "-";               // summary CSV
    std::optional<std::string> results_dir; // keep each run's result and log there
    std::optional<std::size_t> only;        // run just this index
    unsigned jobs = 1;
    std::optional<double> timeout;          // seconds per run
    std::optional<std::size_t> min_pass;    // exit 1 when fewer runs pass
    bool progress = false;                  // progress bar with ETA on stderr
};

// What one finished run contributes to the summary.
struct RunReport {
    std::size_t index = 0;
    RunStatus status = RunStatus::Ok;
    bool pass = false;
    std::string row;    // its summary line (CSV, no newline)
    std::string abort;  // non-empty: a mistake in the sweep itself (e.g. a metric names a column
                        // no run has); the sweep stops with this message
};

// Everything a process that executes runs needs: rank 0 and the MPI workers build the same one.
class SweepContext {
public:
    SweepContext(const SweepOptions& opt, const std::string& work_dir);
    const SweepOptions& options() const { return opt_; }
    const SweepPlan& plan() const { return plan_; }
    std::vector<std::size_t> indices() const;  // the runs to make: all, or --only
    std::string header() const;                 // the summary's header line
    RunCommand command(std::size_t index) const;
    // After the run's process ended: metrics from its result, the pass verdict, the row; the
    // run's files removed unless --results keeps them.
    RunReport report(std::size_t index, const RunOutcome& outcome) const;
    // Checks before the first run that every parameter name exists in the scenario and every
    // value given in the grid or table (and run 0's random values) is one it accepts.
    void check_against_scenario() const;

private:
    std::string result_path(std::size_t index) const;
    std::string log_path(std::size_t index) const;
    const SweepOptions& opt_;
    std::string work_dir_;
    SweepPlan plan_;
    std::vector<Metric> metrics_;
    std::optional<Expression> pass_;
    int index_width_ = 1;
};

// The summary of the runs made so far, written in run order.
class SummaryTable {
public:
    explicit SummaryTable(std::string header) : header_(std::move(header)) {}
    void add(const RunReport& r);
    std::size_t count(RunStatus s) const;
    std::size_t passed() const { return passed_; }
    std::size_t size() const { return rows_.size(); }
    // To `path` ("-": stdout), through a temporary file renamed into place.
    void write(const std::string& path) const;

private:
    std::string header_;
    std::vector<std::pair<std::size_t, std::string>> rows_;
    std::size_t counts_[6]{};
    std::size_t passed_ = 0;
};

// The progress bar (stderr, only when enabled).
class Progress {
public:
    Progress(bool enabled, std::size_t total);
    void update(const SummaryTable& t);
    void done();

private:
    bool enabled_;
    std::size_t total_;
    double start_, last_ = 0;
    bool shown_ = false;
};

// The whole sweep; returns the exit code (0: every run made and recorded, whatever its status;
// 1: bad input, interrupted, or fewer than --min-pass runs passed). Throws InputError.
int run_sweep(const SweepOptions& opt);

// Local execution: up to opt.jobs runs at a time. Stops launching when `interrupted` is set or a
// report carries an abort, and interrupts the running ones.
void run_local(const SweepContext& ctx, const std::vector<std::size_t>& indices, unsigned jobs,
               const std::atomic<bool>& interrupted, SummaryTable& table, Progress& progress, std::string& abort);

}  // namespace rotorsim::master::sweep
