#include "master/result_file.hpp"

#include <algorithm>
#include <cctype>
#include <exception>

#include "master/csv_writer.hpp"
#include "master/output_interval.hpp"

namespace rotorsim::master {
namespace {

// The same rows to two writers: a MAT result and the CSV that --expect compares.
class TeeWriter final : public ResultWriter {
public:
    TeeWriter(std::unique_ptr<ResultWriter> a, std::unique_ptr<ResultWriter> b) : a_(std::move(a)), b_(std::move(b)) {}
    ~TeeWriter() override {
        try {
            close();
        } catch (const std::exception&) {
            // Already failing: the first error is the one reported.
        }
    }
    void header(const std::vector<std::string>& c) override { a_->header(c), b_->header(c); }
    void begin_row(double t) override { a_->begin_row(t), b_->begin_row(t); }
    void real(double v) override { a_->real(v), b_->real(v); }
    void integer(long v) override { a_->integer(v), b_->integer(v); }
    void text(const std::string& v) override { a_->text(v), b_->text(v); }
    void end_row() override { a_->end_row(), b_->end_row(); }
    void close() override {
        // Both are closed even if the first fails; its error is the one reported.
        std::exception_ptr first;
        for (auto* w : {a_.get(), b_.get()}) try {
                w->close();
            } catch (...) {
                if (!first) first = std::current_exception();
            }
        if (first) std::rethrow_exception(first);
    }

private:
    std::unique_ptr<ResultWriter> a_, b_;
};

}  // namespace

std::optional<ResultFormat> result_format(const std::string& path) {
    if (path.empty() || path == "-") return ResultFormat::Csv;
    const auto dot = path.find_last_of("./");
    if (dot == std::string::npos || path[dot] != '.') return std::nullopt;
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == "csv") return ResultFormat::Csv;
    if (ext == "mat") return ResultFormat::Mat;
    return std::nullopt;
}

std::unique_ptr<ResultWriter> open_result_file(const std::string& path, const ResultFileOptions& opt) {
    std::unique_ptr<ResultWriter> w;
    if (result_format(path) == ResultFormat::Mat) w = std::make_unique<MatWriter>(path, opt.mat_version);
    else w = std::make_unique<CsvWriter>(path);
    if (!opt.also_csv.empty()) w = std::make_unique<TeeWriter>(std::move(w), std::make_unique<CsvWriter>(opt.also_csv));
    if (opt.steps_per_row > 1)
        w = std::make_unique<DecimatingWriter>(std::move(w), static_cast<double>(opt.steps_per_row) * opt.step, opt.step);
    return w;
}

}  // namespace rotorsim::master
