#pragma once
// Result rows written as they are produced, each complete row with one write() to the file: a run
// that fails, is killed or crashes inside an FMU half-way leaves every completed row on disk and
// never a row cut in half (the kernel has it once write() returns; the process can die at any
// point after). That costs one system call per communication step (measured by bench_master);
// close() also fsyncs a result file, so a finished run's results survive a power cut too.
#include <string>
#include <vector>

#include "master/result_writer.hpp"

namespace rotorsim::master {

class CsvWriter final : public ResultWriter {
public:
    // `path` "-" (or empty) writes to stdout. Throws std::runtime_error if the file cannot be created.
    explicit CsvWriter(const std::string& path);
    ~CsvWriter() override;
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    void header(const std::vector<std::string>& columns) override;  // "time" is written first
    void begin_row(double time) override;
    void real(double v) override;
    void integer(long v) override;
    void text(const std::string& v) override;
    void end_row() override;
    void close() override;
    const std::string& path() const { return path_; }

private:
    void write_line();
    int fd_ = -1;
    bool owned_ = false;
    std::string path_;
    std::string line_;
};

// A field quoted when it must be (comma, quote, CR/LF, leading/trailing space).
std::string csv_quote(const std::string& s);

}  // namespace rotorsim::master
