#include "master/sweep/sweep.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <thread>

#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "master/csv_writer.hpp"  // csv_quote
#include "master/model_description.hpp"
#include "master/run_guard.hpp"
#include "master/scenario.hpp"
#include "master/sweep/mpi_sweep.hpp"
#include "master/temp_dir.hpp"

namespace rotorsim::master::sweep {

namespace {

double now_seconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string format_metric(double v) { return std::isnan(v) ? "" : fmt::format("{}", v); }

std::string clock_text(double seconds) {
    auto s = static_cast<long>(std::lround(std::max(0.0, seconds)));
    if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
    return fmt::format("{}:{:02}", s / 60, s % 60);
}

}  // namespace

SweepContext::SweepContext(const SweepOptions& opt, const std::string& work_dir)
    : opt_(opt), work_dir_(work_dir), plan_(opt.plan) {
    for (const auto& m : opt.metrics) {
        Metric parsed = parse_metric(m);
        for (const auto& other : metrics_)
            if (other.name == parsed.name) throw InputError("--metric " + m + ": " + parsed.name + " is declared twice");
        metrics_.push_back(std::move(parsed));
    }
    if (opt.pass) {
        pass_ = Expression::parse(*opt.pass, "--pass");
        for (const auto& n : pass_->names()) {
            bool known = false;
            for (const auto& m : metrics_) known |= m.name == n;
            for (const auto& p : plan_.names()) known |= p == n;
            if (!known) throw InputError(fmt::format("--pass {}: \"{}\" is neither a --metric nor a varied parameter", *opt.pass, n));
        }
    }
    if (opt.only && *opt.only >= plan_.size())
        throw InputError(fmt::format("--only {}: the sweep has runs 0 to {}", *opt.only, plan_.size() - 1));
    for (std::size_t n = plan_.size() - 1; n >= 10; n /= 10) ++index_width_;
}

std::vector<std::size_t> SweepContext::indices() const {
    if (opt_.only) return {*opt_.only};
    std::vector<std::size_t> v(plan_.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = i;
    return v;
}

std::string SweepContext::header() const {
    std::string h = "run";
    auto column = [&h](const std::string& name) {
        h += ',';
        h += csv_quote(name);
    };
    if (plan_.has_labels()) column("label");
    for (const auto& n : plan_.names()) column(n);
    column("status");
    column("reason");
    for (const auto& m : metrics_) column(m.name);
    if (pass_) column("pass");
    return h;
}

std::string SweepContext::result_path(std::size_t index) const {
    return fmt::format("{}/run_{:0{}}.csv", work_dir_, index, index_width_);
}
std::string SweepContext::log_path(std::size_t index) const {
    return fmt::format("{}/run_{:0{}}.log", work_dir_, index, index_width_);
}

RunCommand SweepContext::command(std::size_t index) const {
    RunCommand c;
    c.args = {"run", opt_.scenario, "--no-progress"};
    // The sweep's own options first, then what the user gives every run, then this run's values:
    // a later --set wins, so the varied values override a common --set of the same name.
    for (const auto& a : opt_.run_args) c.args.push_back(a);
    c.args.push_back("--output");
    c.args.push_back(result_path(index));
    Run r = plan_.run(index);
    for (std::size_t k = 0; k < r.values.size(); ++k)
        if (!r.values[k].empty()) {
            c.args.push_back("--set");
            c.args.push_back(plan_.names()[k] + "=" + r.values[k]);
        }
    c.log_path = log_path(index);
    c.timeout = opt_.timeout;
    return c;
}

RunReport SweepContext::report(std::size_t index, const RunOutcome& outcome) const {
    RunReport rep;
    rep.index = index;
    rep.status = outcome.status;
    Run r = plan_.run(index);
    const std::string result = result_path(index);
    std::vector<double> values(metrics_.size(), NAN);
    std::string reason = outcome.reason;
    struct stat st{};
    if (!metrics_.empty() && ::stat(result.c_str(), &st) == 0 && st.st_size > 0) {
        try {
            values = compute_metrics(metrics_, result);
        } catch (const InputError& e) {
            // A metric naming a column the result lacks is the sweep's mistake, not this run's;
            // a result cut short by a crash is this run's (its metrics stay empty).
            std::string what = e.what();
            if (what.rfind("--metric", 0) == 0) rep.abort = what;
            else if (reason.empty()) reason = what;
        }
    }
    if (outcome.status == RunStatus::UsageError) rep.abort = fmt::format("run {}: {}", index, outcome.reason);
    if (pass_ && outcome.status == RunStatus::Ok) {
        std::vector<double> args;
        for (const auto& n : pass_->names()) {
            double v = NAN;
            bool found = false;
            for (std::size_t m = 0; m < metrics_.size() && !found; ++m)
                if (metrics_[m].name == n) v = values[m], found = true;
            for (std::size_t p = 0; p < plan_.names().size() && !found; ++p)
                if (plan_.names()[p] == n) {
                    found = true;
                    try {
                        v = std::stod(r.values[p]);
                    } catch (const std::exception&) {
                        v = NAN;
                    }
                }
            args.push_back(v);
        }
        double verdict = pass_->evaluate(args.data());
        rep.pass = verdict != 0 && !std::isnan(verdict);
    }
    std::string row = std::to_string(index);
    auto field = [&row](const std::string& text) {
        row += ',';
        row += text;
    };
    if (plan_.has_labels()) field(csv_quote(r.label));
    for (const auto& v : r.values) field(csv_quote(v));
    row += ',';
    row += status_name(outcome.status);
    row += ',';
    row += csv_quote(reason);
    for (double v : values) field(format_metric(v));
    if (pass_) row += rep.pass ? ",true" : ",false";
    rep.row = std::move(row);
    if (!opt_.results_dir) {
        ::unlink(result.c_str());
        ::unlink(log_path(index).c_str());
    }
    return rep;
}

void SweepContext::check_against_scenario() const {
    TempDir tmp;
    Scenario s;
    if (ends_with(opt_.scenario, ".fmu")) s = load_fmu_scenario(opt_.scenario, tmp);
    else if (ends_with(opt_.scenario, ".ssd") || ends_with(opt_.scenario, ".ssp")) s = load_ssp_scenario(opt_.scenario, tmp);
    else throw InputError(opt_.scenario + ": unknown file type (expected .fmu, .ssd or .ssp)");
    // Every distinct value of each parameter once (a grid or table has few); random values are
    // checked through run 0 (they all have one type).
    std::set<std::pair<std::size_t, std::string>> seen;
    auto check = [&](std::size_t index) {
        Run r = plan_.run(index);
        for (std::size_t k = 0; k < r.values.size(); ++k) {
            if (r.values[k].empty() || !seen.insert({k, r.values[k]}).second) continue;
            try {
                add_set_option(s, plan_.names()[k] + "=" + r.values[k]);
            } catch (const InputError& e) {
                throw InputError(fmt::format("sweep: run {}: {}", index, e.what()));
            }
        }
    };
    if (opt_.only) return check(*opt_.only);
    // The grid and table values all appear within the runs whose sample number is 0; checking
    // them all is cheap next to one run. Bounded so a 10^6-point grid does not take minutes.
    const std::size_t n = plan_.size();
    for (std::size_t i = 0; i < n && seen.size() < 100000; ++i) check(i);
}

void SummaryTable::add(const RunReport& r) {
    rows_.push_back({r.index, r.row});
    ++counts_[static_cast<int>(r.status)];
    if (r.pass) ++passed_;
}

std::size_t SummaryTable::count(RunStatus s) const { return counts_[static_cast<int>(s)]; }

void SummaryTable::write(const std::string& path) const {
    auto sorted = rows_;
    std::sort(sorted.begin(), sorted.end());
    std::string text = header_ + "\n";
    for (const auto& [i, row] : sorted) text += row + "\n";
    if (path == "-" || path.empty()) {
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fflush(stdout);
        return;
    }
    // Written beside and renamed: a reader never sees half a table, and an old one is replaced
    // only by a complete new one.
    std::string partial = path + ".partial";
    std::FILE* f = std::fopen(partial.c_str(), "wb");
    if (!f) throw InputError(path + ": cannot write the summary");
    bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    ok = std::fflush(f) == 0 && ok;
    ok = ::fsync(fileno(f)) == 0 && ok;
    ok = std::fclose(f) == 0 && ok;
    if (!ok || std::rename(partial.c_str(), path.c_str()) != 0) {
        ::unlink(partial.c_str());
        throw InputError(path + ": cannot write the summary");
    }
}

Progress::Progress(bool enabled, std::size_t total) : enabled_(enabled), total_(total), start_(now_seconds()) {}

void Progress::update(const SummaryTable& t) {
    if (!enabled_) return;
    double now = now_seconds();
    if (now - last_ < 0.25 && t.size() != total_) return;
    last_ = now;
    const std::size_t done = t.size();
    const int width = 30;
    int filled = total_ ? static_cast<int>(width * done / total_) : width;
    double elapsed = now - start_;
    std::string eta = done ? clock_text(elapsed / static_cast<double>(done) * static_cast<double>(total_ - done)) : "?";
    std::size_t bad = done - t.count(RunStatus::Ok);
    std::fprintf(stderr, "\r  [%s%s] %zu/%zu runs%s  elapsed %s  ETA %s\033[K", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total_,
                 bad ? fmt::format(" ({} not ok)", bad).c_str() : "", clock_text(elapsed).c_str(), eta.c_str());
    std::fflush(stderr);
    shown_ = true;
}

void Progress::done() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
}

void run_local(const SweepContext& ctx, const std::vector<std::size_t>& indices, unsigned jobs,
               const std::atomic<bool>& interrupted, SummaryTable& table, Progress& progress, std::string& abort) {
    struct Active {
        std::size_t index;
        std::unique_ptr<RunProcess> process;
    };
    std::vector<Active> active;
    std::size_t next = 0;
    bool stopping = false;
    while (next < indices.size() || !active.empty()) {
        if (!stopping && (interrupted.load() || !abort.empty())) {
            stopping = true;
            for (auto& a : active) a.process->interrupt();
        }
        while (!stopping && active.size() < jobs && next < indices.size()) {
            std::size_t i = indices[next++];
            active.push_back({i, std::make_unique<RunProcess>(ctx.command(i))});
        }
        if (stopping && active.empty()) break;
        bool any = false;
        for (std::size_t k = 0; k < active.size();) {
            if (active[k].process->poll()) {
                RunReport r = ctx.report(active[k].index, active[k].process->outcome());
                if (!r.abort.empty() && abort.empty()) abort = r.abort;
                table.add(r);
                active.erase(active.begin() + static_cast<long>(k));
                any = true;
            } else {
                ++k;
            }
        }
        progress.update(table);
        if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

int run_sweep(const SweepOptions& opt) {
    // The sweep's folder (runs' results and logs unless --results keeps them), removed at the end;
    // the guard's clean-up process removes it even if the sweep is killed. The guard is made
    // before anything else (it forks) and marked finished at once: a signal then only sets the
    // flag, and the sweep stops its runs and writes the table of those that ended.
    TempDir tmp;
    RunGuard guard(tmp.path(), opt.scenario, std::nullopt);
    guard.finished();
    std::string work = tmp.path();
    if (opt.results_dir) {
        if (::mkdir(opt.results_dir->c_str(), 0755) != 0 && errno != EEXIST)
            throw InputError(*opt.results_dir + ": cannot create the results folder");
        work = *opt.results_dir;
    }
    MpiSession mpi;  // initialises MPI only when started by mpirun with more than one rank
    SweepContext ctx(opt, work);
    SummaryTable table(ctx.header());
    std::string abort;
    if (mpi.is_worker()) {
        mpi_worker(ctx, mpi, guard.interrupted());
        return 0;
    }
    try {
        ctx.check_against_scenario();
    } catch (...) {
        mpi_release_workers(mpi);  // they wait for work that will not come
        throw;
    }
    const auto indices = ctx.indices();
    Progress progress(opt.progress, indices.size());
    if (mpi.active()) mpi_dispatch(ctx, mpi, indices, guard.interrupted(), table, progress, abort);
    else run_local(ctx, indices, std::max(1u, opt.jobs), guard.interrupted(), table, progress, abort);
    progress.done();
    if (!abort.empty()) {
        table.write(opt.output);
        throw InputError("sweep: " + abort);
    }
    table.write(opt.output);
    std::string counts;
    for (RunStatus s : {RunStatus::Ok, RunStatus::Failed, RunStatus::Crashed, RunStatus::Timeout, RunStatus::Interrupted})
        if (table.count(s)) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", table.count(s), status_name(s));
    std::fprintf(stderr, "rotorsim-master: sweep: %zu of %zu runs made: %s%s\n", table.size(), indices.size(),
                 counts.c_str(), opt.pass ? fmt::format("; {} pass", table.passed()).c_str() : "");
    if (guard.interrupted().load()) {
        std::fprintf(stderr, "rotorsim-master: %s: sweep interrupted; the table holds the runs that ended\n",
                     opt.scenario.c_str());
        return 1;
    }
    if (opt.min_pass && table.passed() < *opt.min_pass) {
        std::fprintf(stderr, "rotorsim-master: %s: sweep: %zu runs pass, fewer than --min-pass %zu\n",
                     opt.scenario.c_str(), table.passed(), *opt.min_pass);
        return 1;
    }
    return 0;
}

}  // namespace rotorsim::master::sweep
